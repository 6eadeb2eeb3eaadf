// Per-vertex shading, fragment side: the interpolated colour as it is.
precision highp float;

varying vec4 fColor;

void main()
{
  gl_FragColor = fColor;
}
