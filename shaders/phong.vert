// Per-fragment (Phong) shading, vertex side: the lecture's "Shaders de tonalização por fragmento",
// corrected. N, L and E are passed unnormalised: each is an affine function of the position, so the
// rasteriser interpolates it exactly, and the fragment shader normalises.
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
  L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pos;
  E = -pos;
  N = normalMatrix * vNormal;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
