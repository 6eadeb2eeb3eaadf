#version 300 es
// Known mistake: the sphere's normal p / |p| (slide "Vetor normal à esfera", f = p.p - 1) used
// for the torus: right only on the outer and inner equators, where p itself is along grad f.
precision highp float;

uniform mat4 inverseViewProjection;   // clip -> world
uniform mat4 viewMatrix;              // world -> eye
uniform vec3 cameraPosition;          // the eye, in world coordinates
uniform vec4 lightPosition;           // eye coordinates; w = 0: a direction towards the light
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform float shininess;

in vec2 ndc;
out vec4 fragColor;

// The torus around the z axis (as on the page "Superfícies implícitas"):
//   f(p) = (q - R)^2 + z^2 - r^2,  q = sqrt(x^2 + y^2).
const float R = 1.0;   // from the axis to the centre of the tube
const float r = 0.4;   // the radius of the tube

float f(vec3 p)
{
  float a = length(p.xy) - R;
  return a * a + p.z * p.z - r * r;
}

// For the march only: |grad f| = 2 sqrt((q - R)^2 + z^2), so that f / |grad f| estimates the
// distance to the surface (as the site's ray marcher does). Leave it as it is.
float gradientLength(vec3 p)
{
  return 2.0 * length(vec2(length(p.xy) - R, p.z));
}

vec3 normalAt(vec3 p)
{
  float p2 = dot(p, p);
  return p2 > 1e-12 ? p * inversesqrt(p2) : vec3(0.0, 0.0, 1.0);
}

// Blinn-Phong in eye coordinates (slide "Modelo Blinn-Phong"), with n used as it is given: a
// unit normal is expected.
vec3 unit(vec3 v, vec3 fallback)
{
  float v2 = dot(v, v);
  return v2 > 1e-12 ? v * inversesqrt(v2) : fallback;
}

vec3 shade(vec3 n, vec3 pe)
{
  vec3 e = unit(-pe, vec3(0.0, 0.0, 1.0));
  vec3 l = unit(lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pe, n);
  vec3 h = unit(l + e, n);
  float kd = max(dot(l, n), 0.0);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  return ambientProduct.rgb + kd * diffuseProduct.rgb + ks * specularProduct.rgb;
}

void main()
{
  // The ray of this pixel, in world coordinates.
  vec4 far = inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - cameraPosition);
  fragColor = vec4(0.0);   // a miss: alpha 0, the background
  // March inside the bounding sphere (radius 1.5) if the ray meets it.
  float b = dot(cameraPosition, dir);
  float disc = b * b - (dot(cameraPosition, cameraPosition) - 2.25);
  if (disc <= 0.0) return;
  float t = max(0.0, -b - sqrt(disc));
  float tEnd = -b + sqrt(disc);
  for (int i = 0; i < 200; i++) {
    vec3 p = cameraPosition + t * dir;
    float d = f(p) / max(gradientLength(p), 1e-6);
    if (abs(d) < 1e-4) {
      vec3 pe = (viewMatrix * vec4(p, 1.0)).xyz;
      // The world normal to eye coordinates (the camera is rigid: its 3 x 3 part is a rotation).
      vec3 n = mat3(viewMatrix) * normalAt(p);
      fragColor = vec4(shade(n, pe), 1.0);
      return;
    }
    t += 0.7 * d;
    if (t > tEnd) return;
  }
}
