// A fragment shader in Shadertoy style: mainImage, iResolution, iTime, iMouse (GLSL ES 3.00).
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
  vec2 uv = fragCoord / iResolution.xy;
  vec3 col = 0.5 + 0.5 * cos(iTime + uv.xyx + vec3(0.0, 2.0, 4.0));
  vec2 m = iMouse.xy / iResolution.xy;
  col *= 0.6 + 0.4 * smoothstep(0.3, 0.0, length(uv - m));
  fragColor = vec4(col, 1.0);
}
