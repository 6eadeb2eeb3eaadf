import { describe, it, expect } from 'vitest';
import { angle } from '../support/angles.js';
import { tessellate, surfaceNormal, FD_STEP } from '../../src/geometry/parametric.js';
import {
  ellipsoid,
  ellipsoidGradient,
  kleinBottle,
  supertoroid,
  superellipsoid,
  torus,
} from '../../src/geometry/surfaces.js';
import { angularError } from '../../src/geometry/normals.js';
import {
  implicitSphere,
  implicitEllipsoid,
  implicitTorus,
  implicitSuperquadric,
  gradientErrorByStep,
  DEFAULT_STEP,
} from '../../src/geometry/implicit.js';

/** Every normal finite and of unit length. */
function allUnit(/** @type {Float32Array} */ n) {
  let bad = 0;
  for (let i = 0; i < n.length; i += 3) {
    const len = Math.hypot(n[i], n[i + 1], n[i + 2]);
    if (!Number.isFinite(len) || Math.abs(len - 1) > 1e-5) bad++;
  }
  return bad;
}

describe('ellipsoid: parametric normal dP/du x dP/dv', () => {
  for (const [a, b, c] of [
    [1, 1, 1],
    [1.5, 1, 0.6],
    [0.2, 3, 1],
  ]) {
    it(`equals the normalised implicit gradient everywhere, poles included (${a}, ${b}, ${c})`, () => {
      const m = tessellate(ellipsoid(a, b, c), { nu: 40, nv: 20 });
      const ref = new Float32Array(m.positions.length);
      const g = [0, 0, 0];
      for (let i = 0; i < ref.length; i += 3) {
        ellipsoidGradient(g, m.positions.subarray(i, i + 3), a, b, c);
        const l = Math.hypot(...g);
        ref.set([g[0] / l, g[1] / l, g[2] / l], i);
      }
      const e = angularError(m.normals, ref);
      expect(e.max).toBeLessThan(1e-3); // degrees
      expect(m.stats.limit).toBeGreaterThan(0); // the poles needed the limit
      expect(m.stats.fallback).toBe(0);
      // The pole vertices: exactly +-z.
      expect(Math.abs(m.normals[2])).toBeCloseTo(1, 6);
    });
  }

  it('the raw cross product points inwards and vanishes at the poles (why orientation is -1)', () => {
    const e = ellipsoid(1, 1, 1);
    const du = new Float64Array(3);
    const dv = new Float64Array(3);
    e.partials?.(du, dv, 0.3, 0);
    expect(Math.hypot(du[0], du[1], du[2])).toBe(0);
    e.partials?.(du, dv, 0, Math.PI / 2); // at (1, 0, 0)
    const x = du[1] * dv[2] - du[2] * dv[1];
    expect(x).toBeLessThan(0);
  });

  it('analytic partials and central differences agree; triangles wind outwards', () => {
    const s = ellipsoid(1.5, 1, 0.6);
    const a = tessellate(s, { nu: 16, nv: 8, analytic: true });
    const f = tessellate(s, { nu: 16, nv: 8, analytic: false });
    expect(angularError(a.normals, f.normals).max).toBeLessThan(1e-4);
    const p = a.positions;
    for (let t = 0; t < a.indices.length; t += 3) {
      const [i, j, k] = [a.indices[t] * 3, a.indices[t + 1] * 3, a.indices[t + 2] * 3];
      const e1 = [p[j] - p[i], p[j + 1] - p[i + 1], p[j + 2] - p[i + 2]];
      const e2 = [p[k] - p[i], p[k + 1] - p[i + 1], p[k + 2] - p[i + 2]];
      const n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
      ];
      if (Math.hypot(...n) < 1e-9) continue; // pole triangles are degenerate
      const c = [0, 1, 2].map((q) => p[i + q] + p[j + q] + p[k + q]);
      expect(n[0] * c[0] + n[1] * c[1] + n[2] * c[2]).toBeGreaterThan(0);
    }
  });

  it('the step of the central differences is 2^-17 of the range', () => {
    expect(FD_STEP).toBe(2 ** -17);
  });
});

describe("Klein bottle (the slide's code)", () => {
  const k = kleinBottle();
  const n1 = new Float64Array(3);
  const n2 = new Float64Array(3);

  it('every normal is finite and unit, also at the branch switch u = pi and the wrap', () => {
    const m = tessellate(k, { nu: 96, nv: 48, analytic: false });
    expect(allUnit(m.normals)).toBe(0);
    expect(m.stats.fallback).toBe(0);
  });

  it('the normal is continuous across u = pi where the surface is smooth (v = pi/2, 3pi/2)', () => {
    for (const v of [Math.PI / 2, (3 * Math.PI) / 2]) {
      surfaceNormal(n1, k, Math.PI - 1e-4, v, { analytic: false });
      surfaceNormal(n2, k, Math.PI + 1e-4, v, { analytic: false });
      expect(angle(n1, n2)).toBeLessThan(0.01);
    }
  });

  it('elsewhere at u = pi dP/du jumps: the kink is bounded (about 10.4 degrees at most, at v = pi)', () => {
    let max = 0;
    for (let j = 0; j <= 72; j++) {
      const v = (j / 72) * 2 * Math.PI;
      surfaceNormal(n1, k, Math.PI - 1e-4, v, { analytic: false });
      surfaceNormal(n2, k, Math.PI + 1e-4, v, { analytic: false });
      max = Math.max(max, angle(n1, n2));
    }
    expect(max).toBeGreaterThan(10);
    expect(max).toBeLessThan(10.5);
  });

  it('at the wrap u = 2 pi -> 0 the normal reverses (one-sided surface)', () => {
    // P(2 pi, v) = P(0, pi - v): same point, opposite normal.
    const v = 1.1;
    surfaceNormal(n1, k, 2 * Math.PI - 1e-6, v, { analytic: false });
    surfaceNormal(n2, k, 1e-6, Math.PI - v, { analytic: false });
    expect(angle(n1, n2)).toBeGreaterThan(179);
  });
});

describe('supertoroids and superellipsoids (Barr), exponents 0.01 to 20 (the panels: 0.05 to 10)', () => {
  const exps = [0.01, 0.05, 0.1, 0.5, 1, 2, 3, 5, 10, 20];
  it('finite unit normals on grids that hit cos w = 0 and sin w = 0 exactly', () => {
    for (const e1 of exps) {
      for (const e2 of exps) {
        for (const s of [supertoroid({ e1, e2 }), superellipsoid({ e1, e2 })]) {
          // 16 divisions hit the quarter turns exactly, as 24 did, at two thirds of the work.
          const m = tessellate(s, { nu: 16, nv: 16 });
          expect(allUnit(m.normals), `e1=${e1} e2=${e2}`).toBe(0);
          for (let i = 0; i < m.positions.length; i++)
            expect(Number.isFinite(m.positions[i])).toBe(true);
        }
      }
    }
  });

  it("Barr's closed form agrees with the cross product where the latter is well defined", () => {
    for (const [e1, e2] of [
      [0.5, 0.5],
      [1, 1],
      [3, 2],
    ]) {
      const s = supertoroid({ e1, e2 });
      const crossOnly = { ...s, normal: undefined };
      for (const [u, v] of [
        [0.3, 0.4],
        [-1.1, 2.2],
        [2.5, -0.7],
      ]) {
        const a = surfaceNormal(new Float64Array(3), s, u, v);
        const b = surfaceNormal(new Float64Array(3), crossOnly, u, v, { analytic: false });
        expect(angle(a, b), `e1=${e1} e2=${e2} at ${u},${v}`).toBeLessThan(1e-4);
      }
    }
  });

  it('torus with analytic partials: normal points away from the tube centre', () => {
    const m = tessellate(torus(1, 0.4), { nu: 16, nv: 8 });
    for (let i = 0; i < m.positions.length; i += 3) {
      const [x, y, z] = m.positions.subarray(i, i + 3);
      const q = Math.hypot(x, y);
      const c = [x - x / q, y - y / q, z];
      expect(
        c[0] * m.normals[i] + c[1] * m.normals[i + 1] + c[2] * m.normals[i + 2],
      ).toBeGreaterThan(0);
    }
  });
});

describe('implicit surfaces: normal = gradient', () => {
  const pts = (/** @type {(p: number[]) => number[]} */ onSurface) => {
    const out = [];
    for (let i = 0; i < 200; i++) {
      const th = Math.acos(1 - (2 * (i + 0.5)) / 200);
      const ph = i * 2.399963;
      out.push(
        ...onSurface([Math.sin(th) * Math.cos(ph), Math.sin(th) * Math.sin(ph), Math.cos(th)]),
      );
    }
    return out;
  };

  it('central differences: float noise at tiny steps, bias at large ones, small error at the default', () => {
    for (const s of [
      implicitSphere(),
      implicitEllipsoid(),
      implicitTorus(),
      implicitSuperquadric(0.8, 0.8),
    ]) {
      const points =
        s.name === 'torus'
          ? pts(([x, y, z]) => {
              const a = Math.atan2(y, x);
              return [(1 + 0.4 * x) * Math.cos(a * 3), (1 + 0.4 * x) * Math.sin(a * 3), 0.4 * z];
            })
          : pts((p) => p.map((c, k) => c * [1.2, 0.8, 0.6][k] ** (s.name === 'ellipsoid' ? 1 : 0)));
      const [tiny, best, big] = gradientErrorByStep(s, points, [1e-7, DEFAULT_STEP, 0.5]);
      expect(best.mean, s.name).toBeLessThan(0.05);
      expect(tiny.mean, s.name).toBeGreaterThan(best.mean);
      if (s.name !== 'sphere') expect(big.mean, s.name).toBeGreaterThan(best.mean); // a quadratic's CD is exact
    }
  });
});

describe('supertoroid seams and the glyph field', () => {
  it('the seam at w = +-pi closes for tiny exponents (sin pi is snapped to 0)', () => {
    for (const e of [0.05, 0.01]) {
      const s = supertoroid({ e1: e, e2: e });
      const a = new Float64Array(3);
      const b = new Float64Array(3);
      for (const eta of [-2, 0.3, 1.7]) {
        s.position(a, -Math.PI, eta);
        s.position(b, Math.PI, eta);
        expect(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), `e=${e}`).toBeLessThan(1e-9);
      }
    }
  });

  it('every glyph normal is finite and unit', async () => {
    const { glyphField } = await import('../../src/geometry/glyphs.js');
    const g = glyphField({ cols: 4, rows: 3, nu: 12, nv: 8 });
    expect(allUnit(g.normals)).toBe(0);
    expect(g.indices.length).toBe(4 * 3 * 12 * 8 * 6);
  });
});

describe('scale extremes', () => {
  it('parametric normals stay finite and unit at scales 1e-6 and 1e6', () => {
    for (const s of [1e-6, 1e6]) {
      for (const surf of [
        ellipsoid(s, 2 * s, 0.5 * s),
        torus(s, 0.4 * s),
        supertoroid({ e1: 0.2, e2: 4, a1: s, a2: s, a3: s }),
      ]) {
        const m = tessellate(surf, { nu: 24, nv: 12 });
        expect(allUnit(m.normals), `scale ${s}`).toBe(0);
      }
    }
  });
});

describe('central differences: bias only where the third derivative is not zero (the implicit page says so)', () => {
  it('exact on quadrics at any step; biased on the torus and the superquadric at a large step', async () => {
    const { implicitSuperquadric, gradientErrorByStep } =
      await import('../../src/geometry/implicit.js');
    // Points near each surface, away from the axes (where the torus's gradient has no direction).
    const pts = [];
    for (let i = 0; i < 64; i++) {
      const t = (i / 64) * 2 * Math.PI;
      pts.push(0.7 * Math.cos(t), 0.55 * Math.sin(t), 0.3 * Math.sin(3 * t));
    }
    const at = (/** @type {any} */ s, /** @type {number} */ h) =>
      gradientErrorByStep(s, pts, [h])[0].mean;
    expect(at(implicitSphere(), 0.5)).toBeLessThan(1e-3);
    expect(at(implicitEllipsoid(), 0.5)).toBeLessThan(1e-3);
    expect(at(implicitTorus(), 0.5)).toBeGreaterThan(0.5);
    expect(at(implicitSuperquadric(), 0.5)).toBeGreaterThan(0.5);
    // ... and on a quadric the error falls as the step grows (rounding only).
    expect(at(implicitSphere(), 1e-6)).toBeGreaterThan(at(implicitSphere(), 1e-2));
  });
});
