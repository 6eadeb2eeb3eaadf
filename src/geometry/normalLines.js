/**
 * Normals made visible: line segments (for gl.LINES) from a point along its unit normal, as the
 * slides draw them ("Vetor normal", "Tonalização de malhas"): a face's normal from its centroid,
 * a vertex's from the vertex. Pure functions over typed arrays, built once per mesh.
 *
 * Extremes: a zero or non-finite normal (a zero-area face, an isolated vertex) gets no segment,
 * rather than a zero-length line whose rasterisation is left to the implementation.
 */
import { faceNormals } from './normals.js';

/**
 * Segments p_i -> p_i + length * n_i, two xyz points each, for every usable normal.
 * @param {ArrayLike<number>} points  3 floats a point
 * @param {ArrayLike<number>} normals  3 floats a point, unit (or zero where there is none)
 * @param {number} length  in model units
 * @returns {Float32Array} 6 floats a segment; fewer segments than points where normals are unusable
 */
export function normalSegments(points, normals, length) {
  const n = Math.floor(points.length / 3);
  const out = new Float32Array(n * 6);
  let k = 0;
  for (let i = 0; i < n; i++) {
    const x = normals[i * 3];
    const y = normals[i * 3 + 1];
    const z = normals[i * 3 + 2];
    const l = Math.hypot(x, y, z);
    if (!(l > 0 && l < Infinity)) continue;
    const s = length / l;
    for (let c = 0; c < 3; c++) {
      const p = points[i * 3 + c];
      out[k + c] = p;
      out[k + 3 + c] = p + normals[i * 3 + c] * s;
    }
    k += 6;
  }
  return out.subarray(0, k);
}

/**
 * Each triangle's unit normal drawn from its centroid.
 * @param {ArrayLike<number>} positions
 * @param {ArrayLike<number>} indices
 * @param {number} length
 */
export function faceNormalSegments(positions, indices, length) {
  const nt = Math.floor(indices.length / 3);
  const centroids = new Float32Array(nt * 3);
  for (let t = 0; t < nt; t++)
    for (let c = 0; c < 3; c++)
      centroids[t * 3 + c] =
        (positions[indices[t * 3] * 3 + c] +
          positions[indices[t * 3 + 1] * 3 + c] +
          positions[indices[t * 3 + 2] * 3 + c]) /
        3;
  return normalSegments(centroids, faceNormals(positions, indices), length);
}

/**
 * A length that reads well for a mesh: a fraction of its bounding sphere's radius (about the
 * centroid of its points), or `fraction` itself for an empty or point-sized mesh.
 * @param {ArrayLike<number>} positions
 * @param {number} [fraction]
 */
export function normalLength(positions, fraction = 0.15) {
  const n = Math.floor(positions.length / 3);
  if (n === 0) return fraction;
  let cx = 0;
  let cy = 0;
  let cz = 0;
  for (let i = 0; i < n; i++) {
    cx += positions[i * 3];
    cy += positions[i * 3 + 1];
    cz += positions[i * 3 + 2];
  }
  cx /= n;
  cy /= n;
  cz /= n;
  let r = 0;
  for (let i = 0; i < n; i++)
    r = Math.max(
      r,
      Math.hypot(positions[i * 3] - cx, positions[i * 3 + 1] - cy, positions[i * 3 + 2] - cz),
    );
  return r > 0 && r < Infinity ? r * fraction : fraction;
}
