// Known mistake: the light vector reversed (from the light to the surface), as the lecture's
// printed listing has it: L = pos - light. The lit side goes dark and the dark side lit.
attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec3 N, L, E;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  L = lightPosition.w * pos - lightPosition.xyz;
  E = -pos;
  N = normalMatrix * vNormal;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
