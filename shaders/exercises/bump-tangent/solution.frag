#version 300 es
// Solution: bump mapping in the tangent frame (slide "Mapeamento de rugosidade"; the way (1) of
// the bump-mapping page, shaders/bump/bump.frag with TANGENT_FRAME). The height h = bumpHeight · h̃
// (h̃ the dimples, baked over (u, v) into the texture `height`) tilts the normal by its surface
// gradient (Blinn 1978): n' = normalize(n − (h_u / |P_u|) t − (h_v / |P_v|) b), with
//   t  the tangent along dP/du made orthogonal to n (Gram-Schmidt) and unit,
//   b  = w · n × t, w the handedness (so that b points along dP/dv),
//   h_u, h_v  central differences of the texture one texel apart, over the step: ∂h/∂u, ∂h/∂v,
//   |P_u| = 2π sin θ, |P_v| = π  on the unit sphere (θ = π v): the differences per unit length.
// At a pole |P_u| → 0 (the u direction has no length there): the u term is dropped, as bump.frag
// does, so there is no division by zero; n and t have floors too. Then Lambert + Blinn-Phong.
precision highp float;

uniform sampler2D height;      // h̃ in r, over (u, v); repeats in u
uniform vec2 heightSize;       // the texture's texels in u and v
uniform float bumpHeight;      // the amplitude
uniform vec4 lightWorldPosition;  // w = 0: a direction towards the light
uniform vec3 cameraPosition;
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;

in vec3 P;
in vec3 N;
in vec4 T;
in vec2 uv;
out vec4 fragColor;

const float PI = 3.141592653589793;

float H(vec2 t) { return bumpHeight * texture(height, t).r; }

void main()
{
  vec3 n = dot(N, N) > 1e-20 ? normalize(N) : vec3(0.0, 1.0, 0.0);
  // The tangent frame.
  vec3 t = T.xyz - dot(T.xyz, n) * n;
  t = dot(t, t) > 1e-20 ? normalize(t)
                        : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 b = T.w * cross(n, t);
  // The height's derivatives by central differences, one texel each way.
  vec2 d = 1.0 / heightSize;
  float hu = (H(uv + vec2(d.x, 0.0)) - H(uv - vec2(d.x, 0.0))) / (2.0 * d.x);
  float hv = (H(uv + vec2(0.0, d.y)) - H(uv - vec2(0.0, d.y))) / (2.0 * d.y);
  // Per unit length along the surface.
  float lu = 2.0 * PI * sin(PI * uv.y);
  float lv = PI;
  vec3 ns = normalize(n - (lu > 1e-4 ? hu / lu : 0.0) * t - (hv / lv) * b);

  vec3 l = normalize(lightWorldPosition.xyz - lightWorldPosition.w * P);
  vec3 e = normalize(cameraPosition - P);
  vec3 h = normalize(l + e);
  float kd = max(dot(ns, l), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(ns, h), 0.0), shininess) : 0.0;
  fragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
