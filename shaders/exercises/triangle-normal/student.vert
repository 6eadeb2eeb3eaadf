#version 300 es
// Exercise: the triangle normal (slide "Normal de um triângulo"). The sphere is drawn without
// indices: vertex 3t + k is corner k of triangle t, and the texture `corners` holds every
// triangle's three corners in the mesh's stored order (model coordinates): texel 3t + k is
// corner k of triangle t. corner(k) below reads them for this vertex's triangle.
// TODO: write N, the triangle's unit OUTWARD normal in eye coordinates, from p0, p1, p2. The
// stored order is counter-clockwise seen from outside: (p1 - p0) x (p2 - p0) points out (the
// slide's (p2 - p0) x (p1 - p0) names the corners otherwise: with the stored order it points in).
// Take it to eye coordinates with normalMatrix and make it unit; where the cross product's length
// is at most 1e-12 (a zero-area triangle), write N = vec3(0.0): never a NaN.
precision highp float;

in vec4 vPosition;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;          // eye: inverse transpose of the model-view's 3 x 3
uniform vec4 lightPosition;         // eye coordinates; w = 0: a direction towards the light
uniform highp sampler2D corners;    // RGBA32F, width 3 x triangles, height 1

flat out vec3 N;                    // the face's normal: one value for the whole triangle
out vec3 L;                         // towards the light (eye coordinates)

/** Corner k (0, 1, 2) of this vertex's triangle, model coordinates. */
vec3 corner(int k)
{
  return texelFetch(corners, ivec2(3 * (gl_VertexID / 3) + k, 0), 0).xyz;
}

void main()
{
  vec3 p0 = corner(0), p1 = corner(1), p2 = corner(2);
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  N = vec3(0.0, 0.0, 1.0);          // TODO: the face's outward unit normal, eye coordinates
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
