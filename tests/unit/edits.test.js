import { describe, it, expect } from 'vitest';
import {
  encodeShareLink,
  decodeShareLink,
  storedEdits,
  storeEdit,
  MAX_LINK_CHARS,
} from '../../src/app/editor/edits.js';

const known = (/** @type {string} */ f) => ['phong.frag', 'phong.vert'].includes(f);

/** A Storage-like object over a Map. */
function memoryStorage() {
  const m = new Map();
  return /** @type {Storage} */ ({
    get length() {
      return m.size;
    },
    key: (i) => [...m.keys()][i] ?? null,
    getItem: (k) => (m.has(k) ? m.get(k) : null),
    setItem: (k, v) => void m.set(k, String(v)),
    removeItem: (k) => void m.delete(k),
    clear: () => m.clear(),
  });
}

describe('share links', () => {
  it('round-trips edited sources, compressed', () => {
    const edits = { 'phong.frag': 'void main() { gl_FragColor = vec4(1.0); }\n'.repeat(40) };
    const link = encodeShareLink(edits);
    expect(link.startsWith('shaders=')).toBe(true);
    expect(link.length).toBeLessThan(JSON.stringify(edits).length / 4);
    expect(decodeShareLink(`#${link}`, known)).toEqual({ present: true, ok: true, edits });
  });

  it('is absent when the hash has no shaders', () => {
    expect(decodeShareLink('#foo=1', known)).toEqual({ present: false });
  });

  it('refuses damaged, oversized, foreign and non-string content with a message', () => {
    for (const hash of [
      '#shaders=@@@',
      '#shaders=AAAA',
      `#shaders=${'A'.repeat(MAX_LINK_CHARS + 1)}`,
    ]) {
      const r = decodeShareLink(hash, known);
      expect(r.present && r.ok === false && r.message.en.length > 10).toBe(true);
    }
    const foreign = encodeShareLink({ '../../etc/passwd': 'x' });
    const r = decodeShareLink(foreign, known);
    expect(r.present && r.ok === false && /unknown shader/.test(r.message.en)).toBe(true);
    const nonString = decodeShareLink(
      encodeShareLink(/** @type {any} */ ({ 'phong.frag': 5 })),
      known,
    );
    expect(nonString.present && !nonString.ok).toBe(true);
  });
});

describe('stored edits', () => {
  it('are kept per page and file, and removed on reset', () => {
    const s = memoryStorage();
    storeEdit(s, 'blinn-phong', 'phong.frag', 'A');
    storeEdit(s, 'blinn-phong', 'phong.vert', 'B');
    storeEdit(s, 'teapot', 'phong.frag', 'C');
    expect(storedEdits(s, 'blinn-phong')).toEqual({ 'phong.frag': 'A', 'phong.vert': 'B' });
    storeEdit(s, 'blinn-phong', 'phong.frag', null);
    expect(storedEdits(s, 'blinn-phong')).toEqual({ 'phong.vert': 'B' });
    expect(storedEdits(undefined, 'x')).toEqual({});
  });
});
