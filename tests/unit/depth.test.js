/**
 * Depth-buffer arithmetic (src/shading/depth.js) at its ends and against numerical derivatives.
 */
import { describe, it, expect } from 'vitest';
import {
  windowDepth,
  eyeDistance,
  depthSlope,
  depthResolution,
  ulp32,
} from '../../src/shading/depth.js';
import { createDisc } from '../../src/geometry/quad.js';
import { targetBytes } from '../../src/gl/framebuffers.js';

describe('depth buffer arithmetic', () => {
  it('maps near to 0 and far to 1 (reversed: 1 and 0), and has no depth behind the eye', () => {
    for (const [n, f] of [
      [0.01, 100],
      [0.1, 100],
      [1, 1000],
    ]) {
      expect(windowDepth(n, n, f)).toBeCloseTo(0, 12);
      expect(windowDepth(f, n, f)).toBeCloseTo(1, 12);
      expect(windowDepth(n, n, f, true)).toBeCloseTo(1, 12);
      expect(windowDepth(f, n, f, true)).toBeCloseTo(0, 12);
    }
    expect(windowDepth(0, 0.1, 100)).toBeNaN();
    expect(windowDepth(-1, 0.1, 100)).toBeNaN();
  });

  it('linearises back to the eye distance (both conventions)', () => {
    for (const d of [0.1, 0.5, 3, 42, 99]) {
      expect(eyeDistance(windowDepth(d, 0.1, 100), 0.1, 100)).toBeCloseTo(d, 6);
      expect(eyeDistance(windowDepth(d, 0.1, 100, true), 0.1, 100, true)).toBeCloseTo(d, 6);
    }
  });

  it('the slope is the derivative of w, and the 24-bit resolution is the textbook formula', () => {
    const n = 0.1;
    const f = 100;
    for (const d of [0.5, 2, 10, 50]) {
      const h = d * 1e-6;
      const numeric = (windowDepth(d + h, n, f) - windowDepth(d - h, n, f)) / (2 * h);
      expect(depthSlope(d, n, f) / numeric).toBeCloseTo(1, 6);
      expect(depthResolution(d, n, f, 'd24')).toBeCloseTo(
        (d * d * (f - n)) / (f * n * 2 ** 24),
        15,
      );
      expect(depthResolution(d, n, f, 'd16') / depthResolution(d, n, f, 'd24')).toBeCloseTo(256, 9);
    }
  });

  it('float: spacing of float32 values, and reversed Z far finer than forward at a distance', () => {
    expect(ulp32(1)).toBe(2 ** -23);
    expect(ulp32(0.75)).toBe(2 ** -24);
    expect(ulp32(0)).toBe(2 ** -149);
    // Forward, w is near 1 far away: float32 is no better than 24 bits there.
    expect(depthResolution(50, 0.1, 100, 'd32f')).toBeCloseTo(
      depthResolution(50, 0.1, 100, 'd24'),
      12,
    );
    // Reversed, the stored value is near 0 far away, where float32 is dense.
    expect(depthResolution(50, 0.1, 100, 'd32f', true)).toBeLessThan(
      depthResolution(50, 0.1, 100, 'd24') / 100,
    );
  });
});

describe('small geometry and sizes for the buffers pages', () => {
  it('a disc: counter-clockwise from +z, on its radius, at least 3 segments', () => {
    const d = createDisc(0.5, 8);
    expect(d.indices.length).toBe(24);
    const p = d.positions;
    for (let t = 0; t < d.indices.length; t += 3) {
      const [a, b, c] = [d.indices[t], d.indices[t + 1], d.indices[t + 2]];
      const cross =
        (p[b * 3] - p[a * 3]) * (p[c * 3 + 1] - p[a * 3 + 1]) -
        (p[b * 3 + 1] - p[a * 3 + 1]) * (p[c * 3] - p[a * 3]);
      expect(cross).toBeGreaterThan(0);
    }
    expect(Math.hypot(p[3], p[4])).toBeCloseTo(0.5, 6);
    expect(createDisc(1, 1).indices.length).toBe(9);
  });

  it('a target takes its colour and depth bytes', () => {
    expect(targetBytes(10, 10)).toBe(800);
    expect(targetBytes(10, 10, { float: true })).toBe(2000);
    expect(targetBytes(10, 10, { color: 'rgba16f', depth: 'd16' })).toBe(1000);
    expect(targetBytes(10, 10, { depth: 'none' })).toBe(400);
  });
});
