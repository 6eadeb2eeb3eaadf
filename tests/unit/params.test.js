import { describe, it, expect } from 'vitest';
import { readParams, optionsIn } from '../../src/app/panel/params.js';

/** @type {import('../../src/app/panel/params.js').Param[]} */
const SPECS = [
  {
    key: 'level',
    type: 'number',
    value: 10,
    min: 1,
    max: 64,
    integer: true,
    label: { pt: 'n', en: 'n' },
  },
  { key: 'e', type: 'number', value: 0.3, min: 0.05, max: 10, label: { pt: 'e', en: 'e' } },
  {
    key: 'shading',
    type: 'choice',
    value: 'phong',
    options: [
      { value: 'phong', label: { pt: 'Phong (por fragmento)', en: 'Phong (per fragment)' } },
      { value: 'gouraud', label: { pt: 'Gouraud (por vértice)', en: 'Gouraud (per vertex)' } },
    ],
    label: { pt: 's', en: 's' },
  },
  {
    key: 'divisions',
    type: 'choice',
    value: 256,
    options: [16, 256].map((n) => ({ value: n, label: { pt: `${n}`, en: `${n}` } })),
    label: { pt: 'd', en: 'd' },
  },
  { key: 'vectors', type: 'boolean', value: false, label: { pt: 'v', en: 'v' } },
  {
    key: 'rig',
    url: 'lights',
    type: 'choice',
    value: 'studio',
    options: [
      { value: 'studio', label: { pt: 'estúdio', en: 'studio' } },
      { value: 'lecture', label: { pt: 'da aula', en: 'lecture' } },
    ],
    label: { pt: 'l', en: 'l' },
  },
  {
    key: 'secret',
    url: false,
    type: 'number',
    value: 1,
    min: 0,
    max: 2,
    label: { pt: 'x', en: 'x' },
  },
  { key: 'go', type: 'action', run: () => {}, label: { pt: 'ir', en: 'go' } },
];

const read = (/** @type {string} */ q) => readParams(SPECS, new URLSearchParams(q));

describe('declared parameters from the URL', () => {
  it('defaults without a query; actions have no value', () => {
    const { values, messages } = read('');
    expect(values).toEqual({
      level: 10,
      e: 0.3,
      shading: 'phong',
      divisions: 256,
      vectors: false,
      rig: 'studio',
      secret: 1,
    });
    expect(messages).toEqual([]);
  });

  it('a number in range is used (integers rounded); out of range is clamped, with a message', () => {
    expect(read('level=20').values.level).toBe(20);
    expect(read('level=20.4').values.level).toBe(20);
    const r = read('level=100&e=-3');
    expect(r.values.level).toBe(64);
    expect(r.values.e).toBe(0.05);
    expect(r.messages.map((m) => m.en)).toEqual([
      'Parameter level=100 is outside [1, 64]; using 64.',
      'Parameter e=-3 is outside [0.05, 10]; using 0.05.',
    ]);
    expect(r.messages[0].pt).toBe('Parâmetro level=100 fora do intervalo [1, 64]; usando 64.');
  });

  it('not a number (or empty, or infinite) takes the default, with a message', () => {
    for (const bad of ['abc', '', 'Infinity', 'NaN']) {
      const r = read(`e=${bad}`);
      expect(r.values.e, bad).toBe(0.3);
      expect(r.messages.length, bad).toBe(1);
    }
  });

  it('choices by value (numbers too), under their URL name; anything else takes the default', () => {
    expect(read('shading=gouraud').values.shading).toBe('gouraud');
    expect(read('divisions=16').values.divisions).toBe(16);
    expect(read('lights=lecture').values.rig).toBe('lecture');
    expect(read('rig=lecture').values.rig).toBe('studio'); // not its URL name
    const r = read('shading=toon');
    expect(r.values.shading).toBe('phong');
    expect(r.messages[0].en).toMatch(
      /shading=toon is not one of the options \(phong, gouraud\); using phong/,
    );
  });

  it('booleans: present, 1 or true on; 0 or false off; else the default with a message', () => {
    expect(read('vectors').values.vectors).toBe(true);
    expect(read('vectors=1').values.vectors).toBe(true);
    expect(read('vectors=0').values.vectors).toBe(false);
    const r = read('vectors=maybe');
    expect(r.values.vectors).toBe(false);
    expect(r.messages[0].en).toMatch(/must be 0 or 1/);
  });

  it('a parameter with url: false is never read from the URL; messages quote at most 20 characters', () => {
    expect(read('secret=2').values.secret).toBe(1);
    const r = read(`e=${'x'.repeat(100)}`);
    expect(r.messages[0].en).toContain(`e=${'x'.repeat(20)} is outside`);
  });

  it('option labels in each language, for the panel', () => {
    const shading = /** @type {any} */ (SPECS[2]).options;
    expect(optionsIn(shading, 'pt')).toEqual({
      'Phong (por fragmento)': 'phong',
      'Gouraud (por vértice)': 'gouraud',
    });
    expect(optionsIn(shading, 'en')).toEqual({
      'Phong (per fragment)': 'phong',
      'Gouraud (per vertex)': 'gouraud',
    });
  });
});
