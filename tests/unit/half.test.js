import { describe, it, expect } from 'vitest';
import { toHalf, HALF_MAX } from '../../src/shading/half.js';

describe('binary16 rounding (emulated mediump)', () => {
  it('keeps 11 significant bits, rounding to nearest with ties to even', () => {
    expect(toHalf(1)).toBe(1);
    expect(toHalf(1 + 2 ** -10)).toBe(1 + 2 ** -10);
    expect(toHalf(1 + 2 ** -11)).toBe(1); // a tie: to the even neighbour
    expect(toHalf(1 + 3 * 2 ** -11)).toBe(1 + 2 * 2 ** -10); // a tie: up to even
    expect(toHalf(1 + 2 ** -12)).toBe(1);
    expect(toHalf(0.1)).toBe(0.0999755859375);
    expect(toHalf(-2049)).toBe(-2048);
    expect(toHalf(2050)).toBe(2050);
    expect(toHalf(0.99999)).toBe(1);
    expect(toHalf(0.9997)).toBe(1 - 2 ** -11 * 1); // the half just below 1: 0.99951171875
  });

  it('subnormals down to 2^-24, zero below half of it; held at ±65504 above; NaN stays NaN', () => {
    expect(toHalf(2 ** -14)).toBe(2 ** -14);
    expect(toHalf(3 * 2 ** -24)).toBe(3 * 2 ** -24);
    expect(toHalf(2 ** -26)).toBe(0);
    expect(toHalf(65504)).toBe(HALF_MAX);
    expect(toHalf(1e6)).toBe(HALF_MAX);
    expect(toHalf(-Infinity)).toBe(-HALF_MAX);
    expect(Number.isNaN(toHalf(NaN))).toBe(true);
    expect(Object.is(toHalf(-0), -0)).toBe(true);
  });

  it('is idempotent and monotonic over a sweep', () => {
    let prev = -Infinity;
    for (let i = 0; i < 20000; i++) {
      const x = (i - 10000) * 0.0137 + Math.sin(i) * 1e-3;
      const h = toHalf(x);
      expect(toHalf(h)).toBe(h);
      if (i) expect(h).toBeGreaterThanOrEqual(prev);
      prev = h;
      expect(Math.abs(h - x)).toBeLessThanOrEqual(Math.abs(x) * 2 ** -11 + 2 ** -25);
    }
  });
});
