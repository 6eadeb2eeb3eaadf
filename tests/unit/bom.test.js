/**
 * A byte-order mark (U+FEFF, as editors on Windows save UTF-8) is not part of a shader: the texts
 * a share link carries and the edits the browser kept lose it on the way in.
 */
import { describe, it, expect } from 'vitest';
import {
  encodeShareLink,
  decodeShareLink,
  storedEdits,
  stripBom,
} from '../../src/app/editor/edits.js';

const BOM = '\uFEFF';
const TEXT = 'void main() { gl_FragColor = vec4(1.0); }\n';
const known = (/** @type {string} */ f) => f === 'phong.frag';

describe('byte-order marks', () => {
  it('stripBom drops leading marks only, and returns other text as it is', () => {
    expect(stripBom(BOM + TEXT)).toBe(TEXT);
    expect(stripBom(BOM + BOM + TEXT)).toBe(TEXT);
    expect(stripBom(TEXT)).toBe(TEXT);
    expect(stripBom('')).toBe('');
    // Inside the text a U+FEFF is the student's (the compiler will say where).
    expect(stripBom(`a${BOM}b`)).toBe(`a${BOM}b`);
  });

  it("are dropped from a share link's texts", () => {
    const link = encodeShareLink({ 'phong.frag': BOM + TEXT });
    expect(decodeShareLink(`#${link}`, known)).toEqual({
      present: true,
      ok: true,
      edits: { 'phong.frag': TEXT },
    });
  });

  it('are dropped from stored edits', () => {
    const m = new Map([['shading-lab:edit:blinn-phong:phong.frag', BOM + TEXT]]);
    const store = /** @type {Storage} */ ({
      get length() {
        return m.size;
      },
      key: (i) => [...m.keys()][i] ?? null,
      getItem: (k) => m.get(k) ?? null,
    });
    expect(storedEdits(store, 'blinn-phong')).toEqual({ 'phong.frag': TEXT });
  });
});
