import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { areaVertexNormalsWasm, wasmKernel } from '../../src/geometry/normalsWasm.js';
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
});
