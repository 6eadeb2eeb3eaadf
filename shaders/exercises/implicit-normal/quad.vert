#version 300 es
// A full-screen pair of triangles for the ray marcher, as shaders/fullscreen.vert (GLSL ES 3.00):
// clip-space positions straight through, and each pixel's ndc for its ray.
in vec4 vPosition;
out vec2 ndc;

void main()
{
  ndc = vPosition.xy;
  gl_Position = vec4(vPosition.xy, 0.0, 1.0);
}
