#version 300 es
// A correct solution written differently: the frame built the other way round and used as a
// matrix. b = w · normalize(n × T) first (n × T is orthogonal to n whatever T's part along n, so
// it needs no Gram-Schmidt), then t = w · b × n (unit: b and n are orthonormal), and the
// perturbed normal as TBN times the tangent-space normal (−h_u/|P_u|, −h_v/|P_v|, 1).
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
  // The tangent frame, b first.
  vec3 c = cross(n, T.xyz);
  c = dot(c, c) > 1e-20 ? normalize(c)
                        : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 b = T.w * c;
  vec3 t = T.w * cross(b, n);
  mat3 TBN = mat3(t, b, n);
  // The height's derivatives by central differences, one texel each way.
  vec2 d = 1.0 / heightSize;
  float hu = (H(uv + vec2(d.x, 0.0)) - H(uv - vec2(d.x, 0.0))) / (2.0 * d.x);
  float hv = (H(uv + vec2(0.0, d.y)) - H(uv - vec2(0.0, d.y))) / (2.0 * d.y);
  // Per unit length along the surface.
  float lu = 2.0 * PI * sin(PI * uv.y);
  float lv = PI;
  vec3 ns = normalize(TBN * vec3(lu > 1e-4 ? -hu / lu : 0.0, -hv / lv, 1.0));

  vec3 l = normalize(lightWorldPosition.xyz - lightWorldPosition.w * P);
  vec3 e = normalize(cameraPosition - P);
  vec3 h = normalize(l + e);
  float kd = max(dot(ns, l), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(ns, h), 0.0), shininess) : 0.0;
  fragColor = vec4((ambientProduct + kd * diffuseProduct + ks * specularProduct).rgb, 1.0);
}
