// The interpolated colour as it is or, with bands > 0, rounded to that many levels a channel, so
// that the varying's interpolation shows: the bands' edges are lines of equal colour, straight
// inside each triangle (the varying is linear there) and bent where triangles meet.
precision highp float;

varying vec4 fColor;

uniform float bands;

void main()
{
  vec3 c = clamp(fColor.rgb, 0.0, 1.0);
  gl_FragColor = vec4(bands > 0.0 ? floor(c * bands + 0.5) / bands : c, 1.0);
}
