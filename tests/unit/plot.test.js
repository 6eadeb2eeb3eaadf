import { describe, it, expect } from 'vitest';
import { axisNumber, legendNumber, legendValues } from '../../src/app/measure/plot.js';
import { numbers } from '../../src/app/ui/i18n.js';

describe('chart legends (app/plot.js)', () => {
  const ctx = (/** @type {'pt'|'en'} */ l) => ({
    t: (/** @type {{ pt: string, en: string }} */ m) => m[l],
  });

  it('are blank off the plot, and write a value in the page language on it', () => {
    const [x, y, own] = legendValues(ctx('pt'), [
      { label: 'x' },
      { label: 'y' },
      { label: 'z', value: () => 'own' },
    ]);
    const v = /** @type {(u: unknown, v: number|null) => string} */ (y.value);
    expect(v(null, null)).toBe('');
    expect(v(null, NaN)).toBe('');
    expect(v(null, 0.25)).toBe('0,25');
    expect(v(null, 1234.5)).toBe('1.235');
    expect(v(null, 65536)).toBe('65.536');
    expect(/** @type {any} */ (x).value(null, 3)).toBe('3');
    expect(own.value()).toBe('own');
    expect(
      /** @type {any} */ (legendValues(ctx('en'), [{ label: 'y' }])[0]).value(null, 0.25),
    ).toBe('0.25');
  });

  it('writes small numbers with an exponent, whole numbers in full, 4 significant digits otherwise', () => {
    expect(legendNumber(0)).toBe('0');
    expect(legendNumber(1.5e-7)).toBe('1.50e-7');
    expect(numbers(legendNumber(1.5e-7)).pt).toBe('1,50e-7');
    expect(legendNumber(-0.0123456)).toBe('-0.01235');
    expect(legendNumber(65536)).toBe('65,536');
    expect(legendNumber(123456.7)).toBe('123,500');
  });
});

describe('chart axes (app/plot.js)', () => {
  it('write tick values in the page language, small ones with an exponent', () => {
    expect(axisNumber(1000)).toBe('1,000');
    expect(numbers(axisNumber(1000)).pt).toBe('1.000');
    expect(axisNumber(0.25)).toBe('0.25');
    expect(numbers(axisNumber(0.25)).pt).toBe('0,25');
    expect(axisNumber(0.1)).toBe('0.1');
    expect(axisNumber(1e-7)).toBe('1e-7');
    expect(axisNumber(2.5e-5)).toBe('2.5e-5');
    expect(axisNumber(0)).toBe('0');
    expect(axisNumber(-0.5)).toBe('-0.5');
  });
});
