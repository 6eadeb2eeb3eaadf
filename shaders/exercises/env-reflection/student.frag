#version 300 es
// Exercise: environment mapping (slide "Mapeamento de ambiente"). The sphere is a perfect
// mirror: each fragment shows the cube map `environment` in the direction R the view ray takes
// when it bounces off the surface. Everything here is in WORLD coordinates, the cube map's:
// worldPosition and worldNormal come from world.vert, cameraPosition is the eye.
// TODO:
//   V = the unit vector from the surface point to the eye;
//   N = the interpolated normal made unit again;
//   R = reflect(-V, N), that is 2 (N·V) N - V;
// and read texture(environment, R). Today every fragment reads one fixed direction (straight up).
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 V = vec3(0.0, 0.0, 1.0);  // TODO: towards the eye, from worldPosition, unit
  vec3 N = vec3(0.0, 1.0, 0.0);  // TODO: worldNormal, unit
  vec3 R = N;                    // TODO: the reflected view ray
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
