// vertex shader

attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec3 N, L, E;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;

void main()
{
    vec3 pos = (modelViewMatrix * vPosition).xyz;
    vec3 light = lightPosition.xyz;
    L = light - lightPosition.w * pos;
    E = -pos;
    N = normalMatrix * vNormal;
    gl_Position = projectionMatrix * modelViewMatrix *
                  vPosition;
}
