/**
 * A generic tessellator for parametric surfaces P(u, v) (slide "Superfícies paramétricas"):
 * normal n = dP/du x dP/dv, from the surface's analytic partial derivatives where it gives them,
 * central differences otherwise; or the surface's own normal function where it has a closed form
 * (Barr's superquadrics).
 *
 * Extremes:
 * - Where the cross product vanishes (a pole, a collapsed patch edge) the normal is the limit
 *   direction, found by stepping into the domain, away from the degenerate edge, by d and 2d and
 *   extrapolating (Richardson, error O(d^2)): n = normalize(2 n(d) - n(2d)), d = LIMIT_STEP * range.
 * - Central differences use h = FD_STEP * range = 2^-17 of the parameter range, near the float64
 *   optimum cbrt(3 eps64) for O(h^2) truncation against O(eps64 / h) rounding: about 1e-10
 *   relative error, well below what the float32 normal buffer can hold (eps32 = 6e-8).
 *   (A forward difference with h = 1e-5, as three.js ParametricGeometry uses, errs by O(h).)
 * - Seams: vertices at the same position on a closed seam share one normal (the normalised sum of
 *   the ones that agree in direction), so shading is continuous; their uvs stay apart for texturing.
 *   Where the normals disagree (the Klein bottle's one-sided wrap) they are left as they are.
 * - Tangents (on request, for bump mapping): t = dP/du made orthogonal to the normal, w = the
 *   handedness (bitangent = w n x t lies along dP/dv). Where dP/du vanishes (a pole) t is its limit
 *   direction, found like the normal's; each copy of a pole vertex keeps its own u, so its own
 *   limit. Where no direction can be found, any unit vector orthogonal to n.
 */
import { weld, renumberByFirstUse } from './mesh.js';

export const FD_STEP = 2 ** -17;
const LIMIT_STEP = 1e-4;
/** Width, in quads, of the strips the triangles are ordered in (vertex-cache locality). */
export const STRIP = 8;
/** |Pu x Pv| below this times |Pu| |Pv| (or |Pu|, |Pv| below DEGENERATE_LENGTH) is degenerate. */
const DEGENERATE_SINE = 1e-9;
const DEGENERATE_LENGTH = 1e-12;

/**
 * @typedef {object} ParametricSurface
 * @property {(out: Float64Array, u: number, v: number) => void} position
 * @property {(du: Float64Array, dv: Float64Array, u: number, v: number) => void} [partials]
 * @property {(out: Float64Array, u: number, v: number) => boolean} [normal]  closed-form outward
 *   normal (any length); returns false where it cannot tell
 * @property {[number, number]} u
 * @property {[number, number]} v
 * @property {number} [orientation]  +1 (default) or -1: the sign that makes Pu x Pv point outwards
 * @property {boolean} [seams]  weld seam normals (default true)
 */

const P0 = new Float64Array(3);
const P1 = new Float64Array(3);
const DU = new Float64Array(3);
const DV = new Float64Array(3);
const N1 = new Float64Array(3);
const N2 = new Float64Array(3);
const T1 = new Float64Array(3);
const T2 = new Float64Array(3);

/**
 * The limit step from parameter x into its range [a, b]: LIMIT_STEP of the range, towards the
 * range's far side (away from the edge x is at or nearest).
 * @param {number} x @param {[number, number]} range
 */
const inwardStep = (x, [a, b]) => LIMIT_STEP * (b - a) * (x - a < b - x ? 1 : -1);

/**
 * (x, y, z) with its component along the unit `n` removed, normalised into out; false (out
 * untouched) when what is left is not longer than `min` or not finite.
 * @param {Float64Array|Float32Array|number[]} out
 * @param {number} x @param {number} y @param {number} z
 * @param {ArrayLike<number>} n
 * @param {number} min
 */
function orthonormal(out, x, y, z, n, min) {
  const d = x * n[0] + y * n[1] + z * n[2];
  const ox = x - d * n[0];
  const oy = y - d * n[1];
  const oz = z - d * n[2];
  const len = Math.hypot(ox, oy, oz);
  if (!(len > min && len < Infinity)) return false;
  out[0] = ox / len;
  out[1] = oy / len;
  out[2] = oz / len;
  return true;
}

/**
 * dP/du and dP/dv at (u, v): analytic, else central differences.
 * @param {ParametricSurface} s
 * @param {number} u @param {number} v
 * @param {boolean} analytic
 */
function partials(s, u, v, analytic) {
  if (analytic && s.partials) {
    s.partials(DU, DV, u, v);
    return;
  }
  const hu = FD_STEP * (s.u[1] - s.u[0]);
  const hv = FD_STEP * (s.v[1] - s.v[0]);
  s.position(P0, u - hu, v);
  s.position(P1, u + hu, v);
  for (let k = 0; k < 3; k++) DU[k] = (P1[k] - P0[k]) / (2 * hu);
  s.position(P0, u, v - hv);
  s.position(P1, u, v + hv);
  for (let k = 0; k < 3; k++) DV[k] = (P1[k] - P0[k]) / (2 * hv);
}

/**
 * Unit Pu x Pv (times orientation) into out; false when degenerate.
 * @param {Float64Array} out
 * @param {ParametricSurface} s
 * @param {number} u @param {number} v
 * @param {boolean} analytic
 */
function crossNormal(out, s, u, v, analytic) {
  partials(s, u, v, analytic);
  const x = DU[1] * DV[2] - DU[2] * DV[1];
  const y = DU[2] * DV[0] - DU[0] * DV[2];
  const z = DU[0] * DV[1] - DU[1] * DV[0];
  const len = Math.hypot(x, y, z);
  const lu = Math.hypot(DU[0], DU[1], DU[2]);
  const lv = Math.hypot(DV[0], DV[1], DV[2]);
  if (!(lu > DEGENERATE_LENGTH && lv > DEGENERATE_LENGTH && len > DEGENERATE_SINE * lu * lv))
    return false;
  const o = (s.orientation ?? 1) / len;
  out[0] = x * o;
  out[1] = y * o;
  out[2] = z * o;
  return true;
}

/**
 * The unit outward normal of `s` at (u, v), never NaN: closed form, else the cross product, else
 * its limit stepping into the domain. `stats` counts how each normal was found.
 * @param {Float64Array|number[]} out
 * @param {ParametricSurface} s
 * @param {number} u @param {number} v
 * @param {{ analytic?: boolean, stats?: { limit: number, fallback: number } }} [opts]
 */
export function surfaceNormal(out, s, u, v, { analytic = true, stats } = {}) {
  if (analytic && s.normal && s.normal(N1, u, v)) {
    const len = Math.hypot(N1[0], N1[1], N1[2]);
    if (len > 0 && len < Infinity) {
      out[0] = N1[0] / len;
      out[1] = N1[1] / len;
      out[2] = N1[2] / len;
      return out;
    }
  }
  if (crossNormal(N1, s, u, v, analytic)) {
    out[0] = N1[0];
    out[1] = N1[1];
    out[2] = N1[2];
    return out;
  }
  // Limit direction: step into the domain, across the edge that collapsed.
  partials(s, u, v, analytic);
  const lu = Math.hypot(DU[0], DU[1], DU[2]);
  const lv = Math.hypot(DV[0], DV[1], DV[2]);
  const du = inwardStep(u, s.u);
  const dv = inwardStep(v, s.v);
  // Pu vanishes: the edge v = const collapsed, step in v; Pv vanishes: step in u; else both.
  const su = lu <= lv ? 0 : du;
  const sv = lu <= lv ? dv : 0;
  const tries = [
    [su, sv],
    [du, dv],
  ];
  for (const [a, b] of tries) {
    if (
      crossNormal(N1, s, u + a, v + b, analytic) &&
      crossNormal(N2, s, u + 2 * a, v + 2 * b, analytic)
    ) {
      const x = 2 * N1[0] - N2[0];
      const y = 2 * N1[1] - N2[1];
      const z = 2 * N1[2] - N2[2];
      const len = Math.hypot(x, y, z);
      if (len > 0) {
        out[0] = x / len;
        out[1] = y / len;
        out[2] = z / len;
        if (stats) stats.limit++;
        return out;
      }
    }
  }
  if (stats) stats.fallback++;
  out[0] = 0;
  out[1] = 0;
  out[2] = 1;
  return out;
}

/**
 * dP/du at (u, v) made orthogonal to `n` and normalised, into out; false when too short to tell.
 * @param {Float64Array|number[]} out
 * @param {ParametricSurface} s
 * @param {number} u @param {number} v
 * @param {ArrayLike<number>} n
 * @param {boolean} analytic
 */
function projectedTangent(out, s, u, v, n, analytic) {
  partials(s, u, v, analytic);
  return orthonormal(out, DU[0], DU[1], DU[2], n, DEGENERATE_LENGTH);
}

/**
 * A unit vector orthogonal to the unit `n`, continuous except where n = -z (Duff et al., "Building
 * an Orthonormal Basis, Revisited", JCGT 2017).
 * @param {Float64Array|Float32Array|number[]} out
 * @param {ArrayLike<number>} n
 */
function anyOrthogonal(out, n) {
  const sign = n[2] >= 0 ? 1 : -1;
  const a = -1 / (sign + n[2]);
  const b = n[0] * n[1] * a;
  out[0] = 1 + sign * n[0] * n[0] * a;
  out[1] = sign * b;
  out[2] = -sign * n[0];
  return out;
}

/**
 * The unit tangent of `s` at (u, v) along dP/du, orthogonal to the unit normal `n`, and its
 * handedness w (= +-1: the bitangent w n x t points along dP/dv), into out = [tx, ty, tz, w].
 * Never NaN: where dP/du vanishes, its limit stepping into the domain in v (Richardson, as for
 * the normal); else any vector orthogonal to n, with w = 1.
 * @param {Float64Array|number[]} out
 * @param {ParametricSurface} s
 * @param {number} u @param {number} v
 * @param {ArrayLike<number>} n  the unit normal at (u, v)
 * @param {{ analytic?: boolean }} [opts]
 */
export function surfaceTangent(out, s, u, v, n, { analytic = true } = {}) {
  if (!projectedTangent(out, s, u, v, n, analytic)) {
    const dv = inwardStep(v, s.v);
    // Extrapolated to the edge, then made orthogonal to the normal there.
    const found =
      projectedTangent(T1, s, u, v + dv, n, analytic) &&
      projectedTangent(T2, s, u, v + 2 * dv, n, analytic) &&
      orthonormal(out, 2 * T1[0] - T2[0], 2 * T1[1] - T2[1], 2 * T1[2] - T2[2], n, 0);
    if (!found) anyOrthogonal(out, n);
  }
  // Handedness from dP/dv (or, where it vanishes, from a step into the domain in u).
  partials(s, u, v, analytic);
  const bx = n[1] * out[2] - n[2] * out[1];
  const by = n[2] * out[0] - n[0] * out[2];
  const bz = n[0] * out[1] - n[1] * out[0];
  let side = bx * DV[0] + by * DV[1] + bz * DV[2];
  if (!(Math.abs(side) > DEGENERATE_LENGTH * DEGENERATE_LENGTH)) {
    partials(s, u + inwardStep(u, s.u), v, analytic);
    side = bx * DV[0] + by * DV[1] + bz * DV[2];
  }
  out[3] = side < 0 ? -1 : 1;
  return out;
}

/**
 * Tessellate into an indexed grid mesh of (nu + 1) x (nv + 1) vertices, counter-clockwise seen
 * from the side the normal points to. Triangles come in vertex-cache order and vertices are
 * numbered by first use (renumberByFirstUse), not row by row: read positions through the indices
 * or the uvs, never by grid arithmetic.
 * @param {ParametricSurface} s
 * @param {{ nu?: number, nv?: number, analytic?: boolean, normals?: boolean, tangents?: boolean }} [opts]
 *   tangents: also a vec4 tangent a vertex (xyz unit along dP/du, w the handedness), for bump
 *   mapping; needs the normals, which are then made too
 */
export function tessellate(
  s,
  {
    nu = 64,
    nv = 32,
    analytic = true,
    normals: wantNormals = true,
    tangents: wantTangents = false,
  } = {},
) {
  nu = Math.max(1, Math.floor(nu));
  nv = Math.max(1, Math.floor(nv));
  const count = (nu + 1) * (nv + 1);
  const positions = new Float32Array(count * 3);
  const normals = wantNormals || wantTangents ? new Float32Array(count * 3) : undefined;
  const tangents = wantTangents ? new Float32Array(count * 4) : undefined;
  const tan = new Float64Array(4);
  const uvs = new Float32Array(count * 2);
  const stats = { limit: 0, fallback: 0 };
  const p = new Float64Array(3);
  const n = new Float64Array(3);
  let k = 0;
  for (let j = 0; j <= nv; j++) {
    const tv = j / nv;
    const v = s.v[0] + tv * (s.v[1] - s.v[0]);
    for (let i = 0; i <= nu; i++) {
      const tu = i / nu;
      const u = s.u[0] + tu * (s.u[1] - s.u[0]);
      s.position(p, u, v);
      positions[k * 3] = p[0];
      positions[k * 3 + 1] = p[1];
      positions[k * 3 + 2] = p[2];
      if (normals) {
        surfaceNormal(n, s, u, v, { analytic, stats });
        normals[k * 3] = n[0];
        normals[k * 3 + 1] = n[1];
        normals[k * 3 + 2] = n[2];
        if (tangents) {
          surfaceTangent(tan, s, u, v, n, { analytic });
          tangents.set(tan, k * 4);
        }
      }
      uvs[k * 2] = tu;
      uvs[k * 2 + 1] = tv;
      k++;
    }
  }
  const nt = nu * nv * 2;
  const indices = count <= 65536 ? new Uint16Array(nt * 3) : new Uint32Array(nt * 3);
  const flip = (s.orientation ?? 1) < 0;
  let t = 0;
  /** Append triangle (x, y, z), or its rotation (y, z, x) when `rotate` (the same winding). */
  const put = (
    /** @type {number} */ x,
    /** @type {number} */ y,
    /** @type {number} */ z,
    /** @type {boolean} */ rotate,
  ) => {
    indices[t] = rotate ? y : x;
    indices[t + 1] = rotate ? z : y;
    indices[t + 2] = rotate ? x : z;
    t += 3;
  };
  // Quad (i, j): a = (i, j), b = (i+1, j) on the row the strip has already used; c = (i, j+1),
  // d = (i+1, j+1) on the new row. (u, v) counter-clockwise in the parameter plane is
  // counter-clockwise around Pu x Pv.
  /** Triangle (a, d, c): one old corner, two new; the old one first, or last when `oldLast`. */
  const lower = (/** @type {number} */ i, /** @type {number} */ j, oldLast = false) => {
    const a = j * (nu + 1) + i;
    const c = a + nu + 1;
    if (flip) put(a, c, c + 1, oldLast);
    else put(a, c + 1, c, oldLast);
  };
  /** Triangle (a, b, d): two old corners, one new; as it is, or the new one first (`newFirst`). */
  const upper = (/** @type {number} */ i, /** @type {number} */ j, newFirst = false) => {
    const a = j * (nu + 1) + i;
    const d = a + nu + 2;
    if (!newFirst) {
      if (flip) put(a, d, a + 1, false);
      else put(a, a + 1, d, false);
    } else if (flip) {
      put(d, a + 1, a, false); // a rotation of (a, d, a + 1)
    } else {
      put(d, a, a + 1, false); // a rotation of (a, a + 1, d)
    }
  };
  // Quads in vertical strips STRIP columns wide: consecutive rows of a strip share vertices
  // while they are still in the post-transform vertex cache (a whole grid row is not). Within a
  // row, the triangles that bring in the new row's vertices come first, rotated so that the new
  // vertices follow each other in the index stream: SwiftShader shades the four indices from a
  // cache miss on together (see vertexCache.js), so four new vertices share one shader run
  // instead of one each. The rest of the row then finds all its corners in the cache.
  for (let i0 = 0; i0 < nu; i0 += STRIP) {
    const i1 = Math.min(nu, i0 + STRIP);
    const w = i1 - i0;
    for (let j = 0; j < nv; j++) {
      // The lower triangles of the even quads carry new vertices 0..w (all w+1 when w is odd),
      // old corner first and last by turns: ...new new | new new...
      for (let q = 0, k = 0; q < w; q += 2, k++) lower(i0 + q, j, k % 2 === 1);
      // When w is even, new vertex w is only in the last quad: its upper triangle, new corner first.
      const lastUpper = w % 2 === 0 ? w - 1 : -1;
      if (lastUpper >= 0) upper(i0 + lastUpper, j, true);
      for (let q = 0; q < w; q++) {
        if (q !== lastUpper) upper(i0 + q, j);
        if (q % 2 === 1) lower(i0 + q, j);
      }
    }
  }
  if (normals && s.seams !== false) {
    // Seams and poles lie on the grid's border: only those vertices can coincide.
    const border = [];
    for (let j = 0; j <= nv; j++) {
      for (let i = 0; i <= nu; i++) {
        if (i === 0 || j === 0 || i === nu || j === nv) border.push(j * (nu + 1) + i);
      }
    }
    weldSeamNormals(positions, normals, border);
    // A welded normal moved: keep each border tangent orthogonal to it.
    if (tangents) for (const v of border) orthogonalizeTangent(tangents, normals, v);
  }
  // Vertices numbered in the order the triangles first use them (no longer row by row).
  return renumberByFirstUse({ positions, normals, uvs, tangents, indices, stats });
}

/**
 * Tangent v made orthogonal to normal v again (Gram-Schmidt), unit; any orthogonal vector where
 * it has become parallel to the normal.
 * @param {Float32Array} tangents  4 floats a vertex
 * @param {Float32Array} normals  3 floats a vertex
 * @param {number} v
 */
function orthogonalizeTangent(tangents, normals, v) {
  const n = normals.subarray(v * 3, v * 3 + 3);
  const t = tangents.subarray(v * 4, v * 4 + 3);
  if (!orthonormal(t, t[0], t[1], t[2], n, 1e-6)) anyOrthogonal(t, n);
}

/**
 * Vertices at one position (seams, poles) get one normal where their normals agree (dot > 0).
 * @param {Float32Array} positions
 * @param {Float32Array} normals
 * @param {number[]} candidates  the vertices that may coincide
 */
function weldSeamNormals(positions, normals, candidates) {
  let scale = 0;
  for (let i = 0; i < positions.length; i++) scale = Math.max(scale, Math.abs(positions[i]));
  const pts = new Float32Array(candidates.length * 3);
  candidates.forEach((v, i) => pts.set(positions.subarray(v * 3, v * 3 + 3), i * 3));
  const { indices: group } = weld(pts, { tolerance: Math.max(scale, 1e-30) * 1e-6 });
  const groups = new Map();
  candidates.forEach((v, i) => {
    const list = groups.get(group[i]);
    if (list) list.push(v);
    else groups.set(group[i], [v]);
  });
  const sum = new Float64Array(3);
  for (const list of groups.values()) {
    if (list.length < 2) continue;
    const f = list[0] * 3;
    const agrees = (/** @type {number} */ v) =>
      normals[f] * normals[v * 3] +
        normals[f + 1] * normals[v * 3 + 1] +
        normals[f + 2] * normals[v * 3 + 2] >
      0;
    const members = list.filter(agrees);
    sum.fill(0);
    for (const v of members) for (let k = 0; k < 3; k++) sum[k] += normals[v * 3 + k];
    const len = Math.hypot(sum[0], sum[1], sum[2]);
    if (!(len > 0)) continue;
    for (const v of members) for (let k = 0; k < 3; k++) normals[v * 3 + k] = sum[k] / len;
  }
}
