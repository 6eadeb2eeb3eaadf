/**
 * Triangle and vertex normals (slides "Normal de um triângulo", "Vetor normal",
 * "Tonalização de malhas").
 *
 * Winding: a triangle p0, p1, p2 that is counter-clockwise seen from outside has the outward normal
 * (p1 - p0) x (p2 - p0). The slide's formula, (p2 - p0) x (p1 - p0), is its negative: it points
 * inwards for counter-clockwise triangles (`lectureTriangleNormal` keeps it, to show that).
 *
 * Extremes: a zero-area triangle (|e1 x e2| <= DEGENERATE * |e1| |e2|, i.e. its angle's sine below
 * float32 noise) has no normal: faceNormals gives (0, 0, 0) for it and it adds nothing to its
 * vertices. A vertex with no (non-degenerate) triangle, or whose normals cancel, gets
 * FALLBACK_NORMAL = (0, 0, 1). Scale does not matter (1e-6 and 1e6 behave alike).
 */

import { unweld } from './mesh.js';
import { areaVertexNormalsWasm } from './normalsWasm.js';

/** Above this many triangles, area weighting runs in the WebAssembly kernel where available. */
const WASM_MIN_TRIANGLES = 20000;

const DEGENERATE = 1e-7;
const FALLBACK_NORMAL = Object.freeze([0, 0, 1]);

/**
 * Outward unit normal of the counter-clockwise triangle (p0, p1, p2); zero when degenerate.
 * @param {number[]|Float32Array|Float64Array} out
 * @param {ArrayLike<number>} p0 @param {ArrayLike<number>} p1 @param {ArrayLike<number>} p2
 */
export function triangleNormal(out, p0, p1, p2) {
  const ax = p1[0] - p0[0];
  const ay = p1[1] - p0[1];
  const az = p1[2] - p0[2];
  const bx = p2[0] - p0[0];
  const by = p2[1] - p0[1];
  const bz = p2[2] - p0[2];
  const nx = ay * bz - az * by;
  const ny = az * bx - ax * bz;
  const nz = ax * by - ay * bx;
  const len = Math.hypot(nx, ny, nz);
  if (!(len > DEGENERATE * Math.hypot(ax, ay, az) * Math.hypot(bx, by, bz))) {
    out[0] = out[1] = out[2] = 0;
    return out;
  }
  out[0] = nx / len;
  out[1] = ny / len;
  out[2] = nz / len;
  return out;
}

/**
 * The slide's formula as printed: (p2 - p0) x (p1 - p0), normalised. Which way it points depends
 * on what p0, p1, p2 name: the corners in stored (counter-clockwise) order, and it is the inward
 * normal; the vertices verts[0], verts[1], verts[2] of the slide's tables, whose first triangle
 * is stored tInd[0] = 0, 2, 1, and it is that triangle's outward normal.
 * @param {number[]|Float32Array|Float64Array} out
 * @param {ArrayLike<number>} p0 @param {ArrayLike<number>} p1 @param {ArrayLike<number>} p2
 */
export function lectureTriangleNormal(out, p0, p1, p2) {
  return triangleNormal(out, p0, p2, p1);
}

/**
 * One unit normal a triangle (zero for degenerate ones).
 * @param {ArrayLike<number>} p positions
 * @param {ArrayLike<number>} idx indices
 * @param {Float32Array} [out]
 */
export function faceNormals(p, idx, out = new Float32Array(idx.length)) {
  const nt = idx.length / 3;
  for (let t = 0; t < nt; t++) {
    const a = idx[t * 3] * 3;
    const b = idx[t * 3 + 1] * 3;
    const c = idx[t * 3 + 2] * 3;
    const ax = p[b] - p[a];
    const ay = p[b + 1] - p[a + 1];
    const az = p[b + 2] - p[a + 2];
    const bx = p[c] - p[a];
    const by = p[c + 1] - p[a + 1];
    const bz = p[c + 2] - p[a + 2];
    const nx = ay * bz - az * by;
    const ny = az * bx - ax * bz;
    const nz = ax * by - ay * bx;
    const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
    const ok =
      len > DEGENERATE * Math.sqrt((ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz));
    const s = ok ? 1 / len : 0;
    out[t * 3] = nx * s;
    out[t * 3 + 1] = ny * s;
    out[t * 3 + 2] = nz * s;
  }
  return out;
}

/** @typedef {'unweighted'|'area'|'angle'} Weighting */

/**
 * Accumulator with a stride of 4 floats a vertex (index << 2: aligned, no multiply), reused
 * between calls and grown when needed.
 */
let scratch = new Float32Array(0);
function accumulator(/** @type {number} */ nv) {
  if (scratch.length < nv * 4) scratch = new Float32Array(nv * 4);
  const acc = scratch.subarray(0, nv * 4);
  acc.fill(0);
  return acc;
}

/**
 * Smooth vertex normals by averaging the normals of the triangles around each vertex:
 * - 'unweighted': Gouraud's average of unit face normals, as on the slide, n = sum n_i / |sum n_i|;
 * - 'area': each face normal weighted by the triangle's area (the raw cross product);
 * - 'angle': weighted by the triangle's angle at the vertex (Thürmer and Wüthrich 1998).
 * One pass over the triangles into an accumulator, one over the vertices into `out`.
 * @param {ArrayLike<number>} p positions
 * @param {ArrayLike<number>} idx indices
 * @param {{ weighting?: Weighting, out?: Float32Array, kernel?: 'auto'|'js'|'wasm' }} [opts]
 *   kernel: area weighting on large meshes runs in WebAssembly ('auto'); 'js' forces this file's loop
 */
export function vertexNormals(p, idx, { weighting = 'unweighted', out, kernel = 'auto' } = {}) {
  if (
    weighting === 'area' &&
    kernel !== 'js' &&
    (kernel === 'wasm' || idx.length / 3 >= WASM_MIN_TRIANGLES) &&
    p instanceof Float32Array &&
    (idx instanceof Uint32Array || idx instanceof Uint16Array)
  ) {
    const r = areaVertexNormalsWasm(p, idx, out);
    if (r) return r;
  }
  const nv = p.length / 3;
  const n = out ?? new Float32Array(nv * 3);
  const acc = accumulator(nv);
  if (weighting === 'area') accumulateArea(p, idx, acc);
  else if (weighting === 'unweighted') accumulateUnweighted(p, idx, acc);
  else accumulateAngle(p, idx, acc);
  return normalizeInto(n, acc);
}

/** @param {ArrayLike<number>} p @param {ArrayLike<number>} idx @param {Float32Array} acc */
function accumulateArea(p, idx, acc) {
  const len = idx.length;
  for (let t = 0; t < len; t += 3) {
    const i0 = idx[t];
    const i1 = idx[t + 1];
    const i2 = idx[t + 2];
    const a = i0 * 3;
    const b = i1 * 3;
    const c = i2 * 3;
    const x0 = p[a];
    const y0 = p[a + 1];
    const z0 = p[a + 2];
    const ax = p[b] - x0;
    const ay = p[b + 1] - y0;
    const az = p[b + 2] - z0;
    const bx = p[c] - x0;
    const by = p[c + 1] - y0;
    const bz = p[c + 2] - z0;
    const nx = ay * bz - az * by;
    const ny = az * bx - ax * bz;
    const nz = ax * by - ay * bx;
    const A = i0 << 2;
    const B = i1 << 2;
    const C = i2 << 2;
    acc[A] += nx;
    acc[A + 1] += ny;
    acc[A + 2] += nz;
    acc[B] += nx;
    acc[B + 1] += ny;
    acc[B + 2] += nz;
    acc[C] += nx;
    acc[C + 1] += ny;
    acc[C + 2] += nz;
  }
}

/** @param {ArrayLike<number>} p @param {ArrayLike<number>} idx @param {Float32Array} acc */
function accumulateUnweighted(p, idx, acc) {
  const len = idx.length;
  const d2 = DEGENERATE * DEGENERATE;
  for (let t = 0; t < len; t += 3) {
    const i0 = idx[t];
    const i1 = idx[t + 1];
    const i2 = idx[t + 2];
    const a = i0 * 3;
    const b = i1 * 3;
    const c = i2 * 3;
    const x0 = p[a];
    const y0 = p[a + 1];
    const z0 = p[a + 2];
    const ax = p[b] - x0;
    const ay = p[b + 1] - y0;
    const az = p[b + 2] - z0;
    const bx = p[c] - x0;
    const by = p[c + 1] - y0;
    const bz = p[c + 2] - z0;
    const nx = ay * bz - az * by;
    const ny = az * bx - ax * bz;
    const nz = ax * by - ay * bx;
    const len2 = nx * nx + ny * ny + nz * nz;
    // Degenerate: sin(angle)^2 below DEGENERATE^2 (scale-free); contributes nothing.
    if (!(len2 > d2 * (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz))) continue;
    const s = 1 / Math.sqrt(len2);
    const ux = nx * s;
    const uy = ny * s;
    const uz = nz * s;
    const A = i0 << 2;
    const B = i1 << 2;
    const C = i2 << 2;
    acc[A] += ux;
    acc[A + 1] += uy;
    acc[A + 2] += uz;
    acc[B] += ux;
    acc[B + 1] += uy;
    acc[B + 2] += uz;
    acc[C] += ux;
    acc[C + 1] += uy;
    acc[C + 2] += uz;
  }
}

/** @param {ArrayLike<number>} p @param {ArrayLike<number>} idx @param {Float32Array} acc */
function accumulateAngle(p, idx, acc) {
  const v = [0, 0, 0];
  const corner = [0, 0, 0];
  for (let t = 0; t < idx.length; t += 3) {
    v[0] = idx[t] * 3;
    v[1] = idx[t + 1] * 3;
    v[2] = idx[t + 2] * 3;
    const e1x = p[v[1]] - p[v[0]];
    const e1y = p[v[1] + 1] - p[v[0] + 1];
    const e1z = p[v[1] + 2] - p[v[0] + 2];
    const e2x = p[v[2]] - p[v[0]];
    const e2y = p[v[2] + 1] - p[v[0] + 1];
    const e2z = p[v[2] + 2] - p[v[0] + 2];
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    const len = Math.hypot(nx, ny, nz);
    if (!(len > DEGENERATE * Math.hypot(e1x, e1y, e1z) * Math.hypot(e2x, e2y, e2z))) continue;
    for (let k = 0; k < 3; k++) {
      const o = v[k];
      const q = v[(k + 1) % 3];
      const r = v[(k + 2) % 3];
      const ux = p[q] - p[o];
      const uy = p[q + 1] - p[o + 1];
      const uz = p[q + 2] - p[o + 2];
      const wx = p[r] - p[o];
      const wy = p[r + 1] - p[o + 1];
      const wz = p[r + 2] - p[o + 2];
      // The angle by atan2(|u x w|, u . w): accurate for tiny and near-straight angles.
      const cx = uy * wz - uz * wy;
      const cy = uz * wx - ux * wz;
      const cz = ux * wy - uy * wx;
      corner[k] = Math.atan2(Math.hypot(cx, cy, cz), ux * wx + uy * wy + uz * wz);
    }
    for (let k = 0; k < 3; k++) {
      const w = corner[k] / len;
      const o = (v[k] / 3) << 2;
      acc[o] += nx * w;
      acc[o + 1] += ny * w;
      acc[o + 2] += nz * w;
    }
  }
}

/**
 * out (stride 3) = normalised acc (stride 4); zero or non-finite sums become FALLBACK_NORMAL.
 * @param {Float32Array} out @param {Float32Array} acc
 */
function normalizeInto(out, acc) {
  const nv = out.length / 3;
  for (let i = 0; i < nv; i++) {
    const x = acc[i << 2];
    const y = acc[(i << 2) + 1];
    const z = acc[(i << 2) + 2];
    const l2 = x * x + y * y + z * z;
    const o = i * 3;
    if (l2 > 0 && l2 < Infinity) {
      const s = 1 / Math.sqrt(l2);
      out[o] = x * s;
      out[o + 1] = y * s;
      out[o + 2] = z * s;
    } else {
      out[o] = FALLBACK_NORMAL[0];
      out[o + 1] = FALLBACK_NORMAL[1];
      out[o + 2] = FALLBACK_NORMAL[2];
    }
  }
  return out;
}

/**
 * Normalise every 3-vector in place; zero (or non-finite) ones become FALLBACK_NORMAL.
 * The squared length is formed in float64 from float32 components, which can neither overflow
 * (3.4e38^2 * 3 < 1.8e308) nor underflow to 0 for a non-zero float32 (1.4e-45^2 = 2e-90), so
 * lengths from 1e-30 to 1e30 normalise exactly like 1.
 * @param {Float32Array} n
 */
function normalizeAll(n) {
  const len = n.length;
  for (let i = 0; i < len; i += 3) {
    const x = n[i];
    const y = n[i + 1];
    const z = n[i + 2];
    const l2 = x * x + y * y + z * z;
    if (l2 > 0 && l2 < Infinity) {
      const s = 1 / Math.sqrt(l2);
      n[i] = x * s;
      n[i + 1] = y * s;
      n[i + 2] = z * s;
    } else {
      n[i] = FALLBACK_NORMAL[0];
      n[i + 1] = FALLBACK_NORMAL[1];
      n[i + 2] = FALLBACK_NORMAL[2];
    }
  }
  return n;
}

/**
 * Split vertices where the faces around them meet at more than `creaseDegrees`: each corner's
 * normal averages only the faces around its vertex within the crease angle of its own face, and
 * corners of one vertex with equal normals share one output vertex.
 * @param {{ positions: Float32Array, indices: ArrayLike<number> }} mesh
 * @param {number} creaseDegrees
 * @param {{ weighting?: 'unweighted'|'area' }} [opts]
 */
export function splitByCrease(mesh, creaseDegrees, { weighting = 'unweighted' } = {}) {
  const { positions: p, indices: idx } = mesh;
  const nv = p.length / 3;
  const nt = idx.length / 3;
  const fn = faceNormals(p, idx);
  const area = new Float64Array(nt);
  if (weighting === 'area') {
    for (let t = 0; t < nt; t++) {
      const a = idx[t * 3] * 3;
      const b = idx[t * 3 + 1] * 3;
      const c = idx[t * 3 + 2] * 3;
      const ax = p[b] - p[a];
      const ay = p[b + 1] - p[a + 1];
      const az = p[b + 2] - p[a + 2];
      const bx = p[c] - p[a];
      const by = p[c + 1] - p[a + 1];
      const bz = p[c + 2] - p[a + 2];
      area[t] = Math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx);
    }
  } else area.fill(1);
  // Vertex -> incident triangles (CSR).
  const start = new Uint32Array(nv + 1);
  for (let i = 0; i < idx.length; i++) start[idx[i] + 1]++;
  for (let v = 0; v < nv; v++) start[v + 1] += start[v];
  const fill = start.slice(0, nv);
  const faces = new Uint32Array(idx.length);
  for (let i = 0; i < idx.length; i++) faces[fill[idx[i]]++] = (i / 3) | 0;
  const cosLimit = Math.cos((creaseDegrees * Math.PI) / 180);
  const outPos = [];
  const outNrm = [];
  const outIdx = new Uint32Array(idx.length);
  /** @type {Map<string, number>[]} */
  const seen = Array.from({ length: nv }, () => new Map());
  const acc = new Float32Array(3);
  for (let i = 0; i < idx.length; i++) {
    const v = idx[i];
    const t = (i / 3) | 0;
    acc.fill(0);
    for (let k = start[v]; k < start[v + 1]; k++) {
      const g = faces[k];
      const d =
        fn[t * 3] * fn[g * 3] + fn[t * 3 + 1] * fn[g * 3 + 1] + fn[t * 3 + 2] * fn[g * 3 + 2];
      if (g === t || d >= cosLimit) {
        acc[0] += fn[g * 3] * area[g];
        acc[1] += fn[g * 3 + 1] * area[g];
        acc[2] += fn[g * 3 + 2] * area[g];
      }
    }
    normalizeAll(acc);
    const key = `${acc[0].toFixed(6)},${acc[1].toFixed(6)},${acc[2].toFixed(6)}`;
    let out = seen[v].get(key);
    if (out === undefined) {
      out = outPos.length / 3;
      seen[v].set(key, out);
      outPos.push(p[v * 3], p[v * 3 + 1], p[v * 3 + 2]);
      outNrm.push(acc[0], acc[1], acc[2]);
    }
    outIdx[i] = out;
  }
  const count = outPos.length / 3;
  return {
    positions: Float32Array.from(outPos),
    normals: Float32Array.from(outNrm),
    indices: count <= 65536 ? Uint16Array.from(outIdx) : outIdx,
  };
}

/**
 * Angle between each normal and its reference, in degrees: mean and max.
 * @param {ArrayLike<number>} normals
 * @param {ArrayLike<number>} reference
 */
export function angularError(normals, reference) {
  let sum = 0;
  let max = 0;
  const n = normals.length / 3;
  for (let i = 0; i < n; i++) {
    const ax = normals[i * 3];
    const ay = normals[i * 3 + 1];
    const az = normals[i * 3 + 2];
    const bx = reference[i * 3];
    const by = reference[i * 3 + 1];
    const bz = reference[i * 3 + 2];
    const cross = Math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx);
    const deg = (Math.atan2(cross, ax * bx + ay * by + az * bz) * 180) / Math.PI;
    sum += deg;
    if (deg > max) max = deg;
  }
  return { mean: n ? sum / n : 0, max };
}

/**
 * Flat shading: back to a triangle list in which each triangle has its own three vertices,
 * carrying its face normal (zero-area triangles get FALLBACK_NORMAL).
 * @param {{ positions: Float32Array, indices: ArrayLike<number> }} mesh
 */
export function flatShaded(mesh) {
  const positions = unweld(/** @type {any} */ (mesh));
  const n = positions.length / 3;
  const indices = n <= 65536 ? new Uint16Array(n) : new Uint32Array(n);
  for (let i = 0; i < n; i++) indices[i] = i;
  const fn = faceNormals(positions, indices);
  const normals = new Float32Array(positions.length);
  for (let t = 0; t < n / 3; t++) {
    const zero = fn[t * 3] === 0 && fn[t * 3 + 1] === 0 && fn[t * 3 + 2] === 0;
    for (let k = 0; k < 3; k++) {
      const o = (t * 3 + k) * 3;
      normals[o] = zero ? FALLBACK_NORMAL[0] : fn[t * 3];
      normals[o + 1] = zero ? FALLBACK_NORMAL[1] : fn[t * 3 + 1];
      normals[o + 2] = zero ? FALLBACK_NORMAL[2] : fn[t * 3 + 2];
    }
  }
  return { positions, normals, indices };
}
