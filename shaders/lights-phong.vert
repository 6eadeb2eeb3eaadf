// Per-fragment (Phong) shading with NUM_LIGHTS lights, vertex side: the eye-space position and
// normal are interpolated (both affine, so exactly); each light's L is formed per fragment.
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec3 P, N;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

void main()
{
  vec4 pos = modelViewMatrix * vPosition;
  P = pos.xyz;
  N = normalMatrix * vNormal;
  gl_Position = projectionMatrix * pos;
}
