// The app's lit shaders, vertex side: one file, its variants chosen by #defines from the feature
// table (src/shading/features.js), each compiled once and holding only what it needs.
//   LIGHTS      the lights-and-materials pages: NUM_LIGHTS lights (chunks/lit_lights.glsl);
//     PER_VERTEX  Gouraud: the model at each vertex, the colour interpolated;
//     otherwise   Phong: the eye-space position and normal interpolated (both affine, so exactly),
//                 each light's L formed per fragment;
//     FRAGMENT_POSITION  dense meshes (more triangles than pixels): the position is not passed
//                 but recovered per fragment from the window position and depth: fewer varyings
//                 to set up per triangle, which is where SwiftShader spends its time on such meshes;
//     USE_MAP    (Phong) the uv coordinates passed on for a texture (lit.frag);
//     PATCH_NORMALS  (Phong) each vertex's (u, v, patch) passed on: the fragment evaluates the
//                 normal of its Bézier patch there (lit.frag) instead of interpolating one;
//   otherwise   the geometry pages' one light: N, L and E passed unnormalised, as the lecture's
//               corrected per-fragment shader does (lecture/... and phong.vert).
attribute vec4 vPosition;
attribute vec3 vNormal;

uniform mat4 modelViewMatrix;
uniform mat3 normalMatrix;

#ifdef LIGHTS
uniform mat4 modelViewProjectionMatrix;  // projection * model-view, once on the CPU
#ifdef PER_VERTEX
varying vec4 fColor;
#include <lit_lights>
#include <blinn_phong>
#else
#ifndef FRAGMENT_POSITION
varying vec3 P;
#endif
varying vec3 N;
#ifdef USE_MAP
attribute vec2 vTexCoord;
varying vec2 uv;
#endif
#ifdef PATCH_NORMALS
attribute vec3 vPatch;
varying vec3 patchUv;
#endif
#endif
#else
uniform mat4 projectionMatrix;
uniform vec4 lightPosition;
varying vec3 N, L, E;
#endif

void main()
{
#ifdef LIGHTS
#ifdef PER_VERTEX
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  // n and e do not depend on the light: normalised once.
  vec3 e = bpSafeNormalize(-pos, vec3(0.0, 0.0, 1.0));
  vec3 n = bpSafeNormalize(normalMatrix * vNormal, e);
  vec3 color = vec3(0.0);
  ALL_LIGHTS(pos)
  fColor = vec4(color, 1.0);
#else
  // Lean vertex work (SwiftShader is vertex-bound on big meshes): one product for the clip position.
#ifndef FRAGMENT_POSITION
  P = (modelViewMatrix * vPosition).xyz;
#endif
  N = normalMatrix * vNormal;
#ifdef USE_MAP
  uv = vTexCoord;
#endif
#ifdef PATCH_NORMALS
  patchUv = vPatch;
#endif
#endif
  gl_Position = modelViewProjectionMatrix * vPosition;
#else
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pos;
  E = -pos;
  N = normalMatrix * vNormal;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
#endif
}
