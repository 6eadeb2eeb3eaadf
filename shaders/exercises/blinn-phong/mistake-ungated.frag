// Known mistake: the specular term not cut where l·n <= 0. The lecture's corrected shader zeroes
// it there (Ks = Kd > 0.0 ? ... : 0.0, as Angel's code does); without the cut a highlight can show
// on the side the light does not reach, where n·h is still positive.
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
varying vec3 N, L, E;

void main()
{
  vec3 n = normalize(N), l = normalize(L), e = normalize(E);
  vec3 h = normalize(l + e);
  float kd = max(dot(l, n), 0.0);
  float ks = pow(max(dot(n, h), 0.0), shininess);
  gl_FragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
