#version 300 es
// One pass of a separable Gaussian blur (slide "Renderizar em textura": image processing): a
// target read with texelFetch at clamped indices, weighted along `direction`, into the other
// target of a ping-pong pair. Its float64 reference is src/shading/imageFilters.js.
precision highp float;
precision highp int;
precision highp sampler2D;

uniform sampler2D image;
uniform float weights[25];  // the centre, then each side's taps (MAX_RADIUS = 24)
uniform int radius;
uniform ivec2 direction;

out vec4 fragColor;

void main()
{
  ivec2 size = textureSize(image, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = weights[0] * texelFetch(image, p, 0);
  for (int k = 1; k <= 24; k++) {
    if (k > radius) break;
    ivec2 a = clamp(p + direction * k, ivec2(0), size - 1);
    ivec2 b = clamp(p - direction * k, ivec2(0), size - 1);
    sum += weights[k] * (texelFetch(image, a, 0) + texelFetch(image, b, 0));
  }
  fragColor = sum;
}
