#version 300 es
// Exercise: texture coordinates on the sphere and its seam (slide "Mapeamento de textura"), the
// fragment shader. No lighting: the picture is the texture's colour.
// TODO 1: (u, v) from d, the unit direction of the model-space position (poles on z):
//   u = 1/2 + atan(d.y, d.x) / (2 pi)   (in [0, 1]; it jumps from 1 to 0 where d.x < 0, d.y = 0)
//   v = 1/2 + asin(d.z) / pi            (0 at the south pole d.z = -1, 1 at the north pole)
// Keep the poles safe: atan(0, 0) is undefined and asin of a value past 1 is NaN.
// TODO 2: the seam. texture() takes the mipmap level from the screen-space derivatives of (u, v);
// where u jumps from 1 to 0 they are huge, the coarsest level is read, and a line of wrong colour
// runs along the seam. Give the lookup (textureGrad) the derivatives (dFdx, dFdy) of a u that is
// continuous there, e.g. Tarini's: of u and fract(u + 0.5) - 0.5 (the same texel, repeat wrapping)
// take the derivatives of the one whose fwidth is smaller, at each fragment.
precision highp float;
precision highp sampler2D;

uniform sampler2D map;      // the uv grid: mipmapped, trilinear, repeat wrapping

in vec3 modelPosition;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
  vec3 d = normalize(modelPosition);
  float u = 0.0;            // TODO 1
  float v = 0.0;            // TODO 1
  fragColor = vec4(texture(map, vec2(u, v)).rgb, 1.0);   // TODO 2
}
