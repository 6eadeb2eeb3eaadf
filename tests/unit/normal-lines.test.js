import { describe, it, expect } from 'vitest';
import {
  normalSegments,
  faceNormalSegments,
  normalLength,
} from '../../src/geometry/normalLines.js';

describe('normal segments', () => {
  it('go from each point along its normal, at the given length (any normal length in)', () => {
    const p = new Float32Array([1, 2, 3, -1, 0, 0]);
    const n = new Float32Array([0, 0, 2, 3, 4, 0]);
    expect(Array.from(normalSegments(p, n, 0.5))).toEqual(
      [1, 2, 3, 1, 2, 3.5, -1, 0, 0, -1 + 0.3, 0.4, 0].map(Math.fround),
    );
  });

  it('leave out zero and non-finite normals (no zero-length line)', () => {
    const p = new Float32Array([0, 0, 0, 1, 1, 1, 2, 2, 2]);
    const n = new Float32Array([0, 0, 0, 0, 1, 0, NaN, 0, 0]);
    const s = normalSegments(p, n, 1);
    expect(Array.from(s)).toEqual([1, 1, 1, 1, 2, 1]);
  });

  it('face normals start at the centroid; a zero-area face has none', () => {
    // A CCW triangle in z = 0 (normal +z) and a degenerate one.
    const p = new Float32Array([0, 0, 0, 3, 0, 0, 0, 3, 0, 6, 0, 0]);
    const s = faceNormalSegments(p, new Uint16Array([0, 1, 2, 0, 1, 3]), 2);
    expect(Array.from(s)).toEqual([1, 1, 0, 1, 1, 2]);
  });

  it('a default length from the bounding radius, finite for empty and point meshes', () => {
    expect(normalLength(new Float32Array([-2, 0, 0, 2, 0, 0]), 0.1)).toBeCloseTo(0.2, 6);
    expect(normalLength(new Float32Array([]))).toBe(0.15);
    expect(normalLength(new Float32Array([5, 5, 5]))).toBe(0.15);
  });
});
