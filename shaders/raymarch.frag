// Implicit surfaces rendered exactly: a ray per pixel, sphere tracing with the distance estimate
// f / |grad f|, and the normal as the analytic gradient (slides "Vetor normal à esfera",
// "Superfícies implícitas"). SURFACE: 0 sphere, 1 ellipsoid, 2 torus, 3 superquadric.
precision highp float;

uniform mat4 inverseViewProjection;
uniform mat4 viewMatrix;
uniform mat3 normalMatrix;   // the view's rotation (rigid camera)
uniform vec3 eyePosition;
uniform vec3 shape;          // ellipsoid semi-axes / torus (R, r, -) / superquadric (e1, e2, -)
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform vec4 lightPosition;
uniform vec3 attenuation;
uniform float shininess;
uniform vec3 background;

varying vec2 ndc;

#include <blinn_phong>

float spow(float x, float p) { return pow(max(abs(x), 1e-30), p); }

float f(vec3 p) {
#if SURFACE == 0
  return dot(p, p) - 1.0;
#elif SURFACE == 1
  vec3 q = p / shape;
  return dot(q, q) - 1.0;
#elif SURFACE == 2
  float a = length(p.xy) - shape.x;
  return a * a + p.z * p.z - shape.y * shape.y;
#else
  float e1 = shape.x, e2 = shape.y;
  return pow(spow(p.x, 2.0 / e2) + spow(p.y, 2.0 / e2), e2 / e1) + spow(p.z, 2.0 / e1) - 1.0;
#endif
}

vec3 gradient(vec3 p) {
#if SURFACE == 0
  return 2.0 * p;
#elif SURFACE == 1
  return 2.0 * p / (shape * shape);
#elif SURFACE == 2
  float q = length(p.xy);
  float k = q > 0.0 ? 2.0 * (q - shape.x) / q : 0.0;
  return vec3(k * p.xy, 2.0 * p.z);
#else
  float e1 = shape.x, e2 = shape.y;
  float s = spow(p.x, 2.0 / e2) + spow(p.y, 2.0 / e2);
  float outer = (e2 / e1) * pow(max(s, 1e-30), e2 / e1 - 1.0) * (2.0 / e2);
  return vec3(outer * sign(p.x) * spow(p.x, 2.0 / e2 - 1.0),
              outer * sign(p.y) * spow(p.y, 2.0 / e2 - 1.0),
              (2.0 / e1) * sign(p.z) * spow(p.z, 2.0 / e1 - 1.0));
#endif
}

void main()
{
  vec4 far = inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - eyePosition);
  // Start on the bounding sphere (radius 2), if the ray meets it.
  float b = dot(eyePosition, dir);
  float c = dot(eyePosition, eyePosition) - 4.0;
  float disc = b * b - c;
  vec3 color = background;
  if (disc > 0.0) {
    float t = max(0.0, -b - sqrt(disc));
    float tEnd = -b + sqrt(disc);
    for (int i = 0; i < 160; i++) {
      vec3 p = eyePosition + t * dir;
      vec3 g = gradient(p);
      float d = f(p) / max(length(g), 1e-6);
      if (abs(d) < 1e-4) {
        vec3 pe = (viewMatrix * vec4(p, 1.0)).xyz;
        vec3 N = normalMatrix * g;
        vec3 L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pe;
        color = blinnPhong(N, L, -pe, lightPosition.w, ambientProduct, diffuseProduct,
                           specularProduct, shininess, attenuation);
        break;
      }
      t += 0.7 * d;
      if (t > tEnd) break;
    }
  }
  gl_FragColor = vec4(color, 1.0);
}
