#version 300 es
// A textured plane with no lighting (slide "Mapeamento de textura"): the filtering page's oblique
// ground plane, its uvs repeated mapRepeat times.
in vec4 vPosition;
in vec2 vTexCoord;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform vec2 mapRepeat;
out vec2 uv;

void main()
{
  uv = vTexCoord * mapRepeat;
  gl_Position = projectionMatrix * (modelViewMatrix * vPosition);
}
