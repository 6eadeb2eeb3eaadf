#version 300 es
// Solution: environment mapping per fragment, in world space (slide "Mapeamento de ambiente";
// the teaching page's shaders/env/reflect.frag without its options). The surface is a perfect
// mirror: it has no colour of its own and shows the environment in the reflected direction of
// the view ray,
//   R = reflect(-V, N) = 2 (N·V) N - V,  V = (cameraPosition - P) / |cameraPosition - P|,
// with P and N in world coordinates (the cube map's), N made unit again after interpolation.
// Zero vectors are guarded as the site's chunk env_vectors does: a zero V (the eye on the
// surface) looks along -z, a zero normal faces the eye (R = V). No NaN can reach texture().
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 toEye = cameraPosition - worldPosition;
  vec3 V = dot(toEye, toEye) > 1e-12 ? normalize(toEye) : vec3(0.0, 0.0, 1.0);
  vec3 N = dot(worldNormal, worldNormal) > 1e-12 ? normalize(worldNormal) : V;
  vec3 R = reflect(-V, N);
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
