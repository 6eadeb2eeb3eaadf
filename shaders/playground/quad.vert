// The playground's full-screen quad (GLSL ES 1.00 and 3.00 fragment shaders both link with it).
attribute vec4 vPosition;

void main()
{
  gl_Position = vec4(vPosition.xy, 0.0, 1.0);
}
