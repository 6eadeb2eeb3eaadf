import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { alignLines, splitLines } from '../../src/app/editor/lineDiff.js';

const read = (/** @type {string} */ f) =>
  readFileSync(new URL(`../../shaders/${f}`, import.meta.url), 'utf8');
const PAIRS = ['gouraud.vert', 'gouraud.frag', 'phong.vert', 'phong.frag'];

describe('printed and corrected listings, line against line', () => {
  it('keeps every line of each side once, in order, and pairs a changed line with its fix', () => {
    const rows = alignLines(['a', 'b', 'c', 'd'], ['a', 'B', 'c', 'x', 'd', 'e']);
    expect(rows).toEqual([
      { left: 0, right: 0, changed: false },
      { left: 1, right: 1, changed: true },
      { left: 2, right: 2, changed: false },
      { left: null, right: 3, changed: true },
      { left: 3, right: 4, changed: false },
      { left: null, right: 5, changed: true },
    ]);
    // Indentation alone is not a change.
    expect(alignLines(['  a'], ['a'])).toEqual([{ left: 0, right: 0, changed: false }]);
  });

  for (const name of PAIRS) {
    it(`lecture/${name}: the correction reads like the slide, its slips fixed`, () => {
      const a = splitLines(read(`lecture/printed-${name}`));
      const b = splitLines(read(`lecture/corrected-${name}`));
      const rows = alignLines(a, b);
      expect(rows.filter((r) => r.left !== null).map((r) => r.left)).toEqual(a.map((_, i) => i));
      expect(rows.filter((r) => r.right !== null).map((r) => r.right)).toEqual(b.map((_, i) => i));
      // Most of the slide's lines are kept as printed.
      const kept = rows.filter((r) => !r.changed).length;
      expect(kept / b.length).toBeGreaterThan(0.55);
      const fixed = b.join('\n');
      expect(fixed).not.toMatch(/\bVec4\b|AmbientProduct|DiffuseProduct|Shininess|mediump/);
      expect(fixed).not.toMatch(/pos - light|normalize\( pos \)|modelViewMatrix \* vPosition\.xyz/);
      expect(fixed).not.toMatch(/modelViewMatrix \*\s*vNormal/);
      expect(fixed).not.toMatch(/^\};/m);
    });
  }

  it("marks exactly the printed per-vertex shader's slips as changed", () => {
    const a = splitLines(read('lecture/printed-gouraud.vert'));
    const b = splitLines(read('lecture/corrected-gouraud.vert'));
    const changedLeft = alignLines(a, b)
      .filter((r) => r.changed && r.left !== null)
      .map((r) => a[/** @type {number} */ (r.left)].trim());
    for (const slip of [
      'attribute vec4 vNormal;',
      'vec3 pos = modelViewMatrix * vPosition.xyz;',
      'vec3 L = normalize( pos - light );',
      'vec3 E = normalize( pos );',
      'vec4 ambient = AmbientProduct;',
      'Vec4 diffuse = Kd * DiffuseProduct;',
      'float Ks = pow( max(dot(N, H), 0.0), Shininess );',
      'Vec4 specular = Ks * SpecularProduct;',
    ])
      expect(changedLeft).toContain(slip);
    expect(changedLeft).not.toContain('vec3 H = normalize( L + E );');
    expect(changedLeft).not.toContain('fColor = ambient + diffuse + specular;');
  });
});
