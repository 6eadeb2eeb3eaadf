/**
 * The loop guard: every loop of a student's shader gets an iteration cap the student does not
 * see, so that no shader can hang the page (headless SwiftShader has no GPU watchdog, and a
 * laptop's may take many seconds). One counter per shader invocation counts the iterations of all
 * guarded loops together; past LOOP_CAP every guarded loop breaks at its next iteration.
 *
 * The source is parsed with a real GLSL ES 1.00/3.00 parser (@shaderfrog/glsl-parser, which keeps
 * whitespace and comments), and the guard text is inserted inside the lines it belongs to: no line
 * is added or removed, so compiler messages keep the student's own line numbers.
 *
 *   for (...) body;   ->  for (...) { if (++_lab_loops > CAP) break; body; }
 *   for (...) { ... } ->  for (...) { if (++_lab_loops > CAP) break; ... }
 *
 * (the same for while and do-while). WebGL 1's loop restrictions (GLSL ES 1.00 appendix A) allow a
 * `break` and a global counter in the body, not an extra condition in the for header, hence the
 * body. Preprocessor lines are blanked for parsing (same offsets) and left as they are; a source the
 * parser cannot read is returned unguarded (`parsed: false`); the compiler then says what is wrong.
 *
 * `probe: true` also renames `main` to `_lab_main` and appends a `main` that writes whether the cap
 * was hit (see capProbeMain), for the one-frame check that reports a capped loop.
 */
import { parse } from '@shaderfrog/glsl-parser/index.js';

/** Loop iterations per shader invocation (all guarded loops together) before every loop stops. */
// 1000, not 1024: a counter past the cap must fit a mediump int, whose guaranteed range is
// (-2^10, 2^10), where a phone has no highp in fragment shaders.
export const LOOP_CAP = 1000;
export const COUNTER = '_lab_loops';
const GUARD = `if (++${COUNTER} > ${LOOP_CAP}) break; `;
/**
 * The counter's declaration, at global scope before any guarded loop: highp where the fragment
 * stage has it (ES 3.00 always), else the default int precision (mediump), which holds LOOP_CAP.
 */
export const DECLARATION = [
  '#ifdef GL_FRAGMENT_PRECISION_HIGH',
  `highp int ${COUNTER} = 0;`,
  '#else',
  `int ${COUNTER} = 0;`,
  '#endif',
].join('\n');

/**
 * @typedef {{ type: string, location?: { start: { offset: number, line: number },
 *   end: { offset: number } }, [key: string]: any }} Node
 */

/** Blank every preprocessor line (and its continuations) with spaces: same offsets, no directives. */
function blankDirectives(/** @type {string} */ code) {
  const lines = code.split('\n');
  let continued = false;
  for (let i = 0; i < lines.length; i++) {
    const directive = /** @type {boolean} */ (continued || /^\s*#/.test(lines[i]));
    continued = directive && /\\\s*$/.test(lines[i]);
    if (directive) lines[i] = lines[i].replace(/[^\r]/g, ' ');
  }
  return lines.join('\n');
}

/** The text of a token node, or null for other nodes. @param {Node} n */
function tokenText(n) {
  if (n.type === 'literal') return n.literal;
  if (n.type === 'identifier') return n.identifier;
  if (n.type === 'keyword' || n.type.endsWith('_constant')) return n.token;
  return null;
}

/** Offset just past the last token of `node` (its trailing whitespace and comments excluded). */
function endOfTokens(/** @type {Node} */ node) {
  let end = -1;
  /** @param {any} n */
  const walk = (n) => {
    if (!n || typeof n !== 'object') return;
    if (Array.isArray(n)) return n.forEach(walk);
    if (typeof n.type === 'string' && n.location) {
      const text = tokenText(n);
      if (text !== null && text !== undefined) {
        end = Math.max(end, n.location.start.offset + String(text).length);
        return;
      }
    }
    for (const [k, v] of Object.entries(n)) if (k !== 'location') walk(v);
  };
  walk(node);
  return end;
}

/** Every node of `type` in the tree. @param {any} root @param {(n: Node) => void} fn */
function each(root, fn) {
  /** @param {any} n */
  const walk = (n) => {
    if (!n || typeof n !== 'object') return;
    if (Array.isArray(n)) return n.forEach(walk);
    if (typeof n.type === 'string') fn(n);
    for (const [k, v] of Object.entries(n)) if (k !== 'location') walk(v);
  };
  walk(root);
}

const LOOPS = new Set(['for_statement', 'while_statement', 'do_statement']);

/**
 * @param {string} code  a whole shader (as assembled: includes expanded, directives kept)
 * @param {{ guardLine?: (line: number) => boolean, probe?: boolean, stage?: 'vertex'|'fragment',
 *   declare?: boolean }} [opts] guardLine: whether a loop starting on this 1-based line is the
 *   student's (default: all); declare: false when the counter is declared elsewhere (DECLARATION
 *   in the shader's prelude, as the app does for a file guarded on its own)
 * @returns {{ code: string, loops: number, parsed: boolean, output: string|null, es3: boolean }}
 *   output: the fragment output's name (gl_FragColor in ES 1.00), for the probe
 */
export function guardLoops(
  code,
  { guardLine = () => true, probe = false, stage, declare = true } = {},
) {
  const es3 = /^\s*#\s*version\s+300\s+es/.test(code);
  /** @type {any} */
  let ast;
  try {
    ast = parse(blankDirectives(code), { quiet: true, includeLocation: true, stage: 'either' });
  } catch {
    return { code, loops: 0, parsed: false, output: null, es3 };
  }
  /** @type {[number, string][]} insertions: offset, text */
  const edits = [];
  let loops = 0;
  each(ast.program, (n) => {
    if (!LOOPS.has(n.type) || !n.location || !guardLine(n.location.start.line)) return;
    const body = n.body;
    if (!body?.location) return;
    loops++;
    if (body.type === 'compound_statement') {
      edits.push([body.lb.location.start.offset + 1, ` ${GUARD}`]);
    } else {
      edits.push([body.location.start.offset, `{ ${GUARD}`]);
      edits.push([endOfTokens(body), ' }']);
    }
  });
  // The fragment output (ES 3.00: the global `out` declaration) and the functions named main.
  let output = es3 ? null : 'gl_FragColor';
  /** @type {number[]} */
  const mains = [];
  /** @type {number|null} */
  let firstTop = null;
  for (const top of ast.program) {
    if (!top.location) continue;
    // The counter is declared at the first top-level statement that is not preprocessed away:
    // blanked lines were directives, so any parsed statement is outside #if only if its line is
    // not inside a conditional block.
    if (firstTop === null && outsideConditionals(code, top.location.start.line)) {
      firstTop = top.location.start.offset;
    }
    if (top.type === 'function' && top.prototype?.header?.name?.identifier === 'main') {
      mains.push(top.prototype.header.name.location.start.offset);
    }
    if (es3 && output === null && top.type === 'declaration_statement') {
      const d = top.declaration;
      const quals = (d?.specified_type?.qualifiers ?? []).map((/** @type {any} */ q) => q.token);
      if (quals.includes('out') && d.declarations?.[0])
        output = d.declarations[0].identifier.identifier;
    }
  }
  if (!loops && !probe) return { code, loops, parsed: true, output, es3 };
  if (declare) {
    if (firstTop === null) return { code, loops: 0, parsed: false, output, es3 };
    edits.push([firstTop, `int ${COUNTER} = 0; `]); // (inline: one line, default precision)
  }
  if (probe) for (const m of mains) edits.push([m, '_lab_']);
  edits.sort((a, b) => b[0] - a[0]);
  let out = code;
  for (const [at, text] of edits) out = out.slice(0, at) + text + out.slice(at);
  if (probe && mains.length) out += `\n${capProbeMain(stage ?? 'fragment', es3, output)}`;
  return { code: out, loops, parsed: true, output, es3 };
}

/**
 * Whether a 1-based line is outside every #if/#ifdef/#ifndef block of `code` (a counter declared
 * there exists in every variant).
 */
function outsideConditionals(/** @type {string} */ code, /** @type {number} */ line) {
  let depth = 0;
  const lines = code.split('\n');
  for (let i = 0; i < line - 1 && i < lines.length; i++) {
    if (/^\s*#\s*if/.test(lines[i])) depth++;
    else if (/^\s*#\s*endif/.test(lines[i])) depth--;
  }
  return depth === 0;
}

/**
 * The `main` of a probe variant: run the student's main, then, in the vertex stage, pass whether
 * its loops hit the cap to the fragment stage; in the fragment stage write (fragment capped,
 * vertex capped, 0, 1) to the output.
 * @param {'vertex'|'fragment'} stage @param {boolean} es3 @param {string|null} output
 */
function capProbeMain(stage, es3, output) {
  const capped = `(${COUNTER} > ${LOOP_CAP} ? 1.0 : 0.0)`;
  if (stage === 'vertex') {
    return `${es3 ? 'out' : 'varying'} highp float _lab_vcap;\nvoid main() { _lab_main(); _lab_vcap = ${capped}; }`;
  }
  return `${es3 ? 'in' : 'varying'} highp float _lab_vcap;\nvoid main() { _lab_main(); ${output ?? 'gl_FragColor'} = vec4(${capped}, _lab_vcap > 0.5 ? 1.0 : 0.0, 0.0, 1.0); }`;
}

/** mediump int's guaranteed range in GLSL ES is (-2^10, 2^10); llvmpipe and many phones use 16 bits. */
const MEDIUMP_INT_MAX = 1023;

/**
 * Warnings for a fragment shader's `for (int i = ...; i < N; ...)` whose bound N (a literal) a
 * mediump int need not hold: the fragment language's default int precision is mediump, and where
 * it is 16 bits (llvmpipe, many phones) such a loop may never run (measured on llvmpipe:
 * `int i < 100000000` runs 0 times) or never end. Not when the index or the shader's default
 * int precision is highp. Lines are the text's own, 1-based.
 * @param {string} file @param {string} text
 * @returns {import('./preprocess.js').Diagnostic[]}
 */
export function loopBoundWarnings(file, text) {
  if (!/\.frag$/.test(file) || /precision\s+highp\s+int\s*;/.test(text)) return [];
  /** @type {import('./preprocess.js').Diagnostic[]} */
  const out = [];
  const lines = text.split('\n');
  const header =
    /\bfor\s*\(\s*(?:(lowp|mediump)\s+)?int\s+(\w+)\s*=[^;]*;\s*(\w+)\s*(<=?|>=?|!=)\s*(\d+)/g;
  lines.forEach((line, i) => {
    for (const m of line.matchAll(header)) {
      const [, , name, cmp, , bound] = m;
      if (cmp !== name || Number(bound) <= MEDIUMP_INT_MAX) continue;
      out.push({
        file,
        line: i + 1,
        severity: 'warning',
        message: `the loop index '${name}' is a mediump int (a fragment shader's default), which need only hold ±${MEDIUMP_INT_MAX} (16 bits on llvmpipe and many phones): with the bound ${bound} this loop may never run or never end there; declare it 'highp int ${name}'`,
      });
    }
  });
  return out;
}
