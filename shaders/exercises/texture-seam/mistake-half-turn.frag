#version 300 es
// Known mistake (texture-seam): u = atan(d.y, d.x) / (2 pi) without the 1/2: atan's range is
// (-pi, pi], so u lies in (-1/2, 1/2] and (repeat wrapping) the texture is turned half a turn
// around the poles (u = 0 at +x, not at -x); and Tarini's fract(u + 1/2) - 1/2, meant for a u in
// [0, 1), is then u itself, jumping at the same meridian: the seam's line comes back.
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec3 modelPosition;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
  vec3 d = normalize(modelPosition);
  float u = dot(d.xy, d.xy) > 0.0 ? atan(d.y, d.x) / (2.0 * PI) : 0.0;
  float v = 0.5 + asin(clamp(d.z, -1.0, 1.0)) / PI;
  vec2 uv = vec2(u, v);
  float u2 = fract(u + 0.5) - 0.5;
  vec2 du = vec2(dFdx(u), dFdy(u));
  vec2 du2 = vec2(dFdx(u2), dFdy(u2));
  vec2 g = abs(du.x) + abs(du.y) <= abs(du2.x) + abs(du2.y) ? du : du2;
  vec2 gx = vec2(g.x, dFdx(v));
  vec2 gy = vec2(g.y, dFdy(v));
  fragColor = vec4(textureGrad(map, uv, gx, gy).rgb, 1.0);
}
