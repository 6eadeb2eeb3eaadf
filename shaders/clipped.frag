// Where a channel clips (slide "Modelo Blinn-Phong": the terms add up and can pass 1): the frame,
// rendered unclamped into a float target, shown as the canvas would show it (clamped to [0, 1]),
// with magenta and black stripes over every pixel where some channel is above 1.
precision highp float;

uniform sampler2D image;

varying vec2 ndc;

void main()
{
  vec3 c = texture2D(image, ndc * 0.5 + 0.5).rgb;
  bool clipped = any(greaterThan(c, vec3(1.0)));
  float stripe = mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 4.0), 2.0);
  gl_FragColor = vec4(clipped ? mix(vec3(0.0), vec3(1.0, 0.0, 1.0), stripe) : clamp(c, 0.0, 1.0), 1.0);
}
