// Known mistake: the half vector not normalised, h = l + e: n·h grows past 1 and the highlight
// spreads and saturates.
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
varying vec3 N, L, E;

void main()
{
  vec3 n = normalize(N), l = normalize(L), e = normalize(E);
  vec3 h = l + e;
  float kd = max(dot(l, n), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  gl_FragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
