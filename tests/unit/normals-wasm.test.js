import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import {
  areaVertexNormalsWasm,
  createNormalsWorkspace,
  wasmKernel,
} from '../../src/geometry/normalsWasm.js';
import { vertexNormals, angularError } from '../../src/geometry/normals.js';
import { tessellate } from '../../src/geometry/parametric.js';
import { torus } from '../../src/geometry/surfaces.js';
import { assembleKernel, moduleText } from '../../src/geometry/wasm/build.js';

describe('the WebAssembly vertex-normal kernel', () => {
  it('is the assembly of the committed normals.wat', async () => {
    const committed = readFileSync(
      new URL('../../src/geometry/wasm/normals-wasm.js', import.meta.url),
      'utf8',
    );
    expect(committed).toBe(moduleText(await assembleKernel()));
  });

  it("gives the JS loop's area-weighted normals, to float32 rounding", () => {
    expect(wasmKernel()).not.toBeNull();
    const m = tessellate(torus(1, 0.4), { nu: 60, nv: 30, normals: false });
    const js = vertexNormals(m.positions, m.indices, { weighting: 'area', kernel: 'js' });
    const wasm = /** @type {Float32Array} */ (areaVertexNormalsWasm(m.positions, m.indices));
    expect(angularError(wasm, js).max).toBeLessThan(1e-3);
    expect(vertexNormals(m.positions, m.indices, { weighting: 'area', kernel: 'wasm' })).toEqual(
      wasm,
    );
  });

  it('handles degenerate triangles, isolated vertices and 16-bit indices; grows its memory', () => {
    const p = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 5, 5, 5]);
    const n = /** @type {Float32Array} */ (
      areaVertexNormalsWasm(p, new Uint16Array([0, 1, 2, 0, 1, 3]))
    );
    expect(Array.from(n.slice(0, 3)).map(Math.abs)).toEqual([0, 0, 1]);
    expect(Array.from(n.slice(9))).toEqual([0, 0, 1, 0, 0, 1]); // collinear-only and isolated: fallback
    const big = tessellate(torus(1, 0.4), { nu: 400, nv: 200, normals: false });
    const r = /** @type {Float32Array} */ (
      areaVertexNormalsWasm(big.positions, Uint32Array.from(big.indices))
    );
    for (let i = 0; i < r.length; i += 3)
      expect(Math.abs(Math.hypot(r[i], r[i + 1], r[i + 2]) - 1)).toBeLessThan(1e-5);
  });

  it('a workspace computes in place: every vertex count mod 4, degenerate and non-finite sums', () => {
    for (let nv = 3; nv <= 11; nv++) {
      // A fan around vertex 0 plus, at a varying place, a zero-area triangle, an isolated vertex
      // and one vertex at infinity: the SIMD loop and the scalar tail both see each case.
      const p = new Float32Array(nv * 3);
      for (let i = 1; i < nv; i++) {
        const a = (i / nv) * 2 * Math.PI;
        p.set([Math.cos(a), Math.sin(a), 0.3 * (i % 3)], i * 3);
      }
      const tris = [];
      for (let i = 1; i + 1 < nv - 2; i++) tris.push(0, i, i + 1);
      tris.push(nv - 2, nv - 2, 1); // zero area
      p.set([Infinity, 0, 0], (nv - 1) * 3);
      tris.push(nv - 1, 1, 2); // a sum that is not finite
      const ws = /** @type {NonNullable<ReturnType<typeof createNormalsWorkspace>>} */ (
        createNormalsWorkspace(nv, tris.length)
      );
      ws.positions.set(p);
      ws.indices.set(tris);
      const got = ws.compute();
      const idx = Uint32Array.from(tris);
      const js = vertexNormals(p, idx, { weighting: 'area', kernel: 'js' });
      for (let v = 0; v < nv; v++) {
        const g = Array.from(got.subarray(v * 3, v * 3 + 3));
        expect(g.every(Number.isFinite)).toBe(true);
        expect(Math.hypot(...g)).toBeCloseTo(1, 5);
        if (v === nv - 1 || v === nv - 2) expect(g).toEqual([0, 0, 1]);
        else if (Number.isFinite(js[v * 3]) && Math.hypot(js[v * 3], js[v * 3 + 1]) > 0)
          expect(
            angularError(got.subarray(v * 3, v * 3 + 3), js.subarray(v * 3, v * 3 + 3)).max,
          ).toBeLessThan(1e-3);
      }
    }
  });

  it('a workspace follows its positions as they move (views stay valid), and the subset counts', () => {
    const m = tessellate(torus(1, 0.4), { nu: 40, nv: 20, normals: false });
    const nv = m.positions.length / 3;
    const ws = /** @type {NonNullable<ReturnType<typeof createNormalsWorkspace>>} */ (
      createNormalsWorkspace(nv + 5, m.indices.length + 9)
    );
    ws.positions.set(m.positions);
    ws.indices.set(m.indices);
    const n0 = ws.compute(nv, m.indices.length).slice(0, nv * 3);
    expect(
      angularError(n0, vertexNormals(m.positions, m.indices, { weighting: 'area' })).max,
    ).toBeLessThan(1e-3);
    // Squash along z in place: the normals tilt, computed without any new array.
    for (let i = 2; i < nv * 3; i += 3) ws.positions[i] *= 0.25;
    const squashed = Float32Array.from(ws.positions.subarray(0, nv * 3));
    const n1 = ws.compute(nv, m.indices.length);
    expect(angularError(n1.subarray(0, nv * 3), n0).max).toBeGreaterThan(10);
    expect(
      angularError(
        n1.subarray(0, nv * 3),
        vertexNormals(squashed, m.indices, { weighting: 'area', kernel: 'js' }),
      ).max,
    ).toBeLessThan(1e-3);
  });

  it('a workspace stays right after out-of-range indices and a trapped call (its accumulator is reused)', () => {
    const m = tessellate(torus(1, 0.4), { nu: 8, nv: 4, normals: false });
    const nv = m.positions.length / 3;
    const fresh = () => {
      const w = /** @type {NonNullable<ReturnType<typeof createNormalsWorkspace>>} */ (
        createNormalsWorkspace(nv, m.indices.length)
      );
      w.positions.set(m.positions);
      w.indices.set(m.indices);
      return Float32Array.from(w.compute());
    };
    const want = fresh();
    const ws = /** @type {NonNullable<ReturnType<typeof createNormalsWorkspace>>} */ (
      createNormalsWorkspace(nv, m.indices.length)
    );
    ws.positions.set(m.positions);
    // A call over the first 4 vertices whose indices reach past them: those sums are not
    // normalised (nor cleared) by that call, and must not leak into the next, larger one.
    ws.indices.set([0, 1, 2, nv - 1, nv - 2, nv - 3]);
    ws.compute(4, 6);
    ws.indices.set(m.indices);
    expect(Array.from(ws.compute())).toEqual(Array.from(want));
    // An index far outside the memory traps in the kernel after part of the sums were made.
    ws.indices.set([0, 1, 2, 0, 1, 2 ** 28 + 5]); // its position lies past the end of the memory
    expect(() => ws.compute(nv, 6)).toThrow();
    ws.indices.set(m.indices);
    expect(Array.from(ws.compute())).toEqual(Array.from(want));
  });
});
