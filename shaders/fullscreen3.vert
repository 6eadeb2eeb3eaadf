#version 300 es
// A full-screen triangle pair in GLSL ES 3.00 (for passes whose fragment shader writes a highp
// output: ES 1.00's gl_FragColor is mediump, and Mesa's llvmpipe stores it through half floats).
in vec4 vPosition;
out vec2 ndc;

void main()
{
  ndc = vPosition.xy;
  gl_Position = vec4(vPosition.xy, 0.0, 1.0);
}
