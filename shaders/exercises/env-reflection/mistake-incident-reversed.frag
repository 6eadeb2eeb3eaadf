#version 300 es
// Known mistake: the incident vector reversed, reflect(V, N) with V towards the eye. reflect()
// wants the ray as it travels, from the eye to the surface (-V); reflect(V, N) = -R, so the
// sphere shows the opposite direction: the ground where the sky should be.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 V = normalize(cameraPosition - worldPosition);
  vec3 N = normalize(worldNormal);
  vec3 R = reflect(V, N);
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
