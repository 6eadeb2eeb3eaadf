#version 300 es
// Exercise "bump-tangent" (slide "Mapeamento de rugosidade"): the vertex shader, given (the
// student edits the fragment shader). As shaders/bump/bump.vert with TANGENT_FRAME: the sphere's
// point, normal and tangent frame in world coordinates, and its (u, v). The tessellator's tangent
// (vTangent.xyz, unit, along dP/du; w = ±1 the handedness: w · n × t points along dP/dv) turns
// with the model like a direction; the normal with the inverse transpose.
precision highp float;

in vec4 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec4 vTangent;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 worldNormalMatrix;

out vec3 P;   // world
out vec3 N;   // world, interpolated (not unit between the vertices)
out vec4 T;   // world tangent along dP/du, w the handedness
out vec2 uv;  // u = φ / 2π, v = θ / π (θ from the pole)

void main()
{
  vec4 world = modelMatrix * vPosition;
  P = world.xyz;
  N = worldNormalMatrix * vNormal;
  T = vec4(mat3(modelMatrix) * vTangent.xyz, vTangent.w);
  uv = vTexCoord;
  gl_Position = projectionMatrix * (viewMatrix * world);
}
