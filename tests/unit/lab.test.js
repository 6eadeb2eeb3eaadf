import { describe, it, expect } from 'vitest';
import { imageError, labMesh, LAB_SHADINGS } from '../../src/pages/lab.js';
import { angularError } from '../../src/geometry/normals.js';
import { BACKGROUND } from '../../src/app/scene/scene.js';

const BG = BACKGROUND.slice(0, 3).map((c) => Math.round(c * 255));

/** A 3-pixel image: background, an edge pixel, an interior pixel. */
function images() {
  const px = new Uint8Array([...BG, 255, 100, 50, 0, 255, 200, 100, 50, 255]);
  const ref = new Float64Array([...BG, 100, 50, 0, 200, 100, 50]);
  const cover = new Float64Array([0, 0.5, 1]);
  return { px, ref, cover };
}

describe("the lab's error against the reference", () => {
  it('is zero against itself; background pixels on both sides do not count', () => {
    const { px, ref, cover } = images();
    const e = imageError(px, ref, cover);
    expect(e).toEqual({
      rmse: 0,
      max: 0,
      psnr: Infinity,
      over: 0,
      interiorMax: 0,
      interiorOver: 0,
    });
  });

  it('separates the interior from the edge, and reports RMSE, max, PSNR and the share over 1/255', () => {
    const { px, ref, cover } = images();
    px[4] += 9; // the edge pixel, red + 9
    px[8] += 3; // the interior pixel, red + 3
    const e = imageError(px, ref, cover);
    expect(e.max).toBe(9);
    expect(e.interiorMax).toBe(3);
    expect(e.over).toBe(1);
    expect(e.interiorOver).toBe(1);
    expect(e.rmse).toBeCloseTo(Math.sqrt((81 + 9) / 6), 12);
    expect(e.psnr).toBeCloseTo(20 * Math.log10(255 / e.rmse), 12);
  });
});

describe('the extremes the lab page lists', () => {
  it('each names a test that exists, in the file it names', async () => {
    const { readFileSync } = await import('node:fs');
    const { EXTREMES } = await import('../../src/pages/lab-extremes.js');
    expect(EXTREMES.length).toBeGreaterThanOrEqual(15);
    for (const e of EXTREMES) {
      const text = readFileSync(new URL(`../../${e.file}`, import.meta.url), 'utf8');
      expect(text.includes(e.test), `${e.file}: ${e.test}`).toBe(true);
      expect(e.family.pt && e.family.en && e.holds.pt && e.holds.en).toBeTruthy();
    }
  });
});

describe('the knobs the lab page lists, each on its own page', () => {
  it('names ready pages, whose modules give knobRows() and measure the default setting', async () => {
    const { readFileSync } = await import('node:fs');
    const { KNOBS } = await import('../../src/pages/lab-knobs.js');
    const { findPage } = await import('../../src/course.js');
    expect(KNOBS.map((k) => k.id)).toEqual([
      'texture-filter',
      'bump-step',
      'buffer-precision',
      'depth-format',
    ]);
    for (const k of KNOBS) {
      expect(findPage(k.page)?.load, k.page).toBeTypeOf('function');
      const text = readFileSync(new URL(`../../src/pages/${k.page}.js`, import.meta.url), 'utf8');
      expect(text.includes('knobRows'), `${k.page} has the hook`).toBe(true);
      for (const m of [k.knob, k.scene, k.bytes, k.error]) expect(m.pt && m.en).toBeTruthy();
    }
  });
});

describe("the lab's normal method knob", () => {
  it('on the UV sphere, angle weighting lands nearest n = p and area weighting farthest', () => {
    expect(LAB_SHADINGS).toEqual(
      expect.arrayContaining(['phong-averaged', 'phong-area', 'phong-angle']),
    );
    for (const level of [8, 16, 32]) {
      /** Mean angle to the analytic normal (the unit position), in degrees. */
      const err = (/** @type {string} */ s) => {
        const m = labMesh(s, level);
        const n = /** @type {Float32Array} */ (m.normals);
        expect(n.every(Number.isFinite)).toBe(true);
        return angularError(n, m.positions).mean;
      };
      const [avg, area, angle] = ['phong-averaged', 'phong-area', 'phong-angle'].map(err);
      expect(angle, `level ${level}`).toBeLessThan(avg);
      expect(avg, `level ${level}`).toBeLessThan(area);
      // n = p itself: no error to speak of.
      expect(err('phong')).toBeLessThan(1e-4);
    }
  });
});
