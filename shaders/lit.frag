// The app's lit shaders, fragment side (the variants are described in lit.vert).
//   DOUBLE_SIDED  back faces are lit with the normal turned towards the viewer (the teapot shows
//                 the inside of its spout and lid gap; the Klein bottle has no outside);
//   TWO_TONE      (one light) back faces get their own colour (gl_FrontFacing), to show orientation.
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
#ifdef DOUBLE_SIDED
  if (!gl_FrontFacing) n = -n;
#endif
  // n and e do not depend on the light: normalised once.
  vec3 e = bpSafeNormalize(-P, vec3(0.0, 0.0, 1.0));
  n = bpSafeNormalize(n, e);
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
