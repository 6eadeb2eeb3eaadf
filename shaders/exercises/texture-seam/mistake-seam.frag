#version 300 es
// Known mistake (texture-seam): (u, v) right, but the seam not handled: texture() takes its
// derivatives from u itself, which jumps from 1 to 0 where d.x < 0, d.y = 0, and reads the
// coarsest mip level there: a line of the texture's mean colour along the seam.
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec3 modelPosition;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
  vec3 d = normalize(modelPosition);
  float u = dot(d.xy, d.xy) > 0.0 ? 0.5 + atan(d.y, d.x) / (2.0 * PI) : 0.5;
  float v = 0.5 + asin(clamp(d.z, -1.0, 1.0)) / PI;
  fragColor = vec4(texture(map, vec2(u, v)).rgb, 1.0);
}
