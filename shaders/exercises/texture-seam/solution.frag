#version 300 es
// Solution: texture coordinates on the sphere and its seam (slide "Mapeamento de textura").
// (u, v) from the unit model-space direction d (poles on z), per fragment:
//   u = 1/2 + atan(d.y, d.x) / (2 pi),  v = 1/2 + asin(d.z) / pi.
// The seam (d.x < 0, d.y = 0), where u jumps from 1 to 0: texture()'s implicit derivatives jump
// too and would read the coarsest mip level there. Tarini's trick (M. Tarini, "Cylindrical and
// toroidal parameterizations without vertex seams", JGT 16(3), 2012): u2 = fract(u + 1/2) - 1/2
// reads the same texel (repeat wrapping) and jumps on the opposite meridian instead; of the two,
// the one whose fwidth is smaller is continuous at this fragment, and ITS DERIVATIVES go to
// textureGrad (the coordinate stays u: choosing the coordinate instead breaks where derivatives
// are taken pixel by pixel, llvmpipe: neighbours choose differently on the opposite meridian).
// The derivatives are taken before any choice (uniform control flow).
// Extremes: at a pole d.xy = 0 and atan(0, 0) is undefined: u = 1/2 there; d.z is clamped to
// [-1, 1] (normalize may give a hair above 1, and asin past 1 is NaN).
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
  vec2 uv = vec2(u, v);
  float u2 = fract(u + 0.5) - 0.5;
  vec2 du = vec2(dFdx(u), dFdy(u));
  vec2 du2 = vec2(dFdx(u2), dFdy(u2));
  vec2 g = abs(du.x) + abs(du.y) <= abs(du2.x) + abs(du2.y) ? du : du2;
  vec2 gx = vec2(g.x, dFdx(v));
  vec2 gy = vec2(g.y, dFdy(v));
  fragColor = vec4(textureGrad(map, uv, gx, gy).rgb, 1.0);
}
