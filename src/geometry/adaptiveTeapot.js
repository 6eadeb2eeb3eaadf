/**
 * The teapot tessellated patch by patch at the level the view needs (issue 13, "model only what
 * the view requires"), with no cracks where patches of different levels meet. Pure, over typed
 * arrays (tests/unit/adaptive-teapot.test.js).
 *
 * Levels, `patchLevels`: the geometric deviation of a patch's uniform tessellation at n divisions
 * a side is at most (M_uu + 2 M_uv + M_vv) / (8 n^2) (Filip, Magedson and Markot 1986, "Surface
 * algorithms using bounds on derivatives", CAGD 3), where the M bound the second partials; for a
 * bicubic Bézier patch they are bounded by its control net, |P_uu| <= 6 max|Δ²_u b|,
 * |P_uv| <= 9 max|Δ_u Δ_v b|, |P_vv| <= 6 max|Δ²_v b|. A world length L at distance d is
 * L f / d pixels (f: pixels per unit at unit distance, from the field of view), so the deviation
 * is at most `tolerancePx` on screen when n >= sqrt((M_uu + 2 M_uv + M_vv) f / (8 d tolerancePx)),
 * d the nearest distance from the eye to the patch's control points' bounding sphere. A patch
 * wholly behind the eye or facing away (every normal of its control net's cone away from the
 * eye: not tested here, left at the geometric level) gets no fewer than MIN_LEVEL.
 *
 * Meshing, `createAdaptiveTeapot`: each patch has its own level n inside; each edge shared by
 * two patches (the same four control points) takes the finer of the two levels, and both patches
 * evaluate its vertices on the same cubic, in the same direction, at the same integer fractions:
 * bit-identical positions on both sides, so the seam has no gap. Inside, a patch is an
 * (n - 1) x (n - 1) grid of vertices at (i/n, j/n); between that grid's outer ring and each edge,
 * a strip zipped along the parameter (the next vertex taken from whichever polyline is behind).
 * Normals are each patch's own dP/du x dP/dv (with the limit where an edge collapses), as the
 * uniform teapot's (teapot.js).
 */
import { PATCHES, VERTICES } from './teapot-data.js';
import { evalPatch, bernstein3 } from './bezier.js';
import { surfaceNormal } from './parametric.js';
import { PATCH_COUNT, teapotPatch, dropCollapsed } from './teapot.js';

export const MIN_LEVEL = 2;
export const MAX_LEVEL = 64;

/**
 * The bound M_uu + 2 M_uv + M_vv of patch k from its control net (world units).
 * @param {number} k
 */
export function secondDerivativeBound(k) {
  const cp = (/** @type {number} */ i, /** @type {number} */ j, /** @type {number} */ c) =>
    VERTICES[PATCHES[k * 16 + i * 4 + j] * 3 + c];
  let uu = 0;
  let uv = 0;
  let vv = 0;
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      let a = 0;
      let b = 0;
      let c = 0;
      for (let x = 0; x < 3; x++) {
        if (j < 2) a += (cp(i, j + 2, x) - 2 * cp(i, j + 1, x) + cp(i, j, x)) ** 2;
        if (i < 2) c += (cp(i + 2, j, x) - 2 * cp(i + 1, j, x) + cp(i, j, x)) ** 2;
        if (i < 3 && j < 3)
          b += (cp(i + 1, j + 1, x) - cp(i + 1, j, x) - cp(i, j + 1, x) + cp(i, j, x)) ** 2;
      }
      uu = Math.max(uu, Math.sqrt(a));
      uv = Math.max(uv, Math.sqrt(b));
      vv = Math.max(vv, Math.sqrt(c));
    }
  return 6 * uu + 2 * 9 * uv + 6 * vv;
}

const BOUNDS = Array.from({ length: PATCH_COUNT }, (_, k) => secondDerivativeBound(k));
/** Each patch's control points' bounding sphere: centre x, y, z and radius. */
const SPHERES = Array.from({ length: PATCH_COUNT }, (_, k) => {
  const c = [0, 0, 0];
  for (let i = 0; i < 16; i++)
    for (let x = 0; x < 3; x++) c[x] += VERTICES[PATCHES[k * 16 + i] * 3 + x] / 16;
  let r = 0;
  for (let i = 0; i < 16; i++) {
    const p = PATCHES[k * 16 + i] * 3;
    r = Math.max(r, Math.hypot(VERTICES[p] - c[0], VERTICES[p + 1] - c[1], VERTICES[p + 2] - c[2]));
  }
  return [c[0], c[1], c[2], r];
});

/**
 * Patch k's nearest distance to the eye (to its control points' bounding sphere), at least `near`.
 * @param {number} k @param {ArrayLike<number>} eye @param {number} near
 */
function patchDistance(k, eye, near) {
  const [x, y, z, r] = SPHERES[k];
  return Math.max(near, Math.hypot(eye[0] - x, eye[1] - y, eye[2] - z) - r);
}

/**
 * The level each patch needs for a view, in the teapot's own coordinates (the table's units).
 * @param {{ eye: ArrayLike<number>, pixelsPerUnit: number, tolerancePx?: number,
 *   near?: number }} view
 *   eye: the camera in the teapot's coordinates; pixelsPerUnit: f, pixels a unit length spans at
 *   unit distance ((viewport height / 2) / tan(fovy / 2), divided by the model's scale);
 *   tolerancePx: the deviation allowed on screen (half a pixel); near: the least distance used
 * @param {Uint8Array} [out]  written in place (a page asks every frame, allocating nothing)
 * @returns {Uint8Array} a level a patch, MIN_LEVEL..MAX_LEVEL
 */
export function patchLevels(
  { eye, pixelsPerUnit, tolerancePx = 0.5, near = 1e-3 },
  out = new Uint8Array(PATCH_COUNT),
) {
  if (!(pixelsPerUnit > 0) || !(tolerancePx > 0) || ![0, 1, 2].every((i) => isFinite(eye[i]))) {
    throw new Error('patchLevels: a finite eye, and pixelsPerUnit and tolerancePx above 0');
  }
  for (let k = 0; k < PATCH_COUNT; k++) {
    const d = patchDistance(k, eye, near);
    const n = Math.ceil(Math.sqrt((BOUNDS[k] * pixelsPerUnit) / (8 * d * tolerancePx)));
    out[k] = Math.max(MIN_LEVEL, Math.min(MAX_LEVEL, Number.isFinite(n) ? n : MAX_LEVEL));
  }
  return out;
}

/**
 * The largest on-screen deviation the bound allows for `levels` at `view` (pixels): the measure
 * patchLevels keeps under its tolerance, for comparing tessellations at equal error.
 * @param {ArrayLike<number>} levels
 * @param {{ eye: ArrayLike<number>, pixelsPerUnit: number, near?: number }} view
 */
export function maxDeviationPx(levels, { eye, pixelsPerUnit, near = 1e-3 }) {
  let worst = 0;
  for (let k = 0; k < PATCH_COUNT; k++) {
    const d = patchDistance(k, eye, near);
    worst = Math.max(worst, (BOUNDS[k] * pixelsPerUnit) / (8 * levels[k] * levels[k] * d));
  }
  return worst;
}

/** The grid the normal field's second differences are taken on, a side. */
const NORMAL_GRID = 64;
/** @type {Float64Array|null} */
let normalBounds = null;
/**
 * An estimate of M_uu + 2 M_uv + M_vv for patch k's unit normal field n(u, v) (the exact normal,
 * with the limit where an edge collapses, as the meshes carry): the largest second differences
 * of n on a NORMAL_GRID² grid of the patch, times 1.25 for what falls between the grid's points.
 * An estimate, not a bound: the control net bounds P's derivatives, but n = P_u × P_v / |…| has
 * no such hull (tests/unit/adaptive-teapot.test.js measures it against the interpolation error
 * it predicts, on every patch). Computed once, on first use.
 * @param {number} k
 */
export function normalSecondDerivativeEstimate(k) {
  if (!normalBounds) {
    normalBounds = new Float64Array(PATCH_COUNT);
    const G = NORMAL_GRID;
    const h = 1 / G;
    const grid = new Float64Array((G + 1) * (G + 1) * 3);
    const nrm = new Float64Array(3);
    for (let q = 0; q < PATCH_COUNT; q++) {
      const surface = teapotPatch(q);
      for (let i = 0; i <= G; i++)
        for (let j = 0; j <= G; j++) {
          surfaceNormal(nrm, surface, i * h, j * h);
          grid.set(nrm, (i * (G + 1) + j) * 3);
        }
      const at = (/** @type {number} */ i, /** @type {number} */ j, /** @type {number} */ c) =>
        grid[(i * (G + 1) + j) * 3 + c];
      let uu = 0;
      let uv = 0;
      let vv = 0;
      for (let i = 1; i < G; i++)
        for (let j = 1; j < G; j++) {
          let a = 0;
          let b = 0;
          let c = 0;
          for (let x = 0; x < 3; x++) {
            a += (at(i + 1, j, x) - 2 * at(i, j, x) + at(i - 1, j, x)) ** 2;
            c += (at(i, j + 1, x) - 2 * at(i, j, x) + at(i, j - 1, x)) ** 2;
            b +=
              ((at(i + 1, j + 1, x) -
                at(i + 1, j - 1, x) -
                at(i - 1, j + 1, x) +
                at(i - 1, j - 1, x)) /
                4) **
              2;
          }
          uu = Math.max(uu, Math.sqrt(a));
          uv = Math.max(uv, Math.sqrt(b));
          vv = Math.max(vv, Math.sqrt(c));
        }
      normalBounds[q] = (1.25 * (uu + 2 * uv + vv)) / (h * h);
    }
  }
  return normalBounds[k];
}

/**
 * The level each patch needs for its interpolated normals (Phong shading: the vertices' exact
 * normals, interpolated and normalised) to stay within `tolerance` radians of the exact normal:
 * n >= sqrt(M / (8 tolerance)), M the normal field's estimate above (the same bound as for the
 * positions, on n instead of P). Not clamped: where it passes MAX_LEVEL, no tessellation of this
 * mesh shades within the tolerance with interpolated normals. Infinity where the tolerance is 0.
 * View-independent: a normal's error shades a pixel the same at any distance.
 * @param {number} tolerance  radians (shading/blinnPhong.js normalTolerance)
 * @param {Float64Array} [out]  written in place
 */
export function shadingLevels(tolerance, out = new Float64Array(PATCH_COUNT)) {
  if (!(tolerance >= 0) || Number.isNaN(tolerance))
    throw new Error('shadingLevels: a tolerance of 0 or more radians');
  for (let k = 0; k < PATCH_COUNT; k++)
    out[k] =
      tolerance === Infinity
        ? MIN_LEVEL
        : Math.ceil(Math.sqrt(normalSecondDerivativeEstimate(k) / (8 * tolerance)));
  return out;
}

/**
 * The four edges of patch k as control-point index quadruples in the direction the patch walks
 * them counter-clockwise in (u, v): v = 0 (u up), u = 1 (v up), v = 1 (u down), u = 0 (v down).
 * @param {number} k @returns {number[][]}
 */
function edgesOf(k) {
  const c = (/** @type {number} */ i, /** @type {number} */ j) => PATCHES[k * 16 + i * 4 + j];
  return [
    [c(0, 0), c(0, 1), c(0, 2), c(0, 3)],
    [c(0, 3), c(1, 3), c(2, 3), c(3, 3)],
    [c(3, 3), c(3, 2), c(3, 1), c(3, 0)],
    [c(3, 0), c(2, 0), c(1, 0), c(0, 0)],
  ];
}

/** An edge's key whichever way it is walked, and whether `q` walks it backwards. */
function edgeKey(/** @type {number[]} */ q) {
  const back = q[0] > q[3] || (q[0] === q[3] && q[1] > q[2]);
  const f = back ? [q[3], q[2], q[1], q[0]] : q;
  return { key: f.join(' '), back, forward: f };
}

/** The side's local (s, depth) to the patch's (u, v): a rotation of the unit square. */
const TO_UV = [
  (/** @type {number} */ s, /** @type {number} */ d) => [s, d],
  (/** @type {number} */ s, /** @type {number} */ d) => [1 - d, s],
  (/** @type {number} */ s, /** @type {number} */ d) => [1 - s, 1 - d],
  (/** @type {number} */ s, /** @type {number} */ d) => [d, 1 - s],
];

const B = new Float64Array(4);
const DB = new Float64Array(4);
/** A point of the cubic with control points `q` at t, into out (the Bernstein basis evalPatch uses). */
function curvePoint(
  /** @type {number[]} */ q,
  /** @type {number} */ t,
  /** @type {Float64Array} */ out,
) {
  bernstein3(B, DB, t);
  for (let x = 0; x < 3; x++) {
    let p = 0;
    for (let i = 0; i < 4; i++) p += B[i] * VERTICES[q[i] * 3 + x];
    out[x] = p;
  }
}

/**
 * @param {ArrayLike<number>} levels  one a patch (rounded, held to MIN_LEVEL..MAX_LEVEL)
 * @param {{ patchCoords?: boolean }} [opts]  patchCoords: each vertex's (u, v, patch), for
 *   normals evaluated per fragment (only built when asked for)
 * @returns {{ positions: Float32Array, normals: Float32Array, uvs: Float32Array,
 *   patchCoords?: Float32Array,
 *   indices: Uint16Array|Uint32Array, levels: Uint8Array, edgeLevels: Map<string, number>,
 *   stats: { limit: number, fallback: number } }}
 */
export function createAdaptiveTeapot(levels, { patchCoords = false } = {}) {
  if (levels.length !== PATCH_COUNT) throw new Error(`createAdaptiveTeapot: ${PATCH_COUNT} levels`);
  const lv = Uint8Array.from(levels, (n) =>
    Math.max(MIN_LEVEL, Math.min(MAX_LEVEL, Math.round(Number.isFinite(n) ? n : MAX_LEVEL))),
  );
  /** @type {Map<string, number>} */
  const edgeLevels = new Map();
  for (let k = 0; k < PATCH_COUNT; k++)
    for (const q of edgesOf(k)) {
      const { key } = edgeKey(q);
      edgeLevels.set(key, Math.max(edgeLevels.get(key) ?? 0, lv[k]));
    }
  /** @type {number[]} */
  const pos = [];
  /** @type {number[]} */
  const nrm = [];
  /** @type {number[]} */
  const uv = [];
  /** @type {number[]} */
  const coords = [];
  /** @type {number[]} */
  const idx = [];
  const stats = { limit: 0, fallback: 0 };
  const P = new Float64Array(3);
  const N = new Float64Array(3);
  for (let k = 0; k < PATCH_COUNT; k++) {
    const surface = teapotPatch(k);
    const patch = PATCHES.subarray(k * 16, k * 16 + 16);
    const add = (
      /** @type {number} */ u,
      /** @type {number} */ v,
      /** @type {boolean} */ onCurve,
    ) => {
      if (!onCurve) evalPatch(VERTICES, patch, u, v, P);
      surfaceNormal(N, surface, u, v, { stats });
      pos.push(P[0], P[1], P[2]);
      nrm.push(N[0], N[1], N[2]);
      uv.push(u, v);
      if (patchCoords) coords.push(u, v, k);
      return pos.length / 3 - 1;
    };
    const n = lv[k];
    // The inner grid, (i/n, j/n) for i, j in 1..n-1.
    /** @type {number[]} */
    const inner = [];
    for (let j = 1; j < n; j++) for (let i = 1; i < n; i++) inner.push(add(i / n, j / n, false));
    const at = (/** @type {number} */ i, /** @type {number} */ j) =>
      inner[(j - 1) * (n - 1) + (i - 1)];
    for (let j = 1; j < n - 1; j++)
      for (let i = 1; i < n - 1; i++) {
        const a = at(i, j);
        const b = at(i + 1, j);
        const c = at(i + 1, j + 1);
        const d = at(i, j + 1);
        idx.push(a, b, c, a, c, d);
      }
    // The inner ring seen from each side, in the side's direction: (n - 1) vertices.
    const ring = [
      Array.from({ length: n - 1 }, (_, t) => at(t + 1, 1)),
      Array.from({ length: n - 1 }, (_, t) => at(n - 1, t + 1)),
      Array.from({ length: n - 1 }, (_, t) => at(n - 1 - t, n - 1)),
      Array.from({ length: n - 1 }, (_, t) => at(1, n - 1 - t)),
    ];
    edgesOf(k).forEach((q, side) => {
      const { key, back, forward } = edgeKey(q);
      const m = /** @type {number} */ (edgeLevels.get(key));
      // The edge's vertices, on its cubic, at fractions kc / m in its canonical direction.
      /** @type {number[]} */
      const edge = [];
      for (let e = 0; e <= m; e++) {
        const kc = back ? m - e : e;
        curvePoint(forward, kc / m, P);
        const [u, v] = TO_UV[side](e / m, 0);
        edge.push(add(u, v, true));
      }
      // Zip the edge (params e / m) to the ring (params (r + 1) / n).
      const inn = ring[side];
      let a = 0;
      let b = 0;
      while (a < m || b < inn.length - 1) {
        const nextEdge = (a + 1) / m;
        const nextRing = (b + 2) / n;
        if (b === inn.length - 1 || (a < m && nextEdge <= nextRing)) {
          idx.push(edge[a], edge[a + 1], inn[b]);
          a++;
        } else {
          idx.push(edge[a], inn[b + 1], inn[b]);
          b++;
        }
      }
    });
  }
  const positions = Float32Array.from(pos);
  const all = positions.length / 3 <= 65536 ? Uint16Array.from(idx) : Uint32Array.from(idx);
  return {
    positions,
    normals: Float32Array.from(nrm),
    uvs: Float32Array.from(uv),
    ...(patchCoords ? { patchCoords: Float32Array.from(coords) } : {}),
    // Collapsed edges (the lid's knob, the bottom's centre) leave zero-area triangles.
    indices: dropCollapsed(positions, all),
    levels: lv,
    edgeLevels,
    stats,
  };
}
