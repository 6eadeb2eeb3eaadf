#version 300 es
// Bump mapping, three ways (slide "Mapeamento de rugosidade"), on the unit sphere with the
// height h = amplitude · h̃ of chunks/dimples.glsl, baked into a float texture over (u, v):
//   REFERENCE      the analytic perturbed normal, n' = normalize(n − ∇s h), ∇s h the surface
//                  gradient of the 3-D field (Blinn's formula with exact derivatives);
//   TANGENT_FRAME  (1) the texture's central differences in (u, v), step `fdStep` texels, in the
//                  tangent frame of dP/du, dP/dv: n' = n − (h_u/|P_u|) t − (h_v/|P_v|) b, with
//                  |P_u| = 2π sin θ and |P_v| = π on the unit sphere (0 at a pole: that term goes);
//   NORMAL_MAP     (3) a tangent-space normal map (baked from the analytic field) decoded in the
//                  mesh's MikkTSpace frame: n' = m.x t + m.y b + m.z n, b = w · n × t;
//   SCREEN_SPACE   (2) no tangents: the screen-space derivatives of the position and of the
//                  height (Mikkelsen, "Bump Mapping Unparametrized Surfaces on the GPU", 2010);
//   otherwise      the interpolated normal (displacement mapping: already the displaced one).
//   NORMAL_OUT     write the normal and v (for the read-back measurement) instead of shading;
//   COLOR_MAP      the albedo read from the texture `colorMap` at uv (the orange's peel);
//   COUNT          write 1 in red (counted with additive blending into a float target: how many
//                  fragments ran, slide "Mapeamento no pipeline").
precision highp float;

uniform sampler2D height;
uniform float amplitude;
uniform vec2 heightSize;
uniform float fdStep;
uniform vec3 lightDirection;  // world, unit, towards the light
uniform vec3 cameraPosition;
uniform vec3 albedo;
uniform mat3 worldNormalMatrix;  // the reference is made in the sphere's own space, then turned
#ifdef COLOR_MAP
uniform sampler2D colorMap;
#endif

#include <dimples>

in vec3 P;
in vec3 N;
in vec2 uv;
#if defined(TANGENT_FRAME) || defined(NORMAL_MAP)
in vec4 T;
#endif
#ifdef NORMAL_MAP
uniform sampler2D normalMap;
#endif
out vec4 fragColor;

float H(vec2 t) { return amplitude * texture(height, t).r; }

void main()
{
  vec3 n = dot(N, N) > 1e-20 ? normalize(N) : vec3(0.0, 0.0, 1.0);
  vec3 ns = n;
#if defined(REFERENCE)
  vec3 p = spherePoint(uv);
  vec3 g = amplitude * dimplesGradient(p);
  ns = normalize(worldNormalMatrix * (p - (g - dot(g, p) * p)));
#elif defined(TANGENT_FRAME)
  vec2 d = fdStep / heightSize;
  float hu = (H(uv + vec2(d.x, 0.0)) - H(uv - vec2(d.x, 0.0))) / (2.0 * d.x);
  float hv = (H(uv + vec2(0.0, d.y)) - H(uv - vec2(0.0, d.y))) / (2.0 * d.y);
  float lu = 6.283185307179586 * sin(3.141592653589793 * uv.y);
  float lv = 3.141592653589793;
  vec3 t = T.xyz - dot(T.xyz, n) * n;
  t = dot(t, t) > 1e-20 ? normalize(t) : vec3(1.0, 0.0, 0.0);
  vec3 b = T.w * cross(n, t);
  ns = normalize(n - (lu > 1e-4 ? hu / lu : 0.0) * t - (hv / lv) * b);
#elif defined(NORMAL_MAP)
  vec3 t = T.xyz - dot(T.xyz, n) * n;
  t = dot(t, t) > 1e-20 ? normalize(t) : vec3(1.0, 0.0, 0.0);
  vec3 b = T.w * cross(n, t);
  vec3 m = texture(normalMap, uv).xyz;
  ns = normalize(m.x * t + m.y * b + m.z * n);
#elif defined(SCREEN_SPACE)
  vec3 dpdx = dFdx(P);
  vec3 dpdy = dFdy(P);
  float h = H(uv);
  float dhdx = dFdx(h);
  float dhdy = dFdy(h);
  vec3 r1 = cross(dpdy, n);
  vec3 r2 = cross(n, dpdx);
  float det = dot(dpdx, r1);
  vec3 grad = sign(det) * (dhdx * r1 + dhdy * r2);
  vec3 m = abs(det) * n - grad;
  ns = dot(m, m) > 1e-30 ? normalize(m) : n;
#endif
#if defined(COUNT)
  fragColor = vec4(1.0, 0.0, 0.0, 1.0);
#elif defined(NORMAL_OUT)
  fragColor = vec4(ns, uv.y);
#else
  vec3 e = normalize(cameraPosition - P);
  vec3 hh = normalize(lightDirection + e);
  float kd = max(dot(ns, lightDirection), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(ns, hh), 1e-30), 60.0) : 0.0;
#ifdef COLOR_MAP
  vec3 base = texture(colorMap, uv).rgb;
#else
  vec3 base = albedo;
#endif
  fragColor = vec4(base * (0.15 + 0.85 * kd) + 0.35 * ks, 1.0);
#endif
}
