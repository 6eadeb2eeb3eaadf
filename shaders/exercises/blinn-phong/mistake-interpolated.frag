// Known mistake: the interpolated vectors used as they come, not made unit again: between the
// vertices an interpolated unit vector is shorter than 1, so l·n and n·h fall inside each triangle.
precision highp float;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;
varying vec3 N, L, E;

void main()
{
  vec3 h = normalize(L + E);
  float kd = max(dot(L, N), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(N, h), 0.0), shininess) : 0.0;
  gl_FragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
