// A full-screen triangle pair: clip-space positions straight through.
attribute vec4 vPosition;
varying vec2 ndc;

void main()
{
  ndc = vPosition.xy;
  gl_Position = vec4(vPosition.xy, 0.0, 1.0);
}
