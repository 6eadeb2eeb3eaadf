/**
 * The knobs measured on their own scenes (src/pages/lab-knobs.js): each page's knobRows() gives
 * every setting's cost (frame time from the one harness, median and spread, or none where the
 * knob is not timed; GPU bytes) and its error, the page's default among them, and the errors in
 * the order the theory gives, by margins measured on both renderers.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { KNOBS } from '../../src/pages/lab-knobs.js';

/**
 * The knob's rows by setting, and whether this browser has EXT_clip_control (asked of a context
 * of the test's own, not of the page: reversed Z needs it).
 * @param {string} id
 * @returns {Promise<{ by: Record<string, import('../../src/pages/lab-knobs.js').KnobRow>,
 *   clipControl: boolean }>}
 */
async function knobRows(id) {
  const knob = /** @type {import('../../src/pages/lab-knobs.js').Knob} */ (
    KNOBS.find((k) => k.id === id)
  );
  const { page, errors } = await openPage(`page.html?p=${knob.page}&capture&scale=0.25`);
  try {
    /** @type {import('../../src/pages/lab-knobs.js').KnobRow[]} */
    const rows = await page.evaluate(async () => {
      await window.__lab.view.settled;
      return window.__lab.view.knobRows();
    });
    expect(rows.length, id).toBeGreaterThan(1);
    const by = Object.fromEntries(rows.map((r) => [r.setting, r]));
    expect(Object.keys(by), `${id}: the page's default is measured`).toContain(knob.default);
    for (const r of rows) {
      expect(Number.isFinite(r.error) && r.error >= 0, `${id} ${r.setting} error`).toBe(true);
      expect(Number.isInteger(r.bytes) && r.bytes > 0, `${id} ${r.setting} bytes`).toBe(true);
      if (r.ms !== null) {
        expect(r.ms, `${id} ${r.setting} ms`).toBeGreaterThan(0);
        expect(r.iqr, `${id} ${r.setting} iqr`).toBeGreaterThanOrEqual(0);
      }
      expect(r.label.pt && r.label.en, `${id} ${r.setting} label`).toBeTruthy();
    }
    const clipControl = await page.evaluate(
      () =>
        !!document.createElement('canvas').getContext('webgl2')?.getExtension('EXT_clip_control'),
    );
    expect(errors).toEqual([]);
    return { by, clipControl };
  } finally {
    await page.close();
  }
}

describe.concurrent('the knobs on their own scenes', () => {
  /**
   * The depth format's page, opened once for its two tests.
   * @type {ReturnType<typeof knobRows>|undefined}
   */
  let depth;
  const depthFormat = () => (depth ??= knobRows('depth-format'));

  it('texture filter: mipmaps cut the error for a third more bytes, anisotropy cuts it more', async () => {
    const { by } = await knobRows('texture-filter');
    expect(by.trilinear.error).toBeLessThan(by.bilinear.error / 2);
    // A 256² RGBA8 texture, and with its full chain down to 1 × 1: 4 · (4⁹ − 1) / 3 bytes.
    expect(by.bilinear.bytes).toBe(256 * 256 * 4);
    expect(by.trilinear.bytes).toBe((4 * (4 ** 9 - 1)) / 3);
    expect(by.aniso2.error).toBeLessThan(by.trilinear.error);
    for (const r of Object.values(by)) expect(r.ms).not.toBeNull();
  });

  it('bump step: too small meets the texels, too large smooths the dimples; the default is near the best', async () => {
    const { by } = await knobRows('bump-step');
    const steps = Object.values(by).filter((r) => r.setting.startsWith('tangent '));
    expect(steps.length).toBeGreaterThanOrEqual(5);
    const best = Math.min(...steps.map((r) => r.error));
    expect(by['tangent 0.25'].error).toBeGreaterThan(2 * best);
    expect(by['tangent 8'].error).toBeGreaterThan(10 * best);
    expect(by['tangent 1'].error).toBeLessThan(1.5 * best);
    // Way (2) has no step: one row, coarser than the tangent frame at its default.
    expect(by.screen.error).toBeGreaterThan(by['tangent 1'].error);
  });

  it('buffer precision: float cuts the 8-bit error a hundredfold for twice or four times the bytes', async () => {
    const { by } = await knobRows('buffer-precision');
    expect(by.rgba16f.error).toBeLessThan(by.rgba8.error / 100);
    expect(by.rgba32f.error).toBeLessThan(by.rgba16f.error);
    expect(by.rgba16f.bytes).toBe(2 * by.rgba8.bytes);
    expect(by.rgba32f.bytes).toBe(4 * by.rgba8.bytes);
  });

  it('depth format: 16 bits resolve a hundred times less than 24', async () => {
    const { by, clipControl } = await depthFormat();
    expect(by['16'].error).toBeGreaterThan(100 * by['24'].error);
    expect(by['16'].bytes).toBe(2);
    for (const r of Object.values(by)) expect(r.ms).toBeNull();
    // No row for a format this browser cannot run.
    if (!clipControl) expect(Object.keys(by)).not.toContain('32F reversed');
  });

  it('depth format: reversed float beats both (needs EXT_clip_control)', async (ctx) => {
    const { by, clipControl } = await depthFormat();
    if (!clipControl) ctx.skip('no EXT_clip_control in this browser: reversed Z cannot run here');
    expect(Object.keys(by), 'with EXT_clip_control the page measures reversed Z').toContain(
      '32F reversed',
    );
    expect(by['32F reversed'].error).toBeLessThan(by['24'].error / 10);
    expect(by['32F reversed'].error).toBeLessThan(by['16'].error / 10);
  });
});
