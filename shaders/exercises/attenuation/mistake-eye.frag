// Known mistake: the distance to the eye (|E|) instead of the distance to the light (|L|).
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;   // a, b, c
varying vec3 N, L, E;

float attenuate(float d)
{
  if (lightPosition.w == 0.0) return 1.0;
  return 1.0 / max(attenuation.x + attenuation.y * d + attenuation.z * d * d, 1e-4);
}

void main()
{
  vec3 n = normalize(N), l = normalize(L), e = normalize(E);
  vec3 h = normalize(l + e);
  float kd = max(dot(l, n), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  float f = attenuate(length(E));
  vec4 color = ambientProduct + f * (kd * diffuseProduct + ks * specularProduct);
  gl_FragColor = vec4(color.rgb, 1.0);
}
