#version 300 es
// A correct solution written differently: the central differences with textureOffset (whole
// texels, the same places as uv ± 1 / heightSize), times heightSize / 2 instead of over 2 / size,
// the amplitude applied once to the slopes, and |P_u| from cos θ: 2π sqrt(1 − cos² θ).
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
  vec2 slope = 0.5 * bumpHeight * heightSize * vec2(
      textureOffset(height, uv, ivec2(1, 0)).r - textureOffset(height, uv, ivec2(-1, 0)).r,
      textureOffset(height, uv, ivec2(0, 1)).r - textureOffset(height, uv, ivec2(0, -1)).r);
  float hu = slope.x;
  float hv = slope.y;
  // Per unit length along the surface.
  float ct = cos(PI * uv.y);
  float lu = 2.0 * PI * sqrt(max(1.0 - ct * ct, 0.0));
  float lv = PI;
  vec3 ns = normalize(n - (lu > 1e-4 ? hu / lu : 0.0) * t - (hv / lv) * b);

  vec3 l = normalize(lightWorldPosition.xyz - lightWorldPosition.w * P);
  vec3 e = normalize(cameraPosition - P);
  vec3 h = normalize(l + e);
  float kd = max(dot(ns, l), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(ns, h), 0.0), shininess) : 0.0;
  fragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
