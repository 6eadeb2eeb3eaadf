// Light markers: position only, one flat colour.
attribute vec4 vPosition;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

void main()
{
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
