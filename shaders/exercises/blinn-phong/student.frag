// Exercise: Blinn-Phong per fragment. Today this only writes the interpolated colour.
// TODO: declare the varyings N, L, E and the uniforms the model needs (ambientProduct,
// diffuseProduct, specularProduct, shininess), and evaluate
//   I = ka Ia + kd Id max(0, l·n) + ks Is max(0, n·h)^beta,  h = (l + e) / |l + e|
// here, at every fragment, with n, l, e the interpolated vectors made unit again, and the
// specular term only where l·n > 0 (as the vertex shader's Ks does today).
precision highp float;

varying vec4 fColor;

void main()
{
  gl_FragColor = fColor;
}
