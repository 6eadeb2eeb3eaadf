#version 300 es
// Correct alternative (texture-seam): v from the colatitude, v = 1 - acos(d.z) / pi (= 1/2 +
// asin(d.z) / pi), u's terms in another order; the seam handled as in the solution (the smoother
// of u and fract(u + 1/2) - 1/2 gives the derivatives), the choice written with step() and mix().
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec3 modelPosition;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
  vec3 d = normalize(modelPosition);
  float u = length(d.xy) > 0.0 ? atan(d.y, d.x) / (2.0 * PI) + 0.5 : 0.5;
  float v = 1.0 - acos(clamp(d.z, -1.0, 1.0)) / PI;
  float w = fract(u + 0.5) - 0.5;
  vec2 gu = vec2(dFdx(u), dFdy(u));
  vec2 gw = vec2(dFdx(w), dFdy(w));
  float t = step(fwidth(w), fwidth(u));   // 1: w is the smoother one
  vec2 g = mix(gu, gw, t);
  fragColor = vec4(textureGrad(map, vec2(u, v), vec2(g.x, dFdx(v)), vec2(g.y, dFdy(v))).rgb, 1.0);
}
