/**
 * The teapot tessellated by the view (geometry/adaptiveTeapot.js): levels from a screen-space
 * tolerance that really bounds the deviation, and no crack where levels differ.
 */
import { describe, it, expect } from 'vitest';
import {
  createAdaptiveTeapot,
  patchLevels,
  secondDerivativeBound,
  MIN_LEVEL,
  MAX_LEVEL,
  maxDeviationPx,
  normalSecondDerivativeEstimate,
  shadingLevels,
} from '../../src/geometry/adaptiveTeapot.js';
import { PATCH_COUNT, teapotPatch } from '../../src/geometry/teapot.js';
import { surfaceNormal } from '../../src/geometry/parametric.js';
import { normalTolerance, specularSlope } from '../../src/shading/blinnPhong.js';
import { PATCHES, VERTICES } from '../../src/geometry/teapot-data.js';
import { evalPatch } from '../../src/geometry/bezier.js';

/** Edges used by exactly one triangle, vertices matched by exact position. */
function openEdges(/** @type {{ positions: Float32Array, indices: ArrayLike<number> }} */ m) {
  /** @type {Map<string, number>} */
  const id = new Map();
  const of = (/** @type {number} */ v) => {
    const k = `${m.positions[v * 3]},${m.positions[v * 3 + 1]},${m.positions[v * 3 + 2]}`;
    if (!id.has(k)) id.set(k, id.size);
    return /** @type {number} */ (id.get(k));
  };
  /** @type {Map<string, number>} */
  const uses = new Map();
  for (let t = 0; t < m.indices.length; t += 3) {
    const c = [of(m.indices[t]), of(m.indices[t + 1]), of(m.indices[t + 2])];
    for (let e = 0; e < 3; e++) {
      const a = c[e];
      const b = c[(e + 1) % 3];
      const k = a < b ? `${a} ${b}` : `${b} ${a}`;
      uses.set(k, (uses.get(k) ?? 0) + 1);
    }
  }
  return [...uses.values()].filter((n) => n === 1).length;
}

/** Segments the mesh's open boundary must have: the patch edges only one patch has, not collapsed. */
function expectedOpen(/** @type {Map<string, number>} */ edgeLevels) {
  /** @type {Map<string, number>} */
  const count = new Map();
  for (let k = 0; k < PATCH_COUNT; k++) {
    const c = (/** @type {number} */ i, /** @type {number} */ j) => PATCHES[k * 16 + i * 4 + j];
    for (const q of [
      [c(0, 0), c(0, 1), c(0, 2), c(0, 3)],
      [c(0, 3), c(1, 3), c(2, 3), c(3, 3)],
      [c(3, 3), c(3, 2), c(3, 1), c(3, 0)],
      [c(3, 0), c(2, 0), c(1, 0), c(0, 0)],
    ]) {
      const f = q[0] > q[3] || (q[0] === q[3] && q[1] > q[2]) ? [...q].reverse() : q;
      count.set(f.join(' '), (count.get(f.join(' ')) ?? 0) + 1);
    }
  }
  let open = 0;
  for (const [key, n] of count) {
    const q = key.split(' ').map(Number);
    if (n === 1 && !q.every((x) => x === q[0])) open += /** @type {number} */ (edgeLevels.get(key));
  }
  return open;
}

describe('the adaptive teapot', () => {
  it('has no crack where patches of different levels meet: its only open edges are the open patch edges', () => {
    let seed = 7;
    const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    for (const levels of [
      new Array(PATCH_COUNT).fill(8),
      Array.from({ length: PATCH_COUNT }, () => 2 + Math.floor(random() * 30)),
      Array.from({ length: PATCH_COUNT }, (_, k) => (k % 2 ? 3 : 17)),
    ]) {
      const m = createAdaptiveTeapot(levels);
      expect(openEdges(m)).toBe(expectedOpen(m.edgeLevels));
      expect(m.positions.every(Number.isFinite) && m.normals.every(Number.isFinite)).toBe(true);
      for (let v = 0; v < m.normals.length / 3; v++) {
        const l = Math.hypot(m.normals[v * 3], m.normals[v * 3 + 1], m.normals[v * 3 + 2]);
        expect(Math.abs(l - 1)).toBeLessThan(1e-6);
      }
      expect(m.stats.fallback).toBe(0);
    }
  });

  it('the second-derivative bound holds: no triangle strays from its patch further than it says', () => {
    const P = new Float64Array(3);
    const Q = new Float64Array(3);
    for (let k = 0; k < PATCH_COUNT; k++) {
      const patch = PATCHES.subarray(k * 16, k * 16 + 16);
      for (const n of [2, 5, 12]) {
        const bound = secondDerivativeBound(k) / (8 * n * n);
        let worst = 0;
        // The centre of each grid triangle (i, j), (i + 1, j), (i + 1, j + 1): the surface there
        // against the plane through its three corners' average.
        for (let j = 0; j < n; j++)
          for (let i = 0; i < n; i++) {
            const corner = [
              [i / n, j / n],
              [(i + 1) / n, j / n],
              [(i + 1) / n, (j + 1) / n],
            ];
            const avg = [0, 0, 0];
            for (const [u, v] of corner) {
              evalPatch(VERTICES, patch, u, v, Q);
              for (let x = 0; x < 3; x++) avg[x] += Q[x] / 3;
            }
            evalPatch(VERTICES, patch, (3 * i + 2) / (3 * n), (3 * j + 1) / (3 * n), P);
            worst = Math.max(worst, Math.hypot(P[0] - avg[0], P[1] - avg[1], P[2] - avg[2]));
          }
        expect(worst, `patch ${k}, level ${n}`).toBeLessThanOrEqual(bound * (1 + 1e-9));
      }
    }
  });

  it('levels follow the view: nearer or stricter is finer, far is coarse, bad input says so', () => {
    const view = { eye: [0, -12, 3], pixelsPerUnit: 450 / 2 / Math.tan(Math.PI / 8) };
    const base = patchLevels(view);
    const near = patchLevels({ ...view, eye: [0, -6, 3] });
    const strict = patchLevels({ ...view, tolerancePx: 0.125 });
    const far = patchLevels({ ...view, eye: [0, -1e5, 0] });
    for (let k = 0; k < PATCH_COUNT; k++) {
      expect(near[k]).toBeGreaterThanOrEqual(base[k]);
      expect(strict[k]).toBeGreaterThanOrEqual(base[k]);
      expect(far[k]).toBe(MIN_LEVEL);
    }
    // A quarter of the tolerance: twice the divisions, where the limits allow.
    const k = base.findIndex((n) => n > 4 && n < 30);
    expect(strict[k] / base[k]).toBeGreaterThan(1.7);
    expect(Math.max(...base)).toBeLessThanOrEqual(MAX_LEVEL);
    // A view that differs across the teapot gives it different levels.
    expect(new Set(base).size).toBeGreaterThan(1);
    expect(() => patchLevels({ ...view, eye: [NaN, 0, 0] })).toThrow(/finite eye/);
    expect(() => patchLevels({ ...view, pixelsPerUnit: 0 })).toThrow(/above 0/);
    const inside = patchLevels({ ...view, eye: [0, 0, 1] });
    expect(inside.every((n) => n >= MIN_LEVEL && n <= MAX_LEVEL)).toBe(true);
  });
});

describe('the deviation a tessellation allows', () => {
  it('is under the tolerance at the levels patchLevels chose, and over it a level coarser somewhere', () => {
    const view = { eye: [2, -9, 4], pixelsPerUnit: 300 };
    const levels = patchLevels({ ...view, tolerancePx: 0.5 });
    expect(maxDeviationPx(levels, view)).toBeLessThanOrEqual(0.5);
    const coarser = levels.map((n) => Math.max(1, n - 1));
    const inRange = levels.some((n) => n > MIN_LEVEL && n < MAX_LEVEL);
    expect(inRange).toBe(true);
    expect(maxDeviationPx(coarser, view)).toBeGreaterThan(0.5);
  });
});

describe('levels for the shading: interpolated normals within a tolerance', () => {
  it("each patch's estimate holds: interpolated normals at the predicted level stay within it", () => {
    const at = new Float64Array(3);
    /** Angle between normalize(a w0 + b w1 + c w2) and the exact normal at the same (u, v). */
    const LEVEL = 24;
    let worstRatio = 0;
    for (let k = 0; k < PATCH_COUNT; k++) {
      const s = teapotPatch(k);
      const predicted = normalSecondDerivativeEstimate(k) / (8 * LEVEL * LEVEL);
      expect(Number.isFinite(predicted) && predicted > 0, `patch ${k}`).toBe(true);
      const grid = [];
      for (let i = 0; i <= LEVEL; i++)
        for (let j = 0; j <= LEVEL; j++)
          grid.push(Array.from(surfaceNormal(new Float64Array(3), s, i / LEVEL, j / LEVEL)));
      const n = (/** @type {number} */ i, /** @type {number} */ j) => grid[i * (LEVEL + 1) + j];
      let worst = 0;
      for (let i = 0; i < LEVEL; i++)
        for (let j = 0; j < LEVEL; j++) {
          // Both triangles of the cell (split on its (i, j)–(i+1, j+1) diagonal), sampled at
          // the edge midpoints and the centroid.
          for (const tri of [
            [
              [i, j],
              [i + 1, j],
              [i + 1, j + 1],
            ],
            [
              [i, j],
              [i + 1, j + 1],
              [i, j + 1],
            ],
          ])
            for (const w of [
              [0.5, 0.5, 0],
              [0, 0.5, 0.5],
              [0.5, 0, 0.5],
              [1 / 3, 1 / 3, 1 / 3],
            ]) {
              const v = [0, 0, 0];
              let u0 = 0;
              let v0 = 0;
              tri.forEach(([a, b], q) => {
                const nn = n(a, b);
                for (let x = 0; x < 3; x++) v[x] += w[q] * nn[x];
                u0 += (w[q] * a) / LEVEL;
                v0 += (w[q] * b) / LEVEL;
              });
              const len = Math.hypot(...v);
              surfaceNormal(at, s, u0, v0);
              const c = (v[0] * at[0] + v[1] * at[1] + v[2] * at[2]) / len;
              worst = Math.max(worst, Math.acos(Math.min(1, c)));
            }
        }
      worstRatio = Math.max(worstRatio, worst / predicted);
      expect(worst, `patch ${k}: measured against predicted`).toBeLessThanOrEqual(predicted);
    }
    // Not vacuous: the estimate is within a small factor of what it bounds somewhere.
    expect(worstRatio).toBeGreaterThan(0.3);
  }, 60_000);

  it('the tolerance of a shading, and the levels it asks for', () => {
    const white = /** @type {[number, number, number, number]} */ ([1, 1, 1, 1]);
    const none = /** @type {[number, number, number, number]} */ ([0, 0, 0, 1]);
    /** @type {import('../../src/shading/blinnPhong.js').Light} */
    const light = {
      position: [0, 0, 1, 0],
      ambient: none,
      diffuse: white,
      specular: white,
      attenuation: [1, 0, 0],
    };
    const matte = { ambient: none, diffuse: white, specular: none, shininess: 10 };
    expect(normalTolerance([light], matte)).toBeCloseTo(1 / 255, 12);
    expect(normalTolerance([light, light], matte)).toBeCloseTo(1 / 510, 12);
    const shiny = { ...matte, specular: white, shininess: 80 };
    expect(normalTolerance([light], shiny)).toBeCloseTo(1 / 255 / (1 + specularSlope(80)), 12);
    // The slope's extremes: none at s = 0, infinite under 1, √(s/e) for large s.
    expect(specularSlope(0)).toBe(0);
    expect(specularSlope(0.5)).toBe(Infinity);
    expect(specularSlope(1e6) / Math.sqrt(1e6 / Math.E)).toBeCloseTo(1, 5);
    expect(normalTolerance([light], { ...shiny, shininess: 0.5 })).toBe(0);
    expect(normalTolerance([], shiny)).toBe(Infinity);
    // Levels: finer for a tighter tolerance, view-independent, infinite at 0.
    const loose = shadingLevels(1e-2);
    const tight = shadingLevels(1e-3);
    for (let k = 0; k < PATCH_COUNT; k++) {
      expect(tight[k]).toBeGreaterThanOrEqual(loose[k]);
      expect(tight[k] / loose[k]).toBeCloseTo(Math.sqrt(10), 0);
    }
    expect(shadingLevels(0)[0]).toBe(Infinity);
    expect(shadingLevels(Infinity)[0]).toBe(MIN_LEVEL);
    expect(() => shadingLevels(NaN)).toThrow(/tolerance/);
    expect(() => shadingLevels(-1)).toThrow(/tolerance/);
  });
});
