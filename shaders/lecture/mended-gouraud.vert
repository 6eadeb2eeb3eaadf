// The lecture's per-vertex shader with only its compile errors mended:
// `void main() {` restored, mat4 * vec4, vec4 for Vec4, the declared uniform names.
// Still wrong on purpose: L and E reversed, normal by the model-view, no specular cut.
attribute vec4 vPosition;
attribute vec4 vNormal;
varying vec4 fColor;
uniform vec4 ambientProduct, diffuseProduct,
           specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform vec4 lightPosition;
uniform float shininess;

void main()
{
vec3 pos = (modelViewMatrix * vPosition).xyz;
vec3 light = lightPosition.xyz;
vec3 L = normalize( pos - light );
vec3 E = normalize( pos );
vec3 H = normalize( L + E );

// Transform vertex normal into eye coordinates
vec3 N = normalize( (modelViewMatrix *
    vNormal).xyz );

// Compute terms in the illumination equation
vec4 ambient = ambientProduct;

float Kd = max( dot(L, N), 0.0 );
vec4 diffuse = Kd * diffuseProduct;
float Ks = pow( max(dot(N, H), 0.0), shininess );
vec4 specular = Ks * specularProduct;

gl_Position = projectionMatrix * modelViewMatrix *
              vPosition;
fColor = ambient + diffuse + specular;
fColor.a = 1.0;
}
