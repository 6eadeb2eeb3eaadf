// vertex shader
attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec4 fColor;
uniform vec4 ambientProduct, diffuseProduct,
           specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform float shininess;

void main()
{
vec3 pos = (modelViewMatrix * vPosition).xyz;
vec3 light = lightPosition.xyz;
vec3 L = normalize( light - lightPosition.w * pos );
vec3 E = normalize( -pos );
vec3 H = normalize( L + E );

// Transform vertex normal into eye coordinates
vec3 N = normalize( normalMatrix *
    vNormal );

// Compute terms in the illumination equation
vec4 ambient = ambientProduct;

float Kd = max( dot(L, N), 0.0 );
vec4 diffuse = Kd * diffuseProduct;
float Ks = Kd > 0.0 ? pow( max(dot(N, H), 0.0), shininess ) : 0.0;
vec4 specular = Ks * specularProduct;

gl_Position = projectionMatrix * modelViewMatrix *
              vPosition;
fColor = ambient + diffuse + specular;
fColor.a = 1.0;
}
