/** Each page's default against the lab's rule: the data and the one pure measure (app/defaults.js). */
import { describe, it, expect } from 'vitest';
import {
  DEFAULT_CLAIMS,
  LADDER,
  WITHIN_SHARE,
  defaultNote,
  interiorError,
  stepBelow,
} from '../../src/app/measure/defaults.js';
import { BACKGROUND } from '../../src/gl/renderer.js';
import { readyPages } from '../../src/course.js';

const BG = BACKGROUND.map((c) => Math.round(c * 255));

/** A w × h RGBA image: background, with a filled rectangle of `rgb` inside [x0, x1) × [y0, y1). */
function image(w, h, [x0, y0, x1, y1], rgb) {
  const px = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const c = x >= x0 && x < x1 && y >= y0 && y < y1 ? rgb : BG;
      px.set([c[0], c[1], c[2], 255], (y * w + x) * 4);
    }
  return px;
}

describe('interiorError', () => {
  it('counts pixels more than one level off, only away from the background', () => {
    const ref = image(10, 10, [2, 2, 8, 8], [100, 100, 100]);
    expect(interiorError(ref, ref, 10, 10)).toEqual({ interior: 16, over: 0, share: 0, max: 0 });
    // One level off everywhere is within 1/255; two levels is over.
    expect(interiorError(image(10, 10, [2, 2, 8, 8], [101, 99, 100]), ref, 10, 10).over).toBe(0);
    const two = interiorError(image(10, 10, [2, 2, 8, 8], [100, 102, 100]), ref, 10, 10);
    expect([two.over, two.share, two.max]).toEqual([16, 1, 2]);
    // A silhouette that moves by a pixel leaves the pixels beside either one out of the count.
    const moved = interiorError(image(10, 10, [3, 2, 8, 8], [100, 100, 100]), ref, 10, 10);
    expect([moved.interior, moved.over]).toEqual([12, 0]);
  });

  it('one pixel off in the interior is its share; no interior is no error; sizes are checked', () => {
    const ref = image(12, 12, [0, 0, 12, 12], [50, 60, 70]);
    const img = ref.slice();
    img[(5 * 12 + 5) * 4 + 2] = 255;
    const e = interiorError(img, ref, 12, 12);
    expect([e.interior, e.over, e.max]).toEqual([100, 1, 185]);
    expect(e.share).toBeCloseTo(0.01, 12);
    const empty = image(8, 8, [0, 0, 0, 0], BG);
    expect(interiorError(empty, empty, 8, 8).share).toBe(0);
    expect(() => interiorError(empty, ref, 8, 8)).toThrow(/not 8 × 8 RGBA/);
  });

  it('a wider margin keeps farther from the outline (the patch normals test and bench use 2)', () => {
    // A 6 × 6 square at 2..7 of 10 × 10: 4 × 4 pixels 1 from the background, 2 × 2 at 2.
    const ref = image(10, 10, [2, 2, 8, 8], [100, 100, 100]);
    const img = ref.slice();
    img[(3 * 10 + 3) * 4] = 110; // 1 from the background: counted with margin 1 only
    img[(4 * 10 + 4) * 4] = 103; // 2 from it: counted with both
    expect(interiorError(img, ref, 10, 10)).toEqual({
      interior: 16,
      over: 2,
      share: 2 / 16,
      max: 10,
    });
    expect(interiorError(img, ref, 10, 10, { margin: 2 })).toEqual({
      interior: 4,
      over: 1,
      share: 1 / 4,
      max: 3,
    });
  });
});

describe('the claims', () => {
  it('name built pages, stay on the ladder, and say why wherever the default is not the cheapest', () => {
    const ids = readyPages().map((p) => p.id);
    for (const c of DEFAULT_CLAIMS) {
      expect(ids).toContain(c.page);
      expect(LADDER).toContain(c.finest);
      if (c.within) expect(LADDER).toContain(c.within);
      if (c.within !== c.value)
        expect([c.page, c.why?.pt.length, c.why?.en.length]).toEqual([
          c.page,
          expect.any(Number),
          expect.any(Number),
        ]);
      const note = defaultNote(c);
      for (const l of /** @type {const} */ (['pt', 'en'])) {
        expect(note[l]).toContain(String(c.value));
        expect(note[l]).not.toMatch(/undefined|null|NaN/);
      }
    }
    expect(WITHIN_SHARE).toBe(0.01);
  });

  it('stepBelow walks the ladder down', () => {
    expect([stepBelow(48), stepBelow(64), stepBelow(50), stepBelow(4), stepBelow(2)]).toEqual([
      32, 48, 48, 4, 2,
    ]);
  });
});
