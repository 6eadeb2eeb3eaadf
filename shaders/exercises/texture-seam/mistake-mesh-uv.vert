#version 300 es
// Known mistake (texture-seam), the vertex shader: the mesh's own texture coordinates (vTexCoord)
// passed on instead of the point's position.
precision highp float;

in vec4 vPosition;
in vec2 vTexCoord;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

out vec2 texCoord;

void main()
{
  texCoord = vTexCoord;
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
