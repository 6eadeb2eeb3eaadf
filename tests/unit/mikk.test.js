/**
 * MikkTSpace tangents through the package (its CommonJS build in Node): on the tessellated
 * sphere they are unit, orthogonal to the normal, along dP/du (the uv gradient's direction) and
 * finite at the poles.
 */
import { describe, it, expect } from 'vitest';
import { createRequire } from 'node:module';
import { mikkTangents } from '../../src/geometry/mikk.js';
import { tessellate } from '../../src/geometry/parametric.js';
import { ellipsoid } from '../../src/geometry/surfaces.js';

const { generateTangents } = createRequire(import.meta.url)('mikktspace');

describe('MikkTSpace tangents', () => {
  it('unit, orthogonal to the normal, along dP/du, finite everywhere', () => {
    const sphere = /** @type {any} */ (tessellate(ellipsoid(1, 1, 1), { nu: 32, nv: 16 }));
    const m = mikkTangents(sphere, generateTangents);
    const t = /** @type {Float32Array} */ (m.tangents);
    expect(t.length).toBe((sphere.indices.length / 3) * 3 * 4);
    expect(t.every(Number.isFinite)).toBe(true);
    let along = 0;
    let count = 0;
    for (let k = 0; k < t.length / 4; k++) {
      const [x, y, z, w] = t.subarray(k * 4, k * 4 + 4);
      const [nx, ny, nz] = m.normals.subarray(k * 3, k * 3 + 3);
      expect(Math.hypot(x, y, z)).toBeCloseTo(1, 4);
      expect(Math.abs(x * nx + y * ny + z * nz)).toBeLessThan(1e-3);
      expect(Math.abs(w)).toBe(1);
      // dP/du of the sphere at this corner: (−y, x, 0) / |·| (away from the poles).
      const [px, py] = m.positions.subarray(k * 3, k * 3 + 2);
      const r = Math.hypot(px, py);
      if (r > 0.3) {
        along += (-py * x + px * y) / r;
        count++;
      }
    }
    expect(along / count).toBeGreaterThan(0.99);
  });
});
