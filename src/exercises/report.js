/**
 * The grader's report, pure: one row a submission (graded, or refused with the reason), written
 * as CSV (for a spreadsheet) and JSON (everything), a folder split into shards deterministically
 * so that several machines grade a class together, and their CSVs merged back into one.
 */

/** The most checks an exercise has; the CSV has a column for each (blank where it has fewer). */
const CHECK_COLUMNS = 8;

/**
 * @typedef {{ file: string, student: string, exercise: string, score: number|null,
 *   verdict: 'pass'|'fail'|'refused'|'does not compile'|'timed out', reason: string,
 *   mistake: string, checks: ({ id: string, pass: boolean, share: number, nonFinite: number,
 *   maxError: number, capped?: number })[], claimed: number|null, site: string, result?: any }} Row
 *   score: 0 to 100, null when not graded; reason: why not graded, or what else is to know (a
 *   claimed result that differs); claimed: the score the submission said it had
 */

export const HEADER = [
  'student',
  'exercise',
  'score',
  'verdict',
  'mistake',
  'reason',
  ...Array.from({ length: CHECK_COLUMNS }, (_, i) => `check${i + 1}`),
  'claimed',
  'site',
  'file',
];

/** A CSV field, quoted where it must be (RFC 4180). @param {unknown} v */
const field = (v) => {
  const s = v === null || v === undefined ? '' : String(v);
  return /[",\n\r]/.test(s) || /^\s|\s$/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
};

/** One check as a cell: "pass", or "fail 3.2% off" (with NaN/inf where there are). @param {Row['checks'][number]|undefined} c */
const checkCell = (c) =>
  !c
    ? ''
    : c.pass
      ? 'pass'
      : `fail ${(100 * c.share).toFixed(1)}% off${c.nonFinite ? `, ${c.nonFinite} NaN/inf` : ''}${c.capped ? `, loop capped at ${c.capped} px` : ''}`;

/** The rows as CSV text, header first, rows in the order given. @param {Row[]} rows */
export function toCsv(rows) {
  const lines = [HEADER.join(',')];
  for (const r of rows) {
    lines.push(
      [
        r.student,
        r.exercise,
        r.score ?? '',
        r.verdict,
        r.mistake,
        r.reason,
        ...Array.from({ length: CHECK_COLUMNS }, (_, i) => checkCell(r.checks[i])),
        r.claimed ?? '',
        r.site,
        r.file,
      ]
        .map(field)
        .join(','),
    );
  }
  return `${lines.join('\n')}\n`;
}

/**
 * CSV text back into records of its header's fields (for merging). Quoted fields may hold commas,
 * quotes and line breaks.
 * @param {string} text @returns {{ header: string[], records: string[][] }}
 */
export function parseCsv(text) {
  /** @type {string[][]} */
  const out = [];
  let row = [];
  let cur = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') {
        cur += '"';
        i++;
      } else if (ch === '"') quoted = false;
      else cur += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') {
      row.push(cur);
      cur = '';
    } else if (ch === '\n' || ch === '\r') {
      if (ch === '\r' && text[i + 1] === '\n') i++;
      row.push(cur);
      cur = '';
      out.push(row);
      row = [];
    } else cur += ch;
  }
  if (cur || row.length) {
    row.push(cur);
    out.push(row);
  }
  const [header = [], ...records] = out;
  return { header, records };
}

/**
 * Several shards' CSVs as one: the same header required, the rows of all, sorted by file (the
 * order one machine grading the whole folder gives).
 * @param {string[]} texts
 */
export function mergeCsv(texts) {
  const all = [];
  for (const [i, t] of texts.entries()) {
    const { header, records } = parseCsv(t);
    if (header.join(',') !== HEADER.join(','))
      throw new Error(`CSV ${i + 1} is not a grade report of this version (its header differs)`);
    all.push(...records);
  }
  const fileAt = HEADER.indexOf('file');
  all.sort((a, b) => (a[fileAt] < b[fileAt] ? -1 : a[fileAt] > b[fileAt] ? 1 : 0));
  return `${[HEADER.join(','), ...all.map((r) => r.map(field).join(','))].join('\n')}\n`;
}

/**
 * Shard `index` (1-based) of `count`: the files sorted, every count-th from the index-th. The same
 * folder gives the same split on every machine, and the shards together are the whole folder.
 * @param {string[]} files relative paths @param {number} index @param {number} count
 */
export function shardOf(files, index, count) {
  if (
    !Number.isInteger(count) ||
    count < 1 ||
    !Number.isInteger(index) ||
    index < 1 ||
    index > count
  )
    throw new Error(`a shard is i/n with 1 <= i <= n, not ${index}/${count}`);
  return [...files].sort().filter((_, k) => k % count === index - 1);
}

/** "--shard=2/3" -> [2, 3]. @param {string} s */
export function parseShard(s) {
  const m = /^(\d+)\/(\d+)$/.exec(s);
  if (!m) throw new Error(`--shard takes i/n (for example 2/3), not "${s}"`);
  return [Number(m[1]), Number(m[2])];
}

/**
 * The row of a graded submission: the grading's result against what the submission claimed.
 * @param {string} file @param {import('./submission.js').Submission} s
 * @param {import('./grader.js').Result} result
 * @returns {Row}
 */
export function gradedRow(file, s, result) {
  const claimed = typeof s.result?.score === 'number' ? s.result.score : null;
  const notes = [];
  if (result.capped)
    notes.push(
      `loops stopped by the guard at ${result.capped} pixels (they would not end on a GPU)`,
    );
  if (claimed !== null && claimed !== result.score)
    notes.push(`the submission claimed ${claimed}; graded again: ${result.score}`);
  return {
    file,
    student: s.student,
    exercise: s.exercise,
    score: result.compiled ? result.score : 0,
    verdict: !result.compiled ? 'does not compile' : result.pass ? 'pass' : 'fail',
    reason: [!result.compiled ? result.diagnostics.slice(0, 3).join(' | ') : '', ...notes]
      .filter(Boolean)
      .join('; '),
    mistake: result.mistake?.id ?? '',
    checks: result.checks.map((c) => ({
      id: c.id,
      pass: c.pass,
      share: c.share,
      nonFinite: c.nonFinite,
      maxError: c.maxError,
      capped: c.capped,
    })),
    claimed,
    site: s.site,
    result,
  };
}

/**
 * The row of a submission not graded: refused (with the parser's reason) or timed out.
 * @param {string} file @param {Row['verdict']} verdict @param {string} reason
 * @param {Partial<Pick<Row, 'student'|'exercise'|'site'|'claimed'>>} [known]
 * @returns {Row}
 */
export function ungradedRow(file, verdict, reason, known = {}) {
  return {
    file,
    student: known.student ?? '',
    exercise: known.exercise ?? '',
    score: verdict === 'timed out' ? 0 : null,
    verdict,
    reason,
    mistake: '',
    checks: [],
    claimed: known.claimed ?? null,
    site: known.site ?? '',
  };
}
