// Per-fragment (Phong) Blinn-Phong with NUM_LIGHTS lights. DOUBLE_SIDED: back faces are lit with
// the normal turned towards the viewer (the teapot shows the inside of its spout and lid gap).
precision highp float;

uniform vec4 lightPosition[NUM_LIGHTS];
uniform vec4 ambientProduct[NUM_LIGHTS];
uniform vec4 diffuseProduct[NUM_LIGHTS];
uniform vec4 specularProduct[NUM_LIGHTS];
uniform vec3 attenuation[NUM_LIGHTS];
uniform float shininess;

varying vec3 P, N;

#include <blinn_phong>

void main()
{
  vec3 n = N;
#ifdef DOUBLE_SIDED
  if (!gl_FrontFacing) n = -n;
#endif
  // n and e do not depend on the light: normalised once.
  vec3 e = bpSafeNormalize(-P, vec3(0.0, 0.0, 1.0));
  n = bpSafeNormalize(n, e);
  vec3 color = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; i++) {
    vec3 L = lightPosition[i].w == 0.0 ? lightPosition[i].xyz : lightPosition[i].xyz - P;
    color += blinnPhongUnit(n, e, L, lightPosition[i].w, ambientProduct[i], diffuseProduct[i],
                            specularProduct[i], shininess, attenuation[i]);
  }
  gl_FragColor = vec4(color, 1.0);
}
