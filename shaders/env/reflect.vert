#version 300 es
// Environment mapping (slide "Mapeamento de ambiente"): the reflection (and refraction) of a
// cube map on a surface. Defines:
//   PER_VERTEX  the vectors and the Fresnel factor at the vertices, interpolated (Gouraud's way);
//               otherwise per fragment from the interpolated position and normal (Phong's way);
//   EYE_SPACE   the textbook's mistake: R computed from eye-space P and N and used as a world
//               direction, so the reflection turns with the camera;
//   REFRACT     refraction only; FRESNEL: reflection and refraction mixed by the Fresnel factor
//               (Schlick's, or with FRESNEL_EXACT the Fresnel equations); neither: reflection only.
precision highp float;

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 worldNormalMatrix;  // inverse transpose of the model matrix's 3 × 3
uniform vec3 cameraPosition;     // world
uniform vec2 indices;            // n1 (where the eye is), n2 (inside the object)

#include <fresnel>
#include <env_vectors>

#ifdef PER_VERTEX
out vec3 R;
out vec3 T;
out float F;
#else
out vec3 P;
out vec3 N;
#endif

void main()
{
  vec4 world = modelMatrix * vPosition;
  vec4 eye = viewMatrix * world;
#ifdef EYE_SPACE
  vec3 p = eye.xyz;
  vec3 n = mat3(viewMatrix) * worldNormalMatrix * vNormal;
  vec3 origin = vec3(0.0);
#else
  vec3 p = world.xyz;
  vec3 n = worldNormalMatrix * vNormal;
  vec3 origin = cameraPosition;
#endif
#ifdef PER_VERTEX
  envVectors(p, n, origin, indices, R, T, F);
#else
  P = p;
  N = n;
#endif
  gl_Position = projectionMatrix * eye;
}
