// fragment shader
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;
uniform float shininess;
varying vec3 N, L, E;

void main()
{
vec4 fColor;
vec3 n = normalize( N ), l = normalize( L ), e = normalize( E );
vec3 H = normalize( l + e );
vec4 ambient = ambientProduct;
float Kd = max( dot(l, n), 0.0 );
vec4 diffuse = Kd * diffuseProduct;
float Ks = Kd > 0.0 ? pow( max(dot(n, H), 0.0), shininess ) : 0.0;
vec4 specular = Ks * specularProduct;

fColor = ambient + diffuse +specular;
fColor.a = 1.0;

gl_FragColor = fColor;

}
