// The app's lit shaders, fragment side (the variants are described in lit.vert).
//   DOUBLE_SIDED  back faces are lit with the normal turned towards the viewer (the teapot shows
//                 the inside of its spout and lid gap; the Klein bottle has no outside);
//   TWO_TONE      (one light) back faces get their own colour (gl_FrontFacing), to show orientation;
//   PATCH_NORMALS (Phong) the normal is dP/du x dP/dv of the fragment's bicubic Bézier patch at its
//                 interpolated (u, v), from the control points in a texture: a normal that is not
//                 interpolated, so the highlight does not depend on the tessellation.
precision highp float;

#ifdef LIGHTS
#ifdef PER_VERTEX
varying vec4 fColor;
#else
#include <lit_lights>
varying vec3 N;
#ifdef USE_MAP
uniform sampler2D map;
uniform vec2 mapRepeat;  // uv scale: the texture repeats this many times across the surface
varying vec2 uv;
#endif
#ifdef PATCH_NORMALS
// Control point (row i, column j) of patch k is texel (4 i + j, k), xyz in the mesh's model space;
// sampled nearest at texel centres (exact values). Rows go along v, columns along u.
uniform sampler2D patchControl;
uniform float patchCount;
uniform mat3 normalMatrix;
varying vec3 patchUv;  // (u, v, k): k is the same at a triangle's three corners
// Below this |dP/du x dP/dv|^2 (model units^4) the fragment takes the interpolated normal: where a
// patch edge collapses to a point (the lid's knob, the bottom's centre) the product vanishes, and
// next to it fp32 cancellation in dP/du turns its direction; the vertices there carry the limit.
const float PATCH_NORMAL_MIN = 1e-4;

vec3 controlPoint(float k, float c)
{
  return texture2D(patchControl, vec2((c + 0.5) / 16.0, (k + 0.5) / patchCount)).xyz;
}

vec4 bernstein3(float t)
{
  float s = 1.0 - t;
  return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
}

vec4 bernstein3Derivative(float t)
{
  float s = 1.0 - t;
  return vec4(-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t);
}

// Row i of patch k: its four control points weighted by the u basis (bu) and its derivative (dbu),
// added into dP/du (times the row's v weight w) and dP/dv (times its v derivative dw). Written
// out, not looped: SwiftShader ran the loop's indexing into vectors at half this speed.
void patchRow(float k, float i, vec4 bu, vec4 dbu, float w, float dw, inout vec3 su, inout vec3 sv)
{
  vec3 p0 = controlPoint(k, 4.0 * i);
  vec3 p1 = controlPoint(k, 4.0 * i + 1.0);
  vec3 p2 = controlPoint(k, 4.0 * i + 2.0);
  vec3 p3 = controlPoint(k, 4.0 * i + 3.0);
  su += w * (dbu.x * p0 + dbu.y * p1 + dbu.z * p2 + dbu.w * p3);
  sv += dw * (bu.x * p0 + bu.y * p1 + bu.z * p2 + bu.w * p3);
}

// dP/du x dP/dv of patch k at (u, v) (geometry/bezier.js's evalPatch, the same sums).
vec3 patchNormal(vec3 t)
{
  float k = floor(t.z + 0.5);
  float u = clamp(t.x, 0.0, 1.0);
  float v = clamp(t.y, 0.0, 1.0);
  vec4 bu = bernstein3(u);
  vec4 dbu = bernstein3Derivative(u);
  vec4 bv = bernstein3(v);
  vec4 dbv = bernstein3Derivative(v);
  vec3 su = vec3(0.0);
  vec3 sv = vec3(0.0);
  patchRow(k, 0.0, bu, dbu, bv.x, dbv.x, su, sv);
  patchRow(k, 1.0, bu, dbu, bv.y, dbv.y, su, sv);
  patchRow(k, 2.0, bu, dbu, bv.z, dbv.z, su, sv);
  patchRow(k, 3.0, bu, dbu, bv.w, dbv.w, su, sv);
  return cross(su, sv);
}
#endif
#ifdef FRAGMENT_POSITION
uniform mat4 inverseProjectionMatrix;
uniform vec4 viewport;  // x, y, width, height in pixels
#else
varying vec3 P;
#endif
#include <blinn_phong>
#endif
#else
uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;
#ifdef TWO_TONE
uniform vec4 backAmbientProduct;
uniform vec4 backDiffuseProduct;
#endif
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;

varying vec3 N, L, E;

#include <blinn_phong>
#endif

void main()
{
#ifdef LIGHTS
#ifdef PER_VERTEX
  // Per vertex: the interpolated colour as it is.
  gl_FragColor = fColor;
#else
#ifdef FRAGMENT_POSITION
  // Window position and depth back to eye space (the inverse of projection and viewport).
  vec4 ndc = vec4((gl_FragCoord.xy - viewport.xy) / viewport.zw * 2.0 - 1.0,
                  gl_FragCoord.z * 2.0 - 1.0, 1.0);
  vec4 eye = inverseProjectionMatrix * ndc;
  vec3 P = eye.xyz / eye.w;
#endif
  vec3 n = N;
#ifdef PATCH_NORMALS
  vec3 c = patchNormal(patchUv);
  if (dot(c, c) > PATCH_NORMAL_MIN) n = normalMatrix * c;
#endif
#ifdef DOUBLE_SIDED
  if (!gl_FrontFacing) n = -n;
#endif
  // n and e do not depend on the light: normalised once. Under EMULATE_MEDIUMP rounded to half
  // before and after normalising, as blinnPhong() in the chunk and the reference's addLight do
  // (BP_H is nothing otherwise).
  vec3 e = BP_H(bpSafeNormalize(BP_H(-P), vec3(0.0, 0.0, 1.0)));
  n = BP_H(bpSafeNormalize(BP_H(n), e));
  vec3 color = vec3(0.0);
#ifdef USE_MAP
  vec4 albedo = vec4(texture2D(map, uv * mapRepeat).rgb, 1.0);
#endif
  ALL_LIGHTS(P)
  gl_FragColor = vec4(color, 1.0);
#endif
#else
  vec3 n = N;
  vec4 ambient = ambientProduct;
  vec4 diffuse = diffuseProduct;
#if defined(DOUBLE_SIDED) || defined(TWO_TONE)
  if (!gl_FrontFacing) {
    n = -n;
#ifdef TWO_TONE
    ambient = backAmbientProduct;
    diffuse = backDiffuseProduct;
#endif
  }
#endif
  gl_FragColor = vec4(blinnPhong(n, L, E, lightPosition.w, ambient, diffuse, specularProduct,
                                 shininess, attenuation), 1.0);
#endif
}
