// The second scene of "Renderizar em textura": a plane carrying the first scene's texture.
attribute vec4 vPosition;
attribute vec2 vTexCoord;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
varying vec2 uv;

void main()
{
  uv = vTexCoord;
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
