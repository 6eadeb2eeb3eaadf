import { describe, it, expect } from 'vitest';
import { guardLoops, LOOP_CAP, COUNTER, loopBoundWarnings } from '../../src/gl/loopGuard.js';

const GUARD = `if (++${COUNTER} > ${LOOP_CAP}) break;`;
const lines = (/** @type {string} */ s) => s.split('\n');

describe('loop guard', () => {
  it('guards for, while and do-while loops, braced or not, nested, on their own lines', () => {
    const src = [
      '#version 300 es',
      'precision highp float;',
      'out vec4 color; // output',
      'uniform float u;',
      'void main() {',
      '  for (int i = 0; i < 100000000; i++) color += vec4(1.0); // one',
      '  while (true) { if (u > 1.0) break; }',
      '  do { color.r += 1.0; } while (color.r < u);',
      '  for (int j = 0; j < 3; j++)',
      '    for (int k = 0; k < 3; k++)',
      '      color.g += 1.0;',
      '}',
    ].join('\n');
    const g = guardLoops(src);
    expect(g.parsed).toBe(true);
    expect(g.loops).toBe(5);
    const out = lines(g.code);
    // Not one line added or removed: compiler messages keep the student's line numbers.
    expect(out.length).toBe(lines(src).length);
    expect(out[0]).toBe('#version 300 es');
    expect(out[1]).toBe(`int ${COUNTER} = 0; precision highp float;`);
    expect(out[5]).toBe(
      `  for (int i = 0; i < 100000000; i++) { ${GUARD} color += vec4(1.0); } // one`,
    );
    expect(out[6]).toBe(`  while (true) { ${GUARD}  if (u > 1.0) break; }`);
    expect(out[7]).toBe(`  do { ${GUARD}  color.r += 1.0; } while (color.r < u);`);
    expect(out[8]).toBe('  for (int j = 0; j < 3; j++)');
    expect(out[9]).toBe(`    { ${GUARD} for (int k = 0; k < 3; k++)`);
    expect(out[10]).toBe(`      { ${GUARD} color.g += 1.0; } }`);
    expect(g.output).toBe('color');
  });

  it('keeps preprocessor lines, guards only the lines asked for, declares the counter outside #if', () => {
    const src = [
      '#ifdef GL_ES',
      'precision mediump float;',
      '#endif',
      '#define N 8',
      'uniform float u_time;',
      'float f(float x) { for (int i = 0; i < N; i++) x *= 0.5; return x; }',
      'void main() {',
      '  for (int i = 0; i < 4; i++) { gl_FragColor.r += f(u_time); }',
      '}',
    ].join('\n');
    const g = guardLoops(src, { guardLine: (line) => line === 8 });
    const out = lines(g.code);
    expect(g.loops).toBe(1);
    expect(out.slice(0, 4)).toEqual(lines(src).slice(0, 4));
    expect(out[4]).toBe(`int ${COUNTER} = 0; uniform float u_time;`);
    expect(out[5]).toBe(lines(src)[5]); // not asked for: the app's own line
    expect(out[7]).toContain(`{ ${GUARD}  gl_FragColor.r`);
    expect(g.output).toBe('gl_FragColor');
  });

  it('leaves a source without loops, or one it cannot parse, as it is', () => {
    const none = 'void main() { gl_FragColor = vec4(1.0); }';
    expect(guardLoops(none)).toMatchObject({ code: none, loops: 0, parsed: true });
    const broken = 'void main() { for (int i = 0; i < 3; i++ { }';
    expect(guardLoops(broken)).toMatchObject({ code: broken, loops: 0, parsed: false });
  });

  it('the probe variant renames main and appends one that writes whether the cap was hit', () => {
    const src =
      'precision highp float;\nvoid main() {\n  for (int i = 0; i < 9; i++) { gl_FragColor.r += 0.1; }\n}';
    const p = guardLoops(src, { probe: true, stage: 'fragment' });
    expect(lines(p.code)[1]).toBe('void _lab_main() {');
    expect(p.code).toContain(
      `void main() { _lab_main(); gl_FragColor = vec4((${COUNTER} > ${LOOP_CAP}`,
    );
    const v = guardLoops('void main() { gl_Position = vec4(0.0); }', {
      probe: true,
      stage: 'vertex',
    });
    expect(v.code).toContain('varying highp float _lab_vcap;');
    expect(v.code).toContain('_lab_vcap = (');
  });
});

describe('loop bounds a mediump index cannot reach', () => {
  it('warns on a fragment shader int index with a literal bound past ±1023, at its line', () => {
    const text =
      'void main() {\n  float a = 0.0;\n  for (int i = 0; i < 100000000; i++) a += 1.0;\n}\n';
    const w = loopBoundWarnings('playground/book.frag', text);
    expect(w).toHaveLength(1);
    expect(w[0]).toMatchObject({ file: 'playground/book.frag', line: 3, severity: 'warning' });
    expect(w[0].message).toMatch(/mediump int.*highp int i/);
  });

  it('says nothing for a highp index, a highp default, a small bound, or a vertex shader', () => {
    const loop = (/** @type {string} */ decl, /** @type {number} */ n) =>
      `void main() { for (${decl} i = 0; i < ${n}; i++) {} }`;
    expect(loopBoundWarnings('a.frag', loop('highp int', 1e8))).toEqual([]);
    expect(loopBoundWarnings('a.frag', `precision highp int;\n${loop('int', 1e8)}`)).toEqual([]);
    expect(loopBoundWarnings('a.frag', loop('int', 1000))).toEqual([]);
    expect(loopBoundWarnings('a.vert', loop('int', 1e8))).toEqual([]);
    expect(loopBoundWarnings('a.frag', loop('mediump int', 50000))).toHaveLength(1);
  });
});
