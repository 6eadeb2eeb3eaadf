#version 300 es
// Bump and displacement mapping on the unit sphere (slide "Mapeamento de rugosidade"). Defines:
//   TANGENT_FRAME  the tessellator's tangents (along dP/du, w the handedness) passed on;
//   NORMAL_MAP     the mesh's MikkTSpace tangents passed on (geometry/mikk.js);
//   DISPLACE       the vertex moved along the normal by the height (read from the texture in the
//                  vertex shader) and its normal rebuilt from the displaced surface's partials,
//                  by central differences in (u, v) (at a pole, where dP/du vanishes, the
//                  sphere's own normal is kept).
precision highp float;

in vec4 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
#if defined(TANGENT_FRAME) || defined(NORMAL_MAP)
in vec4 vTangent;
out vec4 T;
#endif

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 worldNormalMatrix;
#ifdef DISPLACE
uniform sampler2D height;
uniform float amplitude;
uniform vec2 heightSize;
#include <dimples>
#endif

out vec3 P;
out vec3 N;
out vec2 uv;

#ifdef DISPLACE
vec3 displaced(vec2 t) {
  return spherePoint(t) * (1.0 + amplitude * textureLod(height, t, 0.0).r);
}
#endif

void main()
{
  vec3 p = vPosition.xyz;
  vec3 n = vNormal;
#ifdef DISPLACE
  vec2 d = 1.0 / heightSize;
  p = displaced(vTexCoord);
  vec3 du = displaced(vTexCoord + vec2(d.x, 0.0)) - displaced(vTexCoord - vec2(d.x, 0.0));
  vec3 dv = displaced(vTexCoord + vec2(0.0, d.y)) - displaced(vTexCoord - vec2(0.0, d.y));
  vec3 c = cross(dv, du);  // outwards: θ grows towards −z, φ counter-clockwise about +z
  n = dot(c, c) > 1e-20 ? normalize(c) : vNormal;
#endif
  vec4 world = modelMatrix * vec4(p, 1.0);
  P = world.xyz;
  N = worldNormalMatrix * n;
  uv = vTexCoord;
#if defined(TANGENT_FRAME) || defined(NORMAL_MAP)
  T = vec4(mat3(modelMatrix) * vTangent.xyz, vTangent.w);
#endif
  gl_Position = projectionMatrix * (viewMatrix * world);
}
