// Per-fragment (Phong) shading with NUM_LIGHTS lights, vertex side: the eye-space position and
// normal are interpolated (both affine, so exactly); each light's L is formed per fragment.
// FRAGMENT_POSITION (dense meshes, more triangles than pixels): the position is not passed but
// recovered per fragment from the window position and depth: fewer varyings to set up per
// triangle, which is where SwiftShader spends its time on such meshes.
attribute vec4 vPosition;
attribute vec3 vNormal;

#ifndef FRAGMENT_POSITION
varying vec3 P;
#endif
varying vec3 N;

uniform mat4 modelViewMatrix;
uniform mat4 modelViewProjectionMatrix;  // projection * model-view, once on the CPU
uniform mat3 normalMatrix;

void main()
{
  // Lean vertex work (SwiftShader is vertex-bound on big meshes): one product for the clip position.
#ifndef FRAGMENT_POSITION
  P = (modelViewMatrix * vPosition).xyz;
#endif
  N = normalMatrix * vNormal;
  gl_Position = modelViewProjectionMatrix * vPosition;
}
