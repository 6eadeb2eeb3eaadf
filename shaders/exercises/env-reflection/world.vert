#version 300 es
// Exercise: environment mapping (slide "Mapeamento de ambiente"). Given (you do not edit it):
// the vertex shader passes each vertex's position and normal in WORLD coordinates, the space the
// cube map `environment` is laid out in, as shaders/env/reflect.vert does on the teaching page.
// The reflection itself is computed per fragment, in student.frag.
precision highp float;

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 worldNormalMatrix;  // inverse transpose of the model matrix's 3 × 3

out vec3 worldPosition;
out vec3 worldNormal;  // unit at the vertices; interpolated, shorter than 1 between them

void main()
{
  vec4 world = modelMatrix * vPosition;
  worldPosition = world.xyz;
  worldNormal = worldNormalMatrix * vNormal;
  gl_Position = projectionMatrix * (viewMatrix * world);
}
