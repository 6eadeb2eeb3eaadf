/**
 * Two triangles covering clip space, for full-screen passes (ray marching, image comparison, the
 * playground). One shared, read-only mesh.
 */
export const FULL_SCREEN_QUAD = Object.freeze({
  positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
  indices: new Uint16Array([0, 1, 2, 0, 2, 3]),
});
