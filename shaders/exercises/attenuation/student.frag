// Exercise: distance attenuation (slide "Atenuação por distância"). The model is evaluated per
// fragment; the point light's diffuse and specular terms must fall with the distance d from the
// surface to the light as 1 / (a + b d + c d²), with (a, b, c) in the uniform `attenuation`.
// TODO: write attenuate(d) and apply it where the slide says. Where a + b d + c d² is at or
// below 1e-4 (a = b = c = 0, say), use 1e-4: the picture must never hold an infinity or a NaN.
// A directional light (lightPosition.w == 0) has no distance: it is not attenuated.
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;   // a, b, c
varying vec3 N, L, E;

float attenuate(float d)
{
  return 1.0; // TODO
}

void main()
{
  vec3 n = normalize(N), l = normalize(L), e = normalize(E);
  vec3 h = normalize(l + e);
  float kd = max(dot(l, n), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  float f = attenuate(length(L));
  vec4 color = ambientProduct + kd * diffuseProduct + ks * specularProduct; // TODO: f
  gl_FragColor = vec4(color.rgb, 1.0);
}
