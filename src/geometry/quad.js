/**
 * Two triangles covering clip space, for full-screen passes (ray marching, image comparison, the
 * playground). One shared, read-only mesh.
 */
export const FULL_SCREEN_QUAD = Object.freeze({
  positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
  indices: new Uint16Array([0, 1, 2, 0, 2, 3]),
});

/**
 * A disc of radius r in the z = 0 plane, centred at the origin, as a fan of `segments` indexed
 * triangles, counter-clockwise seen from +z (a stencil mask in clip space). segments < 3 is
 * raised to 3.
 * @param {number} [radius] @param {number} [segments]
 */
export function createDisc(radius = 1, segments = 64) {
  const n = Math.max(3, Math.floor(segments));
  const positions = new Float32Array((n + 1) * 3);
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    positions[3 + i * 3] = radius * Math.cos(a);
    positions[4 + i * 3] = radius * Math.sin(a);
  }
  const indices = new Uint16Array(n * 3);
  for (let i = 0; i < n; i++) {
    indices[i * 3] = 0;
    indices[i * 3 + 1] = 1 + i;
    indices[i * 3 + 2] = 1 + ((i + 1) % n);
  }
  return { positions, indices };
}

/**
 * A w × h rectangle in the z = 0 plane facing +z, centred, with uvs (0, 0) at the lower left
 * and normals +z: a picture for a texture (the render-to-texture page).
 * @param {number} [width] @param {number} [height]
 */
export function createPlane(width = 2, height = 2) {
  const x = width / 2;
  const y = height / 2;
  return {
    positions: new Float32Array([-x, -y, 0, x, -y, 0, x, y, 0, -x, y, 0]),
    normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
    uvs: new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]),
    indices: new Uint16Array([0, 1, 2, 0, 2, 3]),
  };
}
