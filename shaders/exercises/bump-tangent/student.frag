#version 300 es
// Exercise: bump mapping in the tangent frame (slide "Mapeamento de rugosidade"). Today this
// shades the smooth sphere: the normal is not perturbed. The height is h = bumpHeight · h̃, h̃ the
// texture `height` (red channel) over (u, v); the surface is the unit sphere, u = φ / 2π around
// the pole axis and v = θ / π from the pole.
// TODO, in main():
//   1. the tangent frame: t = T.xyz made orthogonal to n (Gram-Schmidt: t − (t·n) n) and unit;
//      b = w · n × t, w = T.w the handedness (b then points along dP/dv);
//   2. the height's derivatives by central differences one texel apart (1 / heightSize):
//      h_u = (H(u + du, v) − H(u − du, v)) / (2 du), h_v likewise in v;
//   3. per unit length along the surface: |P_u| = 2π sin θ (θ = π v), |P_v| = π, and
//      n' = normalize(n − (h_u / |P_u|) t − (h_v / |P_v|) b);
//      at a pole |P_u| → 0: drop the u term there (where |P_u| ≤ 1e-4), never divide by zero;
//   4. shade with n' instead of n.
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
in vec4 T;     // the tangent along dP/du (world), w the handedness
in vec2 uv;
out vec4 fragColor;

const float PI = 3.141592653589793;

float H(vec2 t) { return bumpHeight * texture(height, t).r; }

void main()
{
  vec3 n = dot(N, N) > 1e-20 ? normalize(N) : vec3(0.0, 1.0, 0.0);
  // TODO: the tangent frame t, b; the differences h_u, h_v; the perturbed normal.
  vec3 ns = n;

  vec3 l = normalize(lightWorldPosition.xyz - lightWorldPosition.w * P);
  vec3 e = normalize(cameraPosition - P);
  vec3 h = normalize(l + e);
  float kd = max(dot(ns, l), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(ns, h), 0.0), shininess) : 0.0;
  fragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
