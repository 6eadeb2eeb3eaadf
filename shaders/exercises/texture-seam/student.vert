#version 300 es
// Exercise: texture coordinates on the sphere and its seam (slide "Mapeamento de textura"), the
// vertex shader. Complete as it is: it hands the fragment shader the point's position in MODEL
// coordinates (the mesh's own: a unit sphere with its poles on the z axis; the model matrix turns
// +z up on the screen). The model-space normal (vNormal) points the same way on this sphere: you
// may pass that instead.
precision highp float;

in vec4 vPosition;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;

out vec3 modelPosition;

void main()
{
  modelPosition = vPosition.xyz;
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
