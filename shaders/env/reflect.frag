#version 300 es
// Environment mapping, fragment side (the defines are described in reflect.vert).
precision highp float;

uniform samplerCube environment;
uniform vec2 indices;
uniform vec3 cameraPosition;

#include <fresnel>
#include <env_vectors>

#ifdef PER_VERTEX
in vec3 R;
in vec3 T;
in float F;
#else
in vec3 P;
in vec3 N;
#endif
out vec4 fragColor;

void main()
{
#ifdef PER_VERTEX
  vec3 r = R;
  vec3 t = T;
  float f = F;
#else
  vec3 r;
  vec3 t;
  float f;
#ifdef EYE_SPACE
  envVectors(P, N, vec3(0.0), indices, r, t, f);
#else
  envVectors(P, N, cameraPosition, indices, r, t, f);
#endif
#endif
  vec3 reflected = texture(environment, r).rgb;
#if defined(REFRACT)
  vec3 c = texture(environment, t).rgb;
#elif defined(FRESNEL)
  vec3 c = mix(texture(environment, t).rgb, reflected, f);
#else
  vec3 c = reflected;
#endif
  fragColor = vec4(c, 1.0);
}
