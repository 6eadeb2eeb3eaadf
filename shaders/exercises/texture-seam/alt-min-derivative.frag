#version 300 es
// Correct alternative (texture-seam): the seam handled per derivative: u2 = atan(-d.y, -d.x)/(2 pi)
// (the same u modulo 1, its jump on the opposite meridian, +x), and for each screen axis the
// smaller of the two derivatives in magnitude (only a jump makes one large).
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec3 modelPosition;

out vec4 fragColor;

const float TAU = 6.28318530717959;

void main()
{
  vec3 d = normalize(modelPosition);
  bool pole = d.x == 0.0 && d.y == 0.0;
  float u = pole ? 0.5 : 0.5 + atan(d.y, d.x) / TAU;
  float u2 = pole ? 0.5 : atan(-d.y, -d.x) / TAU;
  float v = 0.5 + asin(min(1.0, max(-1.0, d.z))) * (2.0 / TAU);
  float ax = dFdx(u), ay = dFdy(u), bx = dFdx(u2), by = dFdy(u2);
  float gx = abs(bx) < abs(ax) ? bx : ax;
  float gy = abs(by) < abs(ay) ? by : ay;
  fragColor = vec4(textureGrad(map, vec2(u, v), vec2(gx, dFdx(v)), vec2(gy, dFdy(v))).rgb, 1.0);
}
