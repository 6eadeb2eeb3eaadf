// A fragment shader in The Book of Shaders / glslCanvas style: u_resolution, u_time, u_mouse.
#ifdef GL_ES
precision highp float;
#endif

uniform vec2 u_resolution;
uniform vec2 u_mouse;
uniform float u_time;

void main() {
  vec2 st = gl_FragCoord.xy / u_resolution.xy;
  vec2 m = u_mouse / u_resolution;
  // Distances measured in heights, so that the ring is round on a canvas of any shape (The
  // Book of Shaders' chapter on shapes scales st.x by the same ratio).
  vec2 aspect = vec2(u_resolution.x / u_resolution.y, 1.0);
  float d = distance(st * aspect, m * aspect);
  vec3 color = vec3(st.x, st.y, abs(sin(u_time)));
  color *= smoothstep(0.0, 0.02, abs(d - 0.25));
  gl_FragColor = vec4(color, 1.0);
}
