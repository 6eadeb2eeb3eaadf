#version 300 es
// Known mistake (the textbook's): R computed in eye space, from the eye-space position and
// normal (the eye at the origin), and then used as a world direction. The cube map is laid out
// in world coordinates, so the reflection turns with the camera: right only where the view's
// rotation is the identity (the camera on +z, not turned). The teaching page's EYE_SPACE.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

uniform mat4 viewMatrix;

void main()
{
  vec3 p = (viewMatrix * vec4(worldPosition, 1.0)).xyz;
  vec3 n = normalize(mat3(viewMatrix) * worldNormal);
  vec3 R = reflect(normalize(p), n);
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
