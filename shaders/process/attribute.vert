// Slide "Processo de tonalização", first way: the application computes each vertex's colour and
// sends it as an attribute; the vertex shader only passes it on, and the rasteriser interpolates
// the varying across each triangle.
attribute vec4 vPosition;
attribute vec4 vColor;

varying vec4 fColor;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

void main()
{
  fColor = vColor;
  gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
