#version 300 es
// Known mistake (texture-seam): u and v swapped: the texture's u runs from pole to pole and its v
// around the equator (the seam still handled).
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec3 modelPosition;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
  vec3 d = normalize(modelPosition);
  float u = dot(d.xy, d.xy) > 0.0 ? 0.5 + atan(d.y, d.x) / (2.0 * PI) : 0.5;
  float v = 0.5 + asin(clamp(d.z, -1.0, 1.0)) / PI;
  vec2 uv = vec2(v, u);
  float u2 = fract(u + 0.5) - 0.5;
  vec2 du = vec2(dFdx(u), dFdy(u));
  vec2 du2 = vec2(dFdx(u2), dFdy(u2));
  vec2 g = abs(du.x) + abs(du.y) <= abs(du2.x) + abs(du2.y) ? du : du2;
  vec2 gx = vec2(dFdx(v), g.x);
  vec2 gy = vec2(dFdy(v), g.y);
  fragColor = vec4(textureGrad(map, uv, gx, gy).rgb, 1.0);
}
