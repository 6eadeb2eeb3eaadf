// A correct solution written differently: the normal made unit at the vertex as well (the
// fragment shader normalises again after interpolation; the exercise allows both), and the
// position transformed once.
attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec3 N, L, E;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;

void main()
{
  vec4 eye = modelViewMatrix * vPosition;
  N = normalize(normalMatrix * vNormal);
  L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - eye.xyz;
  E = -eye.xyz;
  gl_Position = projectionMatrix * eye;
}
