#version 300 es
// Correct alternative (texture-seam), the vertex shader: the model-space normal passed on instead
// of the position (on this unit sphere they point the same way; the fragment shader normalises).
precision highp float;

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

out vec3 modelPosition;

void main()
{
  modelPosition = vNormal;
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
