// vertex shader

attribute vec4 vPosition;
attribute vec4 vNormal;
varying vec3 N, L, E;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform vec4 lightPosition;

// ...

void main()
{
    vec3 pos = modelViewMatrix * vPosition.xyz;
    vec3 light = lightPosition.xyz;
    L = normalize( pos - light );
    E = normalize( pos );
    N = normalize( (modelViewMatrix * vNormal).xyz );
    gl_Position = projectionMatrix * modelViewMatrix *
                  vPosition;
};
