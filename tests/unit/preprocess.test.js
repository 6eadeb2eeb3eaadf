import { describe, it, expect } from 'vitest';
import { assembleShader, parseCompileLog, formatDiagnostic } from '../../src/gl/preprocess.js';

describe('assembleShader', () => {
  const chunks = { light: 'float a;\nfloat b;', nested: '#include <light>\nfloat c;' };

  it('prepends sorted defines and maps every line back to its file and line', () => {
    const r = assembleShader('x.frag', 'void main() {\n#include <nested>\n}', {
      defines: { NUM_LIGHTS: 2, A_FEATURE: true, OFF: false },
      chunks,
    });
    const lines = r.code.split('\n');
    expect(lines.slice(0, 2)).toEqual(['#define A_FEATURE', '#define NUM_LIGHTS 2']);
    expect(lines).toContain('float b;');
    expect(r.origins[lines.indexOf('float b;')]).toEqual({ file: 'light', line: 2 });
    expect(r.origins[lines.indexOf('float c;')]).toEqual({ file: 'nested', line: 2 });
    expect(r.origins[lines.indexOf('}')]).toEqual({ file: 'x.frag', line: 3 });
    expect(r.origins).toHaveLength(lines.length);
    expect(r.key).toBe('x.frag|#define A_FEATURE;#define NUM_LIGHTS 2');
  });

  it('keeps #version first', () => {
    const r = assembleShader('v', '#version 300 es\nvoid main(){}', { defines: { X: 1 } });
    expect(r.code.split('\n')).toEqual(['#version 300 es', '#define X 1', 'void main(){}']);
    expect(r.origins[2]).toEqual({ file: 'v', line: 2 });
  });

  it('an unknown include throws with the place', () => {
    expect(() => assembleShader('a.vert', '\n#include <nope>', {})).toThrow(
      /a.vert:2: unknown include <nope>/,
    );
  });

  it('an include cycle throws', () => {
    expect(() =>
      assembleShader('a', '#include <p>', { chunks: { p: '#include <q>', q: '#include <p>' } }),
    ).toThrow(/cycle/);
  });
});

describe('parseCompileLog', () => {
  it('maps ANGLE messages to the line the user sees', () => {
    const r = assembleShader('s.frag', 'precision highp float;\nvoid main() {\n  Vec4 x;\n}', {
      defines: { A: 1, B: 2 },
    });
    const log =
      "ERROR: 0:5: 'Vec4' : syntax error\nERROR: 1 compilation errors.  No code generated.\n\0";
    const d = parseCompileLog(log, r.origins, 's.frag');
    expect(d).toEqual([
      { file: 's.frag', line: 3, severity: 'error', message: "'Vec4' : syntax error" },
    ]);
    expect(formatDiagnostic(d[0])).toBe("s.frag:3: error: 'Vec4' : syntax error");
  });

  it('keeps warnings and an unparseable log', () => {
    expect(parseCompileLog("WARNING: 0:1: 'x' : something", [], 'f')[0].severity).toBe('warning');
    expect(parseCompileLog('driver exploded', [], 'f')).toEqual([
      { file: 'f', line: 0, severity: 'error', message: 'driver exploded' },
    ]);
    expect(parseCompileLog('', [], 'f')).toEqual([]);
  });
});
