#version 300 es
// The playground's full-screen quad for Shadertoy-style (GLSL ES 3.00) fragment shaders.
in vec4 vPosition;

void main()
{
  gl_Position = vec4(vPosition.xy, 0.0, 1.0);
}
