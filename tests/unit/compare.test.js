/**
 * The compare page's pure parts: the colour scale of |Gouraud − Phong| (the legend's ramp is the
 * shader's, stop for stop, and its levels follow the difference scale) and the table's cost text.
 */
import { readFileSync } from 'node:fs';
import { describe, it, expect } from 'vitest';
import { DIFFERENCE_RAMP, rampLevels, costText } from '../../src/pages/compare.js';
import { costAbove } from '../../src/app/measure/stats.js';

const NBSP = '\u00a0';

describe("the |Gouraud − Phong| view's colour scale", () => {
  it("is difference.frag's ramp, stop for stop", () => {
    const frag = readFileSync(new URL('../../shaders/difference.frag', import.meta.url), 'utf8');
    const colour = (/** @type {string} */ name) => {
      const m = new RegExp(`vec3 ${name} = vec3\\(([^)]*)\\)`).exec(frag);
      return m ? m[1].split(',').map(Number) : null;
    };
    // Its stops: black, then the three named colours, at the thresholds the ramp tests.
    const stops = [...frag.matchAll(/if \(t < ([\d.]+)\)/g)].map((m) => Number(m[1]));
    expect(stops).toEqual([0.33, 0.66]);
    expect(frag).toMatch(/mix\(vec3\(0\.0\), purple, t \/ 0\.33\)/);
    expect(frag).toMatch(/mix\(purple, orange, \(t - 0\.33\) \/ 0\.33\)/);
    expect(frag).toMatch(/mix\(orange, yellow, \(t - 0\.66\) \/ 0\.34\)/);
    expect(DIFFERENCE_RAMP.map((s) => s.t)).toEqual([0, ...stops, 1]);
    expect(DIFFERENCE_RAMP.map((s) => [...s.rgb])).toEqual([
      [0, 0, 0],
      colour('purple'),
      colour('orange'),
      colour('yellow'),
    ]);
  });

  it('names each stop in 8-bit levels for the difference scale, the last as a floor', () => {
    // d × scale = t, d the RMS difference in 0..1: a stop is 255 t / scale levels.
    expect(rampLevels(4)).toEqual(['0', '21', '42', `≥${NBSP}64`]);
    expect(rampLevels(1)).toEqual(['0', '84', '168', `≥${NBSP}255`]);
    // Below ten levels, one decimal.
    expect(rampLevels(20)).toEqual(['0', '4.2', '8.4', `≥${NBSP}13`]);
  });
});

describe("the compare table's cost above the unlit floor", () => {
  it('is a signed number with its spread in the heading’s unit, or the noise it is not above', () => {
    const base = [1, 2, 3, 4, 5, 6];
    const c = costAbove(
      base.map((v) => v + 0.5),
      base,
      0.1,
    );
    expect(costText(c, 2)).toEqual({
      en: `+0.50${NBSP}± 0.00`,
      pt: `+0,50${NBSP}± 0,00`,
    });
    const noisy = costAbove([3, 1, 9, 2], [5, 4, 3, 6], 0.1);
    expect(noisy.belowNoise).toBe(true);
    const n = noisy.noise.toFixed(3);
    expect(costText(noisy, 3)).toEqual({
      en: `<${NBSP}${n} (noise)`,
      pt: `<${NBSP}${n.replace('.', ',')} (ruído)`,
    });
    expect(costText(costAbove([], [], 0.1), 2)).toEqual({ pt: '—', en: '—' });
  });
});
