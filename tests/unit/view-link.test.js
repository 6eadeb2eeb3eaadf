import { describe, it, expect } from 'vitest';
import { encodeView, decodeView, MAX_VIEW_CHARS } from '../../src/app/host/viewLink.js';
import { packJson } from '../../src/app/editor/edits.js';

const view = {
  camera: { yaw: 1.25, pitch: -0.3, distance: 6.5 },
  panel: [
    { property: 'material', value: 'chrome' },
    { property: 'shininess', value: 250 },
    { property: 'enabled', value: false },
    { property: 'diffuse', value: '#e5e5d8' },
  ],
};

describe('view links', () => {
  it('round-trip the camera and the panel, beside other fragment parameters', () => {
    const got = decodeView(`#shaders=xyz&${encodeView(view)}`);
    expect(got).toEqual({ present: true, ok: true, view });
  });

  it('are absent when the hash has none', () => {
    expect(decodeView('#shaders=abc')).toEqual({ present: false });
    expect(decodeView('')).toEqual({ present: false });
  });

  it('refuse damaged, oversized and foreign content with a message', () => {
    const refused = (/** @type {string} */ hash) => {
      const r = decodeView(hash);
      return r.present && r.ok === false && r.message.en.length > 10 && r.message.pt.length > 10;
    };
    expect(refused('#view=@@@')).toBe(true);
    expect(refused(`#view=${'A'.repeat(MAX_VIEW_CHARS + 1)}`)).toBe(true);
    for (const foreign of [
      { v: 2, c: [0, 0, 4], p: [] },
      { v: 1, c: [0, 0], p: [] },
      { v: 1, c: [0, NaN, 4], p: [] },
      { v: 1, c: [0, 0, 4], p: [['x', { nested: 1 }]] },
      { v: 1, c: [0, 0, 4], p: [[1, 2]] },
      { v: 1, c: [0, 0, 4], p: 'x' },
      [1, 2, 3],
      null,
    ])
      expect(refused(`#view=${packJson(foreign)}`)).toBe(true);
  });
});
