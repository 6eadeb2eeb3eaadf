/**
 * Numbers in each language (app/i18n.js numbers): Portuguese swaps the decimal point and the
 * thousands comma, and only between two digits.
 */
import { describe, it, expect } from 'vitest';
import { numbers } from '../../src/app/ui/i18n.js';

describe('numbers in text', () => {
  it('gives Portuguese the decimal comma and the thousands point', () => {
    expect(numbers('0.43 ms ± 0.05')).toEqual({ pt: '0,43 ms ± 0,05', en: '0.43 ms ± 0.05' });
    expect(numbers('1,234,567.5').pt).toBe('1.234.567,5');
    expect(numbers('1.5e-3 (2.25 %)').pt).toBe('1,5e-3 (2,25 %)');
  });
  it('leaves words, lists and signs alone', () => {
    for (const s of ['verts[0]  1, 0, 2', 'RGBA16F', '—', '∞ (lossless)', 'step 1. Then 2', '256²'])
      expect(numbers(s).pt).toBe(s);
  });
});
