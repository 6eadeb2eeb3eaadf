// vertex shader
attribute vec4 vPosition;
attribute vec4 vNormal;
varying vec4 fColor;
uniform vec4 ambientProduct, diffuseProduct,
           specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform vec4 lightPosition;
uniform float shininess;

// ...

vec3 pos = modelViewMatrix * vPosition.xyz;
vec3 light = lightPosition.xyz;
vec3 L = normalize( pos - light );
vec3 E = normalize( pos );
vec3 H = normalize( L + E );

// Transform vertex normal into eye coordinates
vec3 N = normalize( (modelViewMatrix *
    vNormal).xyz );

// Compute terms in the illumination equation
vec4 ambient = AmbientProduct;

float Kd = max( dot(L, N), 0.0 );
Vec4 diffuse = Kd * DiffuseProduct;
float Ks = pow( max(dot(N, H), 0.0), Shininess );
Vec4 specular = Ks * SpecularProduct;

gl_Position = projectionMatrix * modelViewMatrix *
              vPosition;
fColor = ambient + diffuse + specular;
fColor.a = 1.0;
}
