/**
 * The exercises' pure parts: the comparison that grades (src/exercises/grade.js), the submission
 * format (submission.js), the grader's report, shards and merge (report.js), and the catalog's
 * own consistency (every file it names exists; every exercise practises a real slide and links a
 * real page).
 */
import { existsSync } from 'node:fs';
import { describe, it, expect } from 'vitest';
import {
  compare,
  passes,
  regionsOf,
  whereWrong,
  score,
  disagreement,
} from '../../src/exercises/grade.js';
import {
  makeSubmission,
  parseSubmission,
  cleanName,
  submissionFileName,
  MAX_SUBMISSION_BYTES,
} from '../../src/exercises/submission.js';
import {
  toCsv,
  parseCsv,
  mergeCsv,
  shardOf,
  parseShard,
  ungradedRow,
  gradedRow,
} from '../../src/exercises/report.js';
import { exercises, exerciseOf } from '../../src/exercises/catalog.js';
import { LECTURE_SLIDES, pages, readyPages } from '../../src/course.js';

const W = 8;
const H = 8;
/** A W × H picture: a lit disc (alpha 1) of one colour on background (alpha 0). */
function disc(
  /** @type {number[]} */ rgb,
  /** @type {(x: number, y: number) => number[]|null} */ at = () => null,
) {
  const p = new Float32Array(W * H * 4);
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const inside = (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9;
      const c = at(x, y) ?? (inside ? rgb : [0, 0, 0]);
      p.set([...c, inside ? 1 : 0], (y * W + x) * 4);
    }
  return p;
}
const TOL = { levels: 3, share: 0.02 };

describe('grading a picture against the solution', () => {
  it('counts pixels more than k levels off, the largest error, and non-finite ones apart', () => {
    const solution = disc([0.5, 0.5, 0.5]);
    expect(compare(solution, solution, W, H, TOL)).toMatchObject({
      off: 0,
      nonFinite: 0,
      maxError: 0,
    });
    // 2 levels everywhere: within the tolerance.
    const near = disc([0.5 + 2 / 255, 0.5, 0.5]);
    const a = compare(near, solution, W, H, TOL);
    expect([a.off, Math.round(a.maxError)]).toEqual([0, 2]);
    expect(passes(a, TOL)).toBe(true);
    // One pixel 10 levels off, one NaN, one +Infinity.
    const bad = disc([0.5, 0.5, 0.5], (x, y) =>
      x === 3 && y === 3
        ? [0.5 + 10 / 255, 0.5, 0.5]
        : x === 4 && y === 4
          ? [NaN, 0, 0]
          : x === 2 && y === 4
            ? [0, Infinity, 0]
            : null,
    );
    const b = compare(bad, solution, W, H, TOL);
    expect([b.off, b.nonFinite, Math.round(b.maxError)]).toEqual([1, 2, 10]);
    expect(passes(b, TOL)).toBe(false); // any NaN fails, whatever the share
    expect(passes({ ...b, nonFinite: 0 }, TOL)).toBe(true); // 1 pixel of 64 is under 2 %
    // The screen clamps: 1.5 and 1.0 are the same level; -0.2 and 0 too.
    const over = disc([1.5, -0.2, 0.5]);
    expect(compare(over, disc([1, 0, 0.5]), W, H, TOL).off).toBe(0);
    // The heat map: magenta where not finite, red where off.
    const j = (4 * W + 4) * 4;
    expect([...b.heat.subarray(j, j + 4)]).toEqual([255, 0, 255, 255]);
    expect(b.heat[(3 * W + 3) * 4]).toBeGreaterThan(127);
    expect(() => compare(solution, new Float32Array(4), W, H, TOL)).toThrow(/pixels/);
  });

  it('says where the wrong pixels are: the highlight, the lit or dark side, the outline, the background', () => {
    // Dark rim, lit inside, one bright highlight pixel.
    const solution = disc([0.05, 0.05, 0.05], (x, y) =>
      (x - 3.5) ** 2 + (y - 3.5) ** 2 < 9
        ? x === 4 && y === 4
          ? [1, 1, 1]
          : (x - 3.5) ** 2 + (y - 3.5) ** 2 < 4
            ? [0.5, 0.5, 0.5]
            : [0.05, 0.05, 0.05]
        : null,
    );
    const regions = regionsOf(solution, W, H);
    expect(regions[4 * W + 4]).toBe(4); // highlight
    expect(regions[0]).toBe(0); // background
    const wrongHighlight = solution.slice();
    wrongHighlight.set([0.5, 0.5, 0.5], (4 * W + 4) * 4);
    const c = compare(wrongHighlight, solution, W, H, TOL, regions);
    expect(c.regions.highlight).toBe(1);
    expect(whereWrong(c)?.en).toMatch(/^100 % of the wrong pixels are in the highlight/);
    const wrongBackground = solution.slice();
    wrongBackground.set([1, 0, 0], 0);
    expect(whereWrong(compare(wrongBackground, solution, W, H, TOL, regions))?.en).toMatch(
      /background/,
    );
    expect(whereWrong(compare(solution, solution, W, H, TOL, regions))).toBeNull();
  });

  it('a score is the share of checks passed; a mistake matches when the pictures agree, NaN for NaN', () => {
    expect(score([{ pass: true }, { pass: false }, { pass: true }])).toBe(67);
    expect(score([])).toBe(0);
    const a = disc([0.5, 0.5, 0.5], (x, y) => (x === 4 && y === 4 ? [NaN, 0, 0] : null));
    expect(disagreement(a, a.slice(), 3)).toBe(0);
    expect(disagreement(a, disc([0.5, 0.5, 0.5]), 3)).toBe(1 / (W * H));
  });
});

describe('a submission', () => {
  const ex = exercises[0];
  const texts = Object.fromEntries(ex.files.map((f) => [f, '// text']));
  const s = makeSubmission({
    exercise: ex.id,
    student: '  Ana\n Souza\u0007 ',
    site: '1',
    texts,
    result: { score: 50 },
    created: '2026-12-22T10:00:00Z',
  });

  it('round-trips through its file, the name cleaned, the result carried (not trusted)', () => {
    expect(s.student).toBe('Ana Souza');
    const p = parseSubmission(JSON.stringify(s), exerciseOf);
    expect(p.ok && p.submission).toEqual(s);
    expect(submissionFileName({ ...s, student: 'Júlia Castro / 2º' })).toBe(
      `${ex.id}--Julia-Castro-2--2026-12-22.json`,
    );
    expect(cleanName('x'.repeat(500)).length).toBe(120);
    // A byte-order mark, as a Windows editor saves it, is read past.
    expect(parseSubmission(`\uFEFF${JSON.stringify(s)}`, exerciseOf).ok).toBe(true);
  });

  it('is refused, with the reason, when it is not one this site can grade', () => {
    const reason = (/** @type {string} */ t) => {
      const p = parseSubmission(t, exerciseOf);
      return p.ok === false ? p.reason : 'ok';
    };
    expect(reason('{"format":')).toBe('not JSON');
    expect(reason('[1, 2]')).toBe('not a submission');
    expect(reason(JSON.stringify({ ...s, version: 2 }))).toBe('version 2');
    expect(reason(JSON.stringify({ ...s, exercise: 'toon' }))).toBe('unknown exercise');
    expect(reason(JSON.stringify({ ...s, texts: 'void main(){}' }))).toBe('no texts');
    expect(reason(JSON.stringify({ ...s, texts: { 'lit.frag': 'x' } }))).toBe('foreign file');
    expect(reason(JSON.stringify({ ...s, texts: { [ex.files[0]]: 42 } }))).toBe('foreign file');
    expect(reason(' '.repeat(MAX_SUBMISSION_BYTES + 1))).toBe('too large');
  });
});

describe("the grader's report", () => {
  const result = {
    exercise: 'attenuation',
    compiled: true,
    diagnostics: [],
    pass: false,
    score: 50,
    checks: [
      {
        id: 'c1',
        shown: true,
        label: { pt: '', en: '' },
        pass: true,
        share: 0,
        off: 0,
        nonFinite: 0,
        maxError: 0.5,
        capped: 0,
      },
      {
        id: 'c2',
        shown: false,
        label: { pt: '', en: '' },
        pass: false,
        share: 0.123,
        off: 9,
        nonFinite: 3,
        maxError: 40,
        capped: 0,
      },
    ],
    mistake: {
      id: 'unguarded',
      says: { pt: '', en: '' },
      link: { page: 'lab', label: { pt: '', en: '' } },
    },
    where: null,
    tolerance: { levels: 3, share: 0.002 },
    size: 96,
    capped: 0,
  };
  const sub = makeSubmission({
    exercise: 'attenuation',
    student: 'Ana, "a" Souza',
    site: 'v1',
    texts: {},
    result: { score: 100 },
  });

  it('writes a CSV a spreadsheet reads back: quotes, commas, one column a check', () => {
    const rows = [
      gradedRow('a/ana.json', sub, result),
      ungradedRow('b.json', 'refused', 'not JSON: no'),
    ];
    const csv = toCsv(rows);
    const { header, records } = parseCsv(csv);
    expect(records.length).toBe(2);
    const r0 = Object.fromEntries(header.map((h, i) => [h, records[0][i]]));
    expect(r0).toMatchObject({
      student: 'Ana, "a" Souza',
      score: '50',
      verdict: 'fail',
      mistake: 'unguarded',
      check1: 'pass',
      check2: 'fail 12.3% off, 3 NaN/inf',
      check3: '',
      claimed: '100',
      reason: 'the submission claimed 100; graded again: 50',
      file: 'a/ana.json',
    });
    expect(records[1][header.indexOf('verdict')]).toBe('refused');
  });

  it('shards split a folder the same way everywhere and together are the whole; their CSVs merge as one run', () => {
    const files = Array.from(
      { length: 23 },
      (_, i) => `s${String(i).padStart(2, '0')}.json`,
    ).reverse();
    const shards = [1, 2, 3].map((i) => shardOf(files, i, 3));
    expect(shards.flat().sort()).toEqual([...files].sort());
    expect(new Set(shards.flat()).size).toBe(files.length);
    expect(shardOf([...files].reverse(), 2, 3)).toEqual(shards[1]);
    expect(parseShard('2/3')).toEqual([2, 3]);
    expect(() => parseShard('3')).toThrow(/i\/n/);
    expect(() => shardOf(files, 4, 3)).toThrow();
    const row = (/** @type {string} */ f) => ungradedRow(f, 'refused', 'x');
    const whole = toCsv([...files].sort().map(row));
    const merged = mergeCsv(shards.map((s) => toCsv(s.map(row))).reverse());
    expect(merged).toBe(whole);
    expect(() => mergeCsv(['a,b\n1,2\n'])).toThrow(/header/);
  });
});

describe('the catalog', () => {
  it('every exercise names files that exist, a real slide and a real page, in the lecture order', () => {
    const shader = (/** @type {string} */ f) =>
      existsSync(new URL(`../../shaders/${f}`, import.meta.url));
    const ids = new Set(readyPages().map((p) => p.id));
    expect(exercises.length).toBeGreaterThanOrEqual(2);
    const order = exercises.map((e) => LECTURE_SLIDES.indexOf(e.slide));
    expect(order.every((i) => i >= 0)).toBe(true);
    expect(order).toEqual([...order].sort((a, b) => a - b));
    for (const e of exercises) {
      expect(
        pages.some((p) => p.id === e.page),
        e.id,
      ).toBe(true);
      // The slide's English name is its page's, at the same place in the page's list.
      const page = pages.find((p) => p.id === e.page);
      const at = page?.slides.pt.split(' · ').indexOf(e.slide) ?? -1;
      expect(at, `${e.id}: ${e.slide} is a slide of ${e.page}`).toBeGreaterThanOrEqual(0);
      expect(page?.slides.en.split(' · ')[at], e.id).toBe(e.slideEn);
      for (const f of [
        e.student.vertex,
        e.student.fragment,
        e.solution.vertex,
        e.solution.fragment,
      ])
        expect(shader(f), `${e.id}: ${f}`).toBe(true);
      expect(e.files.every((f) => f === e.student.vertex || f === e.student.fragment)).toBe(true);
      for (const v of [...e.mistakes, ...e.alternatives])
        for (const f of [v.vertex, v.fragment])
          if (f) expect(shader(f), `${e.id}: ${f}`).toBe(true);
      // A stage the student does not edit is the same file in every variant.
      for (const stage of /** @type {const} */ (['vertex', 'fragment']))
        if (!e.files.includes(e.student[stage]))
          for (const v of [...e.mistakes, ...e.alternatives, e.solution])
            expect(v[stage] ?? e.student[stage], `${e.id} ${stage}`).toBe(e.student[stage]);
      expect(e.checks.filter((c) => !c.shown).length, e.id).toBeGreaterThanOrEqual(2);
      expect(e.mistakes.length, e.id).toBeGreaterThanOrEqual(3);
      for (const m of e.mistakes) expect(ids.has(m.link.page), `${e.id} ${m.id}`).toBe(true);
      expect(e.tolerance.why.pt && e.tolerance.why.en).toBeTruthy();
    }
  });
});
