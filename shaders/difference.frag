// |Gouraud - Phong|, scaled and colour-mapped (slide "Comparação"): black where the two agree,
// through purple and orange to yellow where Gouraud loses the highlight.
precision highp float;

uniform sampler2D imageA;
uniform sampler2D imageB;
uniform float scale;

varying vec2 ndc;

// Black -> purple -> orange -> pale yellow, t in [0, 1].
vec3 ramp(float t) {
  t = clamp(t, 0.0, 1.0);
  vec3 purple = vec3(0.45, 0.1, 0.55);
  vec3 orange = vec3(0.95, 0.45, 0.1);
  vec3 yellow = vec3(1.0, 0.95, 0.6);
  if (t < 0.33) return mix(vec3(0.0), purple, t / 0.33);
  if (t < 0.66) return mix(purple, orange, (t - 0.33) / 0.33);
  return mix(orange, yellow, (t - 0.66) / 0.34);
}

void main()
{
  vec2 uv = ndc * 0.5 + 0.5;
  vec3 a = texture2D(imageA, uv).rgb;
  vec3 b = texture2D(imageB, uv).rgb;
  float d = length(a - b) / sqrt(3.0);
  gl_FragColor = vec4(ramp(d * scale), 1.0);
}
