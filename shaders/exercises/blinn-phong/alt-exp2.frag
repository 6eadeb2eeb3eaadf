// A correct solution written differently: (n·h)^beta as exp2(beta log2(n·h)), the terms summed
// in another order, the specular cut by the sign of l·n written as step().
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;
uniform float shininess;
varying vec3 N, L, E;

void main()
{
  vec3 n = N / length(N);
  vec3 l = L * inversesqrt(dot(L, L));
  vec3 e = normalize(E);
  vec3 h = normalize(e + l);
  float ln = dot(n, l);
  float nh = dot(h, n);
  float spec = nh > 0.0 ? exp2(shininess * log2(nh)) : 0.0;
  vec3 color = specularProduct.rgb * spec * step(0.0, ln) + diffuseProduct.rgb * max(ln, 0.0);
  gl_FragColor = vec4(color + ambientProduct.rgb, 1.0);
}
