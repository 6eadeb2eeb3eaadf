// Per-fragment (Phong) Blinn-Phong with NUM_LIGHTS lights. DOUBLE_SIDED: back faces are lit with
// the normal turned towards the viewer (the teapot shows the inside of its spout and lid gap).
precision highp float;

uniform vec4 lightPosition[NUM_LIGHTS];
uniform vec4 ambientProduct[NUM_LIGHTS];
uniform vec4 diffuseProduct[NUM_LIGHTS];
uniform vec4 specularProduct[NUM_LIGHTS];
uniform vec3 attenuation[NUM_LIGHTS];
uniform float shininess;

varying vec3 N;
#ifdef FRAGMENT_POSITION
uniform mat4 inverseProjectionMatrix;
uniform vec4 viewport;  // x, y, width, height in pixels
#else
varying vec3 P;
#endif

#include <blinn_phong>

// L = light - P for a point light (w = 1), the direction itself for w = 0: no branch.
#define LIGHT(i) color += blinnPhongUnit(n, e, \
    lightPosition[i].xyz - P * lightPosition[i].w, \
    lightPosition[i].w, ambientProduct[i], diffuseProduct[i], specularProduct[i], shininess, \
    attenuation[i]);

void main()
{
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
  // One block per light in use, with constant indices (unrolled by the preprocessor: a loop with
  // a dynamic index costs SwiftShader about twice the whole shader).
  LIGHT(0)
#if NUM_LIGHTS > 1
  LIGHT(1)
#endif
#if NUM_LIGHTS > 2
  LIGHT(2)
#endif
#if NUM_LIGHTS > 3
  LIGHT(3)
#endif
  gl_FragColor = vec4(color, 1.0);
}
