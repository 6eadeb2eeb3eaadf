#version 300 es
// Known mistake (texture-seam): v measured from the north pole, v = acos(d.z) / pi: the texture
// upside down (v = 0 at the top, where the task has 1).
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
  float v = acos(clamp(d.z, -1.0, 1.0)) / PI;
  vec2 uv = vec2(u, v);
  float u2 = fract(u + 0.5) - 0.5;
  vec2 du = vec2(dFdx(u), dFdy(u));
  vec2 du2 = vec2(dFdx(u2), dFdy(u2));
  vec2 g = abs(du.x) + abs(du.y) <= abs(du2.x) + abs(du2.y) ? du : du2;
  vec2 gx = vec2(g.x, dFdx(v));
  vec2 gy = vec2(g.y, dFdy(v));
  fragColor = vec4(textureGrad(map, uv, gx, gy).rgb, 1.0);
}
