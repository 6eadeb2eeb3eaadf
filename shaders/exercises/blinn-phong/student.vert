// Exercise: Blinn-Phong per fragment (slide "Gouraud e Phong").
// This is the lecture's per-vertex (Gouraud) vertex shader, corrected: it evaluates the model at
// each vertex and the rasteriser interpolates the colour fColor. Move the model to the fragment
// shader: pass the vectors it needs (N, L, E) as varyings instead of the colour.
attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec4 fColor;              // TODO: varying vec3 N, L, E; instead
uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;       // eye coordinates; w = 0: a direction towards the light
uniform float shininess;

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  // TODO: from here to fColor, the model moves to the fragment shader.
  vec3 L = normalize(lightPosition.xyz - lightPosition.w * pos);
  vec3 E = normalize(-pos);
  vec3 H = normalize(L + E);
  vec3 N = normalize(normalMatrix * vNormal);
  float Kd = max(dot(L, N), 0.0);
  float Ks = Kd > 0.0 ? pow(max(dot(N, H), 0.0), shininess) : 0.0;
  fColor = ambientProduct + Kd * diffuseProduct + Ks * specularProduct;
  fColor.a = 1.0;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
