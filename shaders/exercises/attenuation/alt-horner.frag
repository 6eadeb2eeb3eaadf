// A correct solution written differently: the polynomial in Horner's form, d from the dot
// product, the directional case folded into the factor.
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;   // a, b, c
varying vec3 N, L, E;

float attenuate(float d)
{
  float den = attenuation.x + d * (attenuation.y + d * attenuation.z);
  return mix(1.0, 1.0 / max(den, 1e-4), lightPosition.w);
}

void main()
{
  vec3 n = normalize(N), l = normalize(L), e = normalize(E);
  vec3 h = normalize(l + e);
  float kd = max(dot(l, n), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  float f = attenuate(sqrt(dot(L, L)));
  vec4 color = kd * f * diffuseProduct + ks * f * specularProduct + ambientProduct;
  gl_FragColor = vec4(color.rgb, 1.0);
}
