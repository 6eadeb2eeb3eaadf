/**
 * GLSL source assembly: `#define` lines from a feature description and `#include <chunk>`
 * resolution, with a line map so that compiler messages are reported in the numbering of the file
 * the student sees. Pure: no GL, testable in Node.
 */

/**
 * @typedef {{ file: string, line: number }} Origin  line is 1-based in `file`; file '<defines>' for
 *   the lines the app prepends
 * @typedef {{ code: string, origins: Origin[], key: string }} AssembledSource
 *   origins[i] is where output line i + 1 came from; key identifies the variant (sorted defines)
 */

const INCLUDE = /^\s*#\s*include\s+<([\w./-]+)>\s*(\/\/.*)?$/;
const VERSION = /^\s*#\s*version\b/;

/**
 * @param {string} file  the entry's name, as shown to the user
 * @param {string} source
 * @param {object} [options]
 * @param {Record<string, string|number|boolean>} [options.defines]  `false` leaves a define out,
 *   `true` defines it empty
 * @param {Record<string, string>} [options.chunks]  include name -> source
 * @param {string} [options.prelude]  lines before the entry (a convention's declarations); a
 *   leading `#version` line goes first, before the defines
 * @param {string} [options.epilogue]  lines after the entry (a convention's main)
 * @returns {AssembledSource}
 */
export function assembleShader(
  file,
  source,
  { defines = {}, chunks = {}, prelude = '', epilogue = '' } = {},
) {
  /** @type {string[]} */
  const lines = [];
  /** @type {Origin[]} */
  const origins = [];
  const names = Object.keys(defines)
    .filter((k) => defines[k] !== false)
    .sort();
  const defineLines = names.map((k) =>
    defines[k] === true ? `#define ${k}` : `#define ${k} ${defines[k]}`,
  );

  const entry = source.split(/\r?\n/);
  const pre = prelude ? prelude.split(/\r?\n/) : [];
  let start = 0;
  let preStart = 0;
  // `#version` must stay the first line: the defines go right after it.
  if (pre.length && VERSION.test(pre[0])) {
    lines.push(pre[0]);
    origins.push({ file: '<prelude>', line: 1 });
    preStart = 1;
  } else if (entry.length && VERSION.test(entry[0])) {
    lines.push(entry[0]);
    origins.push({ file, line: 1 });
    start = 1;
  }
  defineLines.forEach((text, i) => {
    lines.push(text);
    origins.push({ file: '<defines>', line: i + 1 });
  });
  for (let i = preStart; i < pre.length; i++) {
    lines.push(pre[i]);
    origins.push({ file: '<prelude>', line: i + 1 });
  }

  /** @param {string} name @param {string[]} src @param {number} from @param {string[]} stack */
  function emit(name, src, from, stack) {
    for (let i = from; i < src.length; i++) {
      const m = INCLUDE.exec(src[i]);
      if (!m) {
        lines.push(src[i]);
        origins.push({ file: name, line: i + 1 });
        continue;
      }
      const chunk = m[1];
      if (!(chunk in chunks)) {
        throw new Error(`${name}:${i + 1}: unknown include <${chunk}>`);
      }
      if (stack.includes(chunk)) {
        throw new Error(`${name}:${i + 1}: include cycle ${[...stack, chunk].join(' -> ')}`);
      }
      emit(chunk, chunks[chunk].split(/\r?\n/), 0, [...stack, chunk]);
    }
  }
  emit(file, entry, start, [file]);
  if (epilogue) {
    epilogue.split(/\r?\n/).forEach((text, i) => {
      lines.push(text);
      origins.push({ file: '<epilogue>', line: i + 1 });
    });
  }
  return { code: lines.join('\n'), origins, key: `${file}|${defineLines.join(';')}` };
}

/**
 * @typedef {{ file: string, line: number, severity: 'error'|'warning', message: string }} Diagnostic
 */

// ANGLE / most drivers: "ERROR: 0:12: 'foo' : undeclared identifier"
const LOG_LINE = /^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$/;

/**
 * Parse a compiler info log and map each message to the origin of its line.
 * Messages without a line (e.g. "1 compilation errors") are dropped when others exist; a log with
 * no parseable line yields one diagnostic at line 0 of the entry so nothing is lost.
 * @param {string} log
 * @param {Origin[]} origins
 * @param {string} entryFile
 * @returns {Diagnostic[]}
 */
export function parseCompileLog(log, origins, entryFile) {
  /** @type {Diagnostic[]} */
  const out = [];
  for (const raw of (log || '').split(/\r?\n/)) {
    const m = LOG_LINE.exec(raw);
    if (!m) continue;
    const outLine = Number(m[3]);
    const origin = origins[outLine - 1] ?? { file: entryFile, line: outLine };
    out.push({
      file: origin.file,
      line: origin.line,
      severity: m[1] === 'ERROR' ? 'error' : 'warning',
      message: m[4].trim(),
    });
  }
  const text = (log || '').replace(/\0/g, '').trim();
  if (!out.length && text) {
    out.push({ file: entryFile, line: 0, severity: 'error', message: text });
  }
  return out;
}

/**
 * A diagnostic as one line of text, in the user's numbering.
 * @param {Diagnostic} d
 */
export function formatDiagnostic(d) {
  return `${d.file}:${d.line}: ${d.severity}: ${d.message}`;
}
