#version 300 es
// Known mistake (texture-seam): the mesh's interpolated (u, v) read as they are. The tessellator
// (src/geometry/parametric.js) has its own convention: u from 0 at +x (not at -x), v from 0 at the
// north pole (not the south): the texture turned half a turn and upside down. (It has no seam
// line: its seam vertices are doubled, u = 0 and u = 1, so no triangle spans the jump.)
precision highp float;
precision highp sampler2D;

uniform sampler2D map;

in vec2 texCoord;

out vec4 fragColor;

void main()
{
  fragColor = vec4(texture(map, texCoord).rgb, 1.0);
}
