import { describe, it, expect } from 'vitest';
import { angle } from '../support/angles.js';
import { tessellate, surfaceTangent } from '../../src/geometry/parametric.js';
import {
  ellipsoid,
  kleinBottle,
  supertoroid,
  superellipsoid,
  torus,
} from '../../src/geometry/surfaces.js';

/** Every tangent unit, orthogonal to its normal, finite, with w = +-1. */
function expectFrames(/** @type {{ normals?: Float32Array, tangents?: Float32Array }} */ m) {
  const n = /** @type {Float32Array} */ (m.normals);
  const t = /** @type {Float32Array} */ (m.tangents);
  expect(t.length / 4).toBe(n.length / 3);
  let worstLength = 0;
  let worstDot = 0;
  for (let v = 0; v < n.length / 3; v++) {
    const tx = t[v * 4];
    const ty = t[v * 4 + 1];
    const tz = t[v * 4 + 2];
    expect([tx, ty, tz, t[v * 4 + 3]].every(Number.isFinite)).toBe(true);
    expect(Math.abs(t[v * 4 + 3])).toBe(1);
    worstLength = Math.max(worstLength, Math.abs(Math.hypot(tx, ty, tz) - 1));
    worstDot = Math.max(worstDot, Math.abs(tx * n[v * 3] + ty * n[v * 3 + 1] + tz * n[v * 3 + 2]));
  }
  expect(worstLength).toBeLessThan(1e-6);
  expect(worstDot).toBeLessThan(1e-5);
}

describe('tangents of parametric surfaces (for bump mapping)', () => {
  it('ellipsoid: along dP/du everywhere, poles included (the limit, one per copy of the pole)', () => {
    const [a, b, c] = [1.5, 1, 0.6];
    const m = tessellate(ellipsoid(a, b, c), { nu: 24, nv: 12, tangents: true });
    expectFrames(m);
    const t = /** @type {Float32Array} */ (m.tangents);
    let worst = 0;
    let poles = 0;
    for (let v = 0; v < m.uvs.length / 2; v++) {
      const u = m.uvs[v * 2] * 2 * Math.PI;
      // dP/du = sin v (-a sin u, b cos u, 0): the same direction at every v, the poles' limit too.
      worst = Math.max(
        worst,
        angle(t.subarray(v * 4, v * 4 + 3), [-a * Math.sin(u), b * Math.cos(u), 0]),
      );
      if (m.uvs[v * 2 + 1] === 0 || m.uvs[v * 2 + 1] === 1) poles++;
    }
    expect(poles).toBe(2 * 25);
    expect(worst).toBeLessThan(1e-4); // degrees
    // The ellipsoid's parameters run clockwise seen from outside (orientation -1): w = -1.
    expect(new Set(Array.from({ length: t.length / 4 }, (_, v) => t[v * 4 + 3]))).toEqual(
      new Set([-1]),
    );
  });

  it('the bitangent w n x t follows dP/dv, and the frame is continuous across the u seam', () => {
    const s = torus(1, 0.4);
    const m = tessellate(s, { nu: 32, nv: 16, tangents: true });
    expectFrames(m);
    const n = /** @type {Float32Array} */ (m.normals);
    const t = /** @type {Float32Array} */ (m.tangents);
    const du = new Float64Array(3);
    const dv = new Float64Array(3);
    /** @type {Map<string, number[]>} */
    const byPosition = new Map();
    for (let v = 0; v < n.length / 3; v++) {
      const [tx, ty, tz, w] = t.subarray(v * 4, v * 4 + 4);
      const [nx, ny, nz] = n.subarray(v * 3, v * 3 + 3);
      const b = [w * (ny * tz - nz * ty), w * (nz * tx - nx * tz), w * (nx * ty - ny * tx)];
      const pu = s.u[0] + m.uvs[v * 2] * (s.u[1] - s.u[0]);
      const pv = s.v[0] + m.uvs[v * 2 + 1] * (s.v[1] - s.v[0]);
      /** @type {NonNullable<typeof s.partials>} */ (s.partials)(du, dv, pu, pv);
      expect(b[0] * dv[0] + b[1] * dv[1] + b[2] * dv[2]).toBeGreaterThan(0);
      // Rounded to 1e-5 (+ 0 turns -0 into 0: sin 2pi is -2e-16).
      const key = Array.from(
        m.positions.subarray(v * 3, v * 3 + 3),
        (x) => Math.round(x * 1e5) + 0,
      ).join();
      byPosition.set(key, [...(byPosition.get(key) ?? []), v]);
    }
    let seams = 0;
    for (const list of byPosition.values()) {
      if (list.length < 2) continue;
      seams++;
      for (const v of list.slice(1))
        for (let k = 0; k < 4; k++) expect(t[v * 4 + k]).toBeCloseTo(t[list[0] * 4 + k], 5);
    }
    expect(seams).toBeGreaterThan(40);
  });

  it('finite unit frames at the extremes: supertoroids 0.05 and 10, the Klein bottle, a superellipsoid', () => {
    for (const e of [0.05, 10]) {
      expectFrames(tessellate(supertoroid({ e1: e, e2: e }), { nu: 40, nv: 40, tangents: true }));
      expectFrames(
        tessellate(superellipsoid({ e1: e, e2: e }), { nu: 40, nv: 20, tangents: true }),
      );
    }
    expectFrames(tessellate(kleinBottle(), { nu: 40, nv: 20, analytic: false, tangents: true }));
  });

  it('where dP/du vanishes everywhere (a degenerate surface), still a unit vector orthogonal to n', () => {
    const line = {
      u: /** @type {[number, number]} */ ([0, 1]),
      v: /** @type {[number, number]} */ ([0, 1]),
      position(/** @type {Float64Array} */ out, /** @type {number} */ _u, /** @type {number} */ v) {
        out[0] = v;
        out[1] = 0;
        out[2] = 0;
      },
    };
    const out = [0, 0, 0, 0];
    for (const n of [
      [0, 0, 1],
      [0, 0, -1],
      [1, 0, 0],
      [0.6, 0, -0.8],
    ]) {
      surfaceTangent(out, line, 0.5, 0.5, n);
      expect(Math.hypot(out[0], out[1], out[2])).toBeCloseTo(1, 12);
      expect(out[0] * n[0] + out[1] * n[1] + out[2] * n[2]).toBeCloseTo(0, 12);
      expect(Math.abs(out[3])).toBe(1);
    }
  });

  it('are made only when asked for', () => {
    expect(tessellate(torus(), { nu: 4, nv: 4 }).tangents).toBeUndefined();
    const m = tessellate(torus(), { nu: 4, nv: 4, normals: false, tangents: true });
    expect(m.normals).toBeInstanceOf(Float32Array);
    expect(m.tangents).toBeInstanceOf(Float32Array);
  });
});
