import { describe, it, expect } from 'vitest';
import { vertexShaderRuns } from '../../src/geometry/vertexCache.js';
import { renumberByFirstUse } from '../../src/geometry/mesh.js';
import { tessellate, STRIP } from '../../src/geometry/parametric.js';
import { torus, ellipsoid } from '../../src/geometry/surfaces.js';
import { checkOrientation, signedVolume } from '../../src/geometry/orientation.js';
import { weldIndexed, dropDegenerate } from '../../src/geometry/mesh.js';
import { createTeapot } from '../../src/geometry/teapot.js';

/** The plain order: quad by quad along each strip row, (a, b, d) then (a, d, c), row-major numbers. */
function plainGrid(/** @type {number} */ nu, /** @type {number} */ nv) {
  const idx = [];
  for (let i0 = 0; i0 < nu; i0 += STRIP)
    for (let j = 0; j < nv; j++)
      for (let i = i0; i < Math.min(nu, i0 + STRIP); i++) {
        const a = j * (nu + 1) + i;
        const c = a + nu + 1;
        idx.push(a, a + 1, c + 1, a, c + 1, c);
      }
  return Uint32Array.from(idx);
}

describe('SwiftShader vertex-cache model', () => {
  it('one run per miss, covering the next four stream entries', () => {
    // 0 1 2 miss at 0 shades 0 1 2 3; 3 hits; 4 misses (shades 4 5 6, the batch ends).
    expect(vertexShaderRuns([0, 1, 2, 3, 1, 4, 5, 6, 4]).runs).toBe(2);
    // New vertices six entries apart: each one is a run of its own (its lanes re-shade old ones).
    expect(vertexShaderRuns([0, 1, 2, 0, 2, 1, 3, 0, 1, 1, 0, 3, 4, 0, 1]).runs).toBe(3);
  });

  it('direct-mapped: indices 64 apart evict each other', () => {
    expect(vertexShaderRuns([0, 64, 0, 64, 0, 64]).runs).toBe(6);
    expect(vertexShaderRuns([0, 63, 0, 63, 0, 63]).runs).toBe(1);
  });

  it('every batch of 128 triangles starts with an empty cache', () => {
    const one = Array.from({ length: 128 }, () => [0, 1, 2]).flat();
    expect(vertexShaderRuns(one).runs).toBe(1);
    expect(vertexShaderRuns([...one, 0, 1, 2]).runs).toBe(2);
    expect(vertexShaderRuns([...one, 0, 1, 2], { batch: 256 }).runs).toBe(1);
    expect(vertexShaderRuns([...one, 0, 1, 2], { batch: Infinity }).runs).toBe(1);
  });

  it("the tessellator's order needs about half the runs of the plain strip order", () => {
    for (const [nu, nv] of [
      [60, 60],
      [64, 32],
      [100, 50],
    ]) {
      const plain = vertexShaderRuns(plainGrid(nu, nv));
      const ours = vertexShaderRuns(tessellate(torus(1, 0.4), { nu, nv, normals: false }).indices);
      // The plain order shades almost every vertex 4 times over (one new vertex a run).
      expect(plain.lanesPerVertex).toBeGreaterThan(3);
      expect(ours.runsPerTriangle).toBeLessThan(0.27);
      expect(ours.runs).toBeLessThan(0.55 * plain.runs);
    }
  });

  it('keeps every triangle, outward and consistent, with either winding of the surface', () => {
    for (const s of [torus(1, 0.4), ellipsoid(1.5, 1, 0.6)]) {
      for (const [nu, nv] of [
        [12, 6],
        [17, 9],
      ]) {
        const m = tessellate(s, { nu, nv, normals: false });
        expect(m.indices.length).toBe(nu * nv * 6);
        const w = weldIndexed(m.positions, m.indices);
        const closed = dropDegenerate(w.indices); // the ellipsoid's poles collapse
        expect(signedVolume(w.positions, closed)).toBeGreaterThan(0);
        const r = checkOrientation(closed);
        expect(r.inconsistentEdges).toBe(0);
        expect(r.boundaryEdges).toBe(0);
        // Every quad of the grid is there, each once.
        const quads = new Set();
        for (let t = 0; t < m.indices.length; t += 3) {
          const key = [0, 1, 2]
            .map((k) => m.indices[t + k])
            .sort((a, b) => a - b)
            .join();
          expect(quads.has(key)).toBe(false);
          quads.add(key);
        }
      }
    }
    expect(ellipsoid().orientation ?? 1).toBe(-1); // the flipped winding is covered
    const runs = vertexShaderRuns(
      tessellate(ellipsoid(), { nu: 64, nv: 32, normals: false }).indices,
    );
    expect(runs.runsPerTriangle).toBeLessThan(0.27);
  });

  it('the dense teapot keeps that order through its assembly', () => {
    const t = createTeapot({ level: 24 });
    expect(vertexShaderRuns(t.indices).runsPerTriangle).toBeLessThan(0.26);
  });
});

describe('renumberByFirstUse', () => {
  it('numbers vertices by first use, keeps every triangle and its per-vertex data', () => {
    const mesh = {
      positions: Float32Array.from([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 9, 9, 9]),
      uvs: Float32Array.from([0, 0.5, 1, 0.5, 2, 0.5, 3, 0.5, 9, 9]),
      indices: Uint16Array.from([3, 1, 2, 2, 1, 0]),
    };
    const before = Array.from(mesh.indices, (i) => mesh.positions[i * 3]);
    renumberByFirstUse(mesh);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 2, 1, 3]);
    expect(Array.from(mesh.indices, (i) => mesh.positions[i * 3])).toEqual(before);
    expect(Array.from(mesh.indices, (i) => mesh.uvs[i * 2])).toEqual(before);
    // The unused vertex goes last.
    expect(Array.from(mesh.positions.subarray(12))).toEqual([9, 9, 9]);
  });
});
