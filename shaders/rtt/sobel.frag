#version 300 es
// Sobel edges of a target's luminance (Rec. 709 weights), |∇Y| / 4 (1 for a unit step), at
// clamped indices. Its float64 reference is src/shading/imageFilters.js.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D image;

out vec4 fragColor;

float luma(ivec2 p, ivec2 size)
{
  vec3 c = texelFetch(image, clamp(p, ivec2(0), size - 1), 0).rgb;
  return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

void main()
{
  ivec2 size = textureSize(image, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  float gx = luma(p + ivec2(1, -1), size) + 2.0 * luma(p + ivec2(1, 0), size) + luma(p + ivec2(1, 1), size)
           - luma(p + ivec2(-1, -1), size) - 2.0 * luma(p + ivec2(-1, 0), size) - luma(p + ivec2(-1, 1), size);
  float gy = luma(p + ivec2(-1, 1), size) + 2.0 * luma(p + ivec2(0, 1), size) + luma(p + ivec2(1, 1), size)
           - luma(p + ivec2(-1, -1), size) - 2.0 * luma(p + ivec2(0, -1), size) - luma(p + ivec2(1, -1), size);
  float m = length(vec2(gx, gy)) / 4.0;
  fragColor = vec4(vec3(m), 1.0);
}
