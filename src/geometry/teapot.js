/**
 * The Utah teapot (slide "Exemplo com teapot"): Newell's 32 bicubic Bézier patches tessellated at
 * a chosen level per patch, with normals from each patch's own partial derivatives,
 * n = dP/du x dP/dv. Where a patch edge collapses to a point (the lid's knob, the bottom's centre)
 * that cross product vanishes: the tessellator takes the limit direction (parametric.js), so no
 * normal is NaN. (The textbook's own teapot code takes the cross product as is and gets NaN
 * normals in the lid and bottom patches.) Gouraud's averaging is the alternative.
 */
import { PATCHES, VERTICES } from './teapot-data.js';
import { evalPatch } from './bezier.js';
import { tessellate } from './parametric.js';
import { weld, weldIndexed } from './mesh.js';
import { vertexNormals } from './normals.js';

export const PATCH_COUNT = PATCHES.length / 16;

/**
 * Patch k as a parametric surface over [0, 1]^2 with analytic partials.
 * In the table's parameter order dP/du x dP/dv points outwards (orientation +1).
 * @param {number} k
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function teapotPatch(k) {
  const patch = PATCHES.subarray(k * 16, k * 16 + 16);
  return {
    u: [0, 1],
    v: [0, 1],
    seams: false,
    position(out, u, v) {
      evalPatch(VERTICES, patch, u, v, out);
    },
    partials(du, dv, u, v) {
      evalPatch(VERTICES, patch, u, v, undefined, du, dv);
    },
  };
}

/**
 * The control points as an RGBA32F texture's texels, for normals evaluated per fragment
 * (lit.frag's PATCH_NORMALS): 16 texels a row, one row a patch; texel 4 i + j of row k is patch
 * k's control point (row i, column j) in the table's coordinates, w = 1.
 */
export function patchControlTexels() {
  const data = new Float32Array(16 * PATCH_COUNT * 4);
  for (let k = 0; k < PATCH_COUNT; k++)
    for (let c = 0; c < 16; c++) {
      const p = PATCHES[k * 16 + c];
      data.set([VERTICES[p * 3], VERTICES[p * 3 + 1], VERTICES[p * 3 + 2], 1], (k * 16 + c) * 4);
    }
  return { width: 16, height: PATCH_COUNT, data };
}

/**
 * @param {{ level?: number, normals?: 'patch'|'averaged', patchCoords?: boolean }} [opts]
 *   level: divisions of each patch edge (1..64); 'averaged' replaces the patch normals by
 *   Gouraud's average over the welded mesh; patchCoords: each vertex's (u, v, patch), for
 *   normals evaluated per fragment (only built when asked for).
 */
export function createTeapot({ level = 8, normals = 'patch', patchCoords = false } = {}) {
  const n = Math.max(1, Math.min(64, Math.round(level)));
  const parts = [];
  let nv = 0;
  let ni = 0;
  const stats = { limit: 0, fallback: 0 };
  for (let k = 0; k < PATCH_COUNT; k++) {
    const m = tessellate(teapotPatch(k), { nu: n, nv: n });
    stats.limit += m.stats.limit;
    stats.fallback += m.stats.fallback;
    parts.push(m);
    nv += m.positions.length / 3;
    ni += m.indices.length;
  }
  const positions = new Float32Array(nv * 3);
  const nrm = new Float32Array(nv * 3);
  const uvs = new Float32Array(nv * 2);
  const coords = patchCoords ? new Float32Array(nv * 3) : null;
  const all = nv <= 65536 ? new Uint16Array(ni) : new Uint32Array(ni);
  let vo = 0;
  let io = 0;
  for (const [k, m] of parts.entries()) {
    positions.set(m.positions, vo * 3);
    nrm.set(/** @type {Float32Array} */ (m.normals), vo * 3);
    uvs.set(m.uvs, vo * 2);
    if (coords)
      for (let i = 0; i < m.uvs.length / 2; i++) {
        coords[(vo + i) * 3] = m.uvs[i * 2];
        coords[(vo + i) * 3 + 1] = m.uvs[i * 2 + 1];
        coords[(vo + i) * 3 + 2] = k;
      }
    for (let i = 0; i < m.indices.length; i++) all[io + i] = m.indices[i] + vo;
    vo += m.positions.length / 3;
    io += m.indices.length;
  }
  // Collapsed edges leave zero-area triangles (repeated positions): drop them.
  const indices = dropCollapsed(positions, all);
  // Each patch comes numbered by first use (tessellate) and the patches are concatenated in
  // order, so the whole teapot already is: no second renumbering pass.
  /** @type {{ positions: Float32Array, normals: Float32Array, uvs: Float32Array,
   *   indices: Uint16Array|Uint32Array, stats: typeof stats, patchCoords?: Float32Array }} */
  const mesh = { positions, normals: nrm, uvs, indices, stats };
  if (coords) mesh.patchCoords = coords;
  if (normals === 'averaged') {
    // Average over the welded mesh so that patch seams share one normal.
    const w = weldIndexed(positions, indices);
    const avg = vertexNormals(w.positions, w.indices);
    for (let i = 0; i < nv; i++) nrm.set(avg.subarray(w.map[i] * 3, w.map[i] * 3 + 3), i * 3);
  }
  return mesh;
}

/** Drop triangles two of whose corners coincide in position. */
export function dropCollapsed(
  /** @type {Float32Array} */ p,
  /** @type {Uint16Array|Uint32Array} */ idx,
) {
  const { indices: map } = weld(p, { tolerance: 1e-5 });
  const keep = [];
  for (let t = 0; t < idx.length; t += 3) {
    const a = map[idx[t]];
    const b = map[idx[t + 1]];
    const c = map[idx[t + 2]];
    if (a !== b && b !== c && a !== c) keep.push(idx[t], idx[t + 1], idx[t + 2]);
  }
  return idx instanceof Uint16Array ? Uint16Array.from(keep) : Uint32Array.from(keep);
}
