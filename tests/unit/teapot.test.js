import { describe, it, expect } from 'vitest';
import { angle } from '../support/angles.js';
import { bernstein3, evalPatch } from '../../src/geometry/bezier.js';
import {
  createTeapot,
  teapotPatch,
  patchControlTexels,
  PATCH_COUNT,
} from '../../src/geometry/teapot.js';
import { createAdaptiveTeapot } from '../../src/geometry/adaptiveTeapot.js';
import { weldIndexed } from '../../src/geometry/mesh.js';
import { PATCHES, VERTICES } from '../../src/geometry/teapot-data.js';
import { checkOrientation, signedVolume } from '../../src/geometry/orientation.js';
import { surfaceNormal } from '../../src/geometry/parametric.js';

describe('Bézier patches', () => {
  it('Bernstein basis: partition of unity, derivatives sum to zero', () => {
    const b = new Float64Array(4);
    const d = new Float64Array(4);
    for (const t of [0, 0.2, 0.5, 0.9, 1]) {
      bernstein3(b, d, t);
      expect(b.reduce((s, x) => s + x, 0)).toBeCloseTo(1, 12);
      expect(d.reduce((s, x) => s + x, 0)).toBeCloseTo(0, 12);
    }
  });

  it('interpolates the corner control points', () => {
    const p = new Float64Array(3);
    const patch = PATCHES.subarray(4 * 16, 5 * 16);
    evalPatch(VERTICES, patch, 0, 0, p);
    for (let k = 0; k < 3; k++) expect(p[k]).toBeCloseTo(VERTICES[patch[0] * 3 + k], 6);
    evalPatch(VERTICES, patch, 1, 1, p);
    for (let k = 0; k < 3; k++) expect(p[k]).toBeCloseTo(VERTICES[patch[15] * 3 + k], 6);
  });

  it('partial derivatives match central differences on every patch', () => {
    const du = new Float64Array(3);
    const dv = new Float64Array(3);
    const a = new Float64Array(3);
    const b = new Float64Array(3);
    const h = 1e-5;
    for (let k = 0; k < PATCH_COUNT; k++) {
      const patch = PATCHES.subarray(k * 16, k * 16 + 16);
      for (const [u, v] of [
        [0.3, 0.6],
        [0.9, 0.1],
      ]) {
        evalPatch(VERTICES, patch, u, v, undefined, du, dv);
        evalPatch(VERTICES, patch, u + h, v, a);
        evalPatch(VERTICES, patch, u - h, v, b);
        for (let c = 0; c < 3; c++) expect(du[c]).toBeCloseTo((a[c] - b[c]) / (2 * h), 5);
        evalPatch(VERTICES, patch, u, v + h, a);
        evalPatch(VERTICES, patch, u, v - h, b);
        for (let c = 0; c < 3; c++) expect(dv[c]).toBeCloseTo((a[c] - b[c]) / (2 * h), 5);
      }
    }
  });
});

describe('the Utah teapot', () => {
  it('has 32 patches and the expected triangle count (degenerate cusp triangles removed)', () => {
    expect(PATCH_COUNT).toBe(32);
    for (const n of [4, 10])
      expect(createTeapot({ level: n }).indices.length / 3).toBe(32 * 2 * n * n - 8 * n);
  });

  for (const level of [3, 10]) {
    it(`is consistently oriented, outward, and closed but for its openings (level ${level})`, () => {
      const t = createTeapot({ level });
      const w = weldIndexed(t.positions, t.indices);
      const r = checkOrientation(w.indices);
      expect(r.consistent).toBe(true);
      expect(r.nonManifoldEdges).toBe(0);
      // Open: the rim's top and the lid's bottom (4 patches each), the spout's tip and base and
      // the handle's two ends (2 patches each): 16 patch edges of `level` segments.
      expect(r.boundaryEdges).toBe(16 * level);
      expect(signedVolume(w.positions, w.indices)).toBeGreaterThan(0);
    });

    it(`every normal is finite and unit, both methods (level ${level})`, () => {
      for (const normals of /** @type {const} */ (['patch', 'averaged'])) {
        const t = createTeapot({ level, normals });
        for (let i = 0; i < t.normals.length; i += 3) {
          const l = Math.hypot(t.normals[i], t.normals[i + 1], t.normals[i + 2]);
          expect(Math.abs(l - 1)).toBeLessThan(1e-5);
        }
        expect(t.stats.fallback).toBe(0);
      }
    });
  }

  it('at the collapsed corners (lid knob, bottom centre) the normal is the limit direction', () => {
    const n0 = new Float64Array(3);
    const n1 = new Float64Array(3);
    let found = 0;
    for (let k = 0; k < PATCH_COUNT; k++) {
      const s = teapotPatch(k);
      const du = new Float64Array(3);
      const dv = new Float64Array(3);
      for (const [u, v] of [
        [0.5, 0],
        [0.5, 1],
        [0, 0.5],
        [1, 0.5],
      ]) {
        s.partials?.(du, dv, u, v);
        if (Math.hypot(...du) > 1e-9 && Math.hypot(...dv) > 1e-9) continue;
        found++;
        surfaceNormal(n0, s, u, v);
        // Approach the collapsed edge from inside: the normals converge to it.
        const inward = [u === 0 ? 1e-6 : u === 1 ? -1e-6 : 0, v === 0 ? 1e-6 : v === 1 ? -1e-6 : 0];
        surfaceNormal(n1, s, u + inward[0], v + inward[1]);
        expect(angle(n0, n1), `patch ${k} at ${u},${v}`).toBeLessThan(0.01);
        expect(Math.abs(n0[2])).toBeGreaterThan(0.999); // knob top and bottom centre face +-z
      }
    }
    expect(found).toBeGreaterThanOrEqual(8); // 4 lid patches and 4 bottom patches
  });
});

describe('normals per fragment (lit.frag PATCH_NORMALS): what the shader is given', () => {
  /**
   * The shader's sums over the texels (row k, texel 4 i + j), in JS: dP/du x dP/dv.
   * @param {Float32Array} texels @param {number} k @param {number} u @param {number} v
   */
  const fromTexels = (texels, k, u, v) => {
    const bu = new Float64Array(4);
    const dbu = new Float64Array(4);
    const bv = new Float64Array(4);
    const dbv = new Float64Array(4);
    bernstein3(bu, dbu, u);
    bernstein3(bv, dbv, v);
    const su = [0, 0, 0];
    const sv = [0, 0, 0];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++)
        for (let x = 0; x < 3; x++) {
          const p = texels[(k * 16 + i * 4 + j) * 4 + x];
          su[x] += bv[i] * dbu[j] * p;
          sv[x] += dbv[i] * bu[j] * p;
        }
    return [
      su[1] * sv[2] - su[2] * sv[1],
      su[2] * sv[0] - su[0] * sv[2],
      su[0] * sv[1] - su[1] * sv[0],
    ];
  };

  it('the control-point texels give the patch normals the meshes carry', () => {
    const { width, height, data } = patchControlTexels();
    expect([width, height, data.length]).toEqual([16, PATCH_COUNT, 16 * PATCH_COUNT * 4]);
    const n = new Float64Array(3);
    let worst = 0;
    for (let k = 0; k < PATCH_COUNT; k++)
      for (const [u, v] of [
        [0.3, 0.6],
        [0.5, 0.5],
        [0.9, 0.15],
      ]) {
        surfaceNormal(n, teapotPatch(k), u, v);
        worst = Math.max(worst, angle(fromTexels(data, k, u, v), Array.from(n)));
      }
    // Float32 control points against the table's doubles: far under the 0.037° the page needs.
    expect(worst).toBeLessThan(1e-3);
  });

  it('each vertex (u, v, patch) evaluates to the vertex itself, uniform and by the view', () => {
    const p = new Float64Array(3);
    const meshes = [
      createTeapot({ level: 5, patchCoords: true }),
      createAdaptiveTeapot(
        Array.from({ length: PATCH_COUNT }, (_, k) => 2 + (k % 7)),
        { patchCoords: true },
      ),
    ];
    for (const m of meshes) {
      const c = /** @type {Float32Array} */ (m.patchCoords);
      expect(c.length).toBe(m.positions.length);
      let worst = 0;
      for (let i = 0; i < c.length / 3; i++) {
        const k = c[i * 3 + 2];
        expect(Number.isInteger(k) && k >= 0 && k < PATCH_COUNT).toBe(true);
        evalPatch(VERTICES, PATCHES.subarray(k * 16, k * 16 + 16), c[i * 3], c[i * 3 + 1], p);
        for (let x = 0; x < 3; x++)
          worst = Math.max(worst, Math.abs(p[x] - m.positions[i * 3 + x]));
      }
      expect(worst).toBeLessThan(1e-5);
    }
    // Only built when asked for.
    expect(createTeapot({ level: 3 }).patchCoords).toBeUndefined();
    expect(createAdaptiveTeapot(new Array(PATCH_COUNT).fill(3)).patchCoords).toBeUndefined();
  });
});
