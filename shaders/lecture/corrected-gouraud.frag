// fragment shader
precision highp float;

varying vec4 fColor;

void main()
{
    gl_FragColor = fColor;
}
