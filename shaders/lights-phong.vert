// Per-fragment (Phong) shading with NUM_LIGHTS lights, vertex side: the eye-space position and
// normal are interpolated (both affine, so exactly); each light's L is formed per fragment.
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec3 P, N;

uniform mat4 modelViewMatrix;
uniform mat4 modelViewProjectionMatrix;  // projection * model-view, once on the CPU
uniform mat3 normalMatrix;

void main()
{
  // Lean vertex work (SwiftShader is vertex-bound on big meshes): three rows of the model-view
  // for P, one product for the clip position.
  P = (modelViewMatrix * vPosition).xyz;
  N = normalMatrix * vNormal;
  gl_Position = modelViewProjectionMatrix * vPosition;
}
