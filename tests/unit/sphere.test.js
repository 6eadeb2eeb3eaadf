import { describe, it, expect } from 'vitest';
import { createSphere } from '../../src/geometry/sphere.js';

describe('createSphere', () => {
  it('has analytic unit normals n = p / r', () => {
    const r = 2.5;
    const s = createSphere({ radius: r, segments: 12, rings: 7 });
    for (let i = 0; i < s.positions.length; i += 3) {
      const len = Math.hypot(s.normals[i], s.normals[i + 1], s.normals[i + 2]);
      expect(len).toBeCloseTo(1, 6);
      for (let k = 0; k < 3; k++) expect(s.positions[i + k] / r).toBeCloseTo(s.normals[i + k], 6);
    }
  });

  it('is counter-clockwise seen from outside, with no zero-area triangle', () => {
    const s = createSphere({ segments: 9, rings: 5 });
    const p = s.positions;
    for (let t = 0; t < s.indices.length; t += 3) {
      const [a, b, c] = [s.indices[t] * 3, s.indices[t + 1] * 3, s.indices[t + 2] * 3];
      const e1 = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const e2 = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
      ];
      const centroid = [0, 1, 2].map((k) => p[a + k] + p[b + k] + p[c + k]);
      expect(Math.hypot(...n)).toBeGreaterThan(1e-6);
      expect(n[0] * centroid[0] + n[1] * centroid[1] + n[2] * centroid[2]).toBeGreaterThan(0);
    }
  });

  it('uses 16-bit indices when they fit and clamps silly resolutions', () => {
    expect(createSphere({ segments: 64, rings: 32 }).indices).toBeInstanceOf(Uint16Array);
    const tiny = createSphere({ segments: 0, rings: -3 });
    expect(tiny.indices.length).toBeGreaterThan(0);
  });
});

describe('16-bit index windows', () => {
  it('split triangles into runs within 65536 vertices, or give up', async () => {
    const { splitFor16Bit } = await import('../../src/gl/buffers.js');
    // Two pieces of 40000 vertices each, triangles local to their piece.
    const idx = [];
    for (let p = 0; p < 2; p++)
      for (let i = 0; i < 39998; i += 3)
        idx.push(p * 40000 + i, p * 40000 + i + 1, p * 40000 + i + 2);
    const parts = splitFor16Bit(idx);
    expect(parts?.length).toBe(2);
    for (const part of parts ?? []) {
      const slice = idx.slice(part.first, part.first + part.count);
      expect(Math.max(...slice) - part.base).toBeLessThan(65536);
      expect(Math.min(...slice)).toBeGreaterThanOrEqual(part.base);
    }
    expect(parts?.reduce((s, p) => s + p.count, 0)).toBe(idx.length);
    // Triangles that jump across the whole range: no split.
    const jumpy = [];
    for (let i = 0; i < 100; i++) jumpy.push(0, 70000 + i, 1);
    expect(splitFor16Bit(jumpy)).toBeNull();
  });
});
