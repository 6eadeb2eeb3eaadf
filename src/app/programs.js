/**
 * Programs by shader file names and defines, compiled once per variant (the sorted defines are the
 * cache key), as live handles: when the student edits a file, every program built from it is
 * recompiled and, if all compile and link, swapped in place (pages keep their handles); if any
 * fails, nothing changes and the last good programs keep rendering.
 */
import { assemble, shaderSource, chunks } from '../gl/shaderLib.js';
import { createProgram } from '../gl/program.js';
import { formatDiagnostic } from '../gl/preprocess.js';

/**
 * @typedef {import('../gl/program.js').ProgramInfo} ProgramInfo
 * @typedef {import('../gl/preprocess.js').Diagnostic} Diagnostic
 * @typedef {{ info: ProgramInfo, vertexFile: string, fragmentFile: string,
 *   defines: Record<string, string|number|boolean>, files: Set<string>,
 *   userValues: Map<string, any> }} Handle
 */

/**
 * @typedef {{ vertexPrelude?: string, fragmentPrelude?: string, fragmentEpilogue?: string }} Wrapping
 * @typedef {{ applies: (fragmentFile: string) => boolean, wrap: (fragmentText: string) => Wrapping|null }} Convention
 */
/** @type {Convention[]} conventions that wrap a fragment shader's text (the playground's) */
const conventions = [];
/** @param {Convention} c */
export function registerConvention(c) {
  if (!conventions.includes(c)) conventions.push(c);
}

/** Edited text by file name ("phong.frag", or a chunk's name "blinn_phong"). */
const overrides = new Map();
/** @type {WeakMap<WebGL2RenderingContext, Map<string, Handle>>} */
const registries = new WeakMap();

/** @param {WebGL2RenderingContext} gl */
function registry(gl) {
  let r = registries.get(gl);
  if (!r) registries.set(gl, (r = new Map()));
  return r;
}

/** Chunks with their edited text where there is one. */
function effectiveChunks() {
  if (![...overrides.keys()].some((k) => k in chunks)) return undefined;
  const out = { ...chunks };
  for (const [k, v] of overrides) if (k in chunks) out[k] = v;
  return out;
}

/**
 * Compile one variant from the current texts (edited where edited). Never throws for bad GLSL.
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 * @param {Record<string, string|number|boolean>} defines
 * @param {Map<string, string>} [texts] texts to use instead of the current overrides
 */
function compileVariant(gl, vertexFile, fragmentFile, defines, texts = overrides) {
  const ch =
    texts === overrides
      ? effectiveChunks()
      : { ...chunks, ...Object.fromEntries([...texts].filter(([k]) => k in chunks)) };
  const fragmentText = texts.get(fragmentFile) ?? originalText(fragmentFile);
  const conv = conventions.find((c) => c.applies(fragmentFile))?.wrap(fragmentText) ?? {};
  const vertex = assemble(vertexFile, {
    defines,
    text: texts.get(vertexFile),
    chunks: ch,
    prelude: conv.vertexPrelude,
  });
  const fragment = assemble(fragmentFile, {
    defines,
    text: fragmentText,
    chunks: ch,
    prelude: conv.fragmentPrelude,
    epilogue: conv.fragmentEpilogue,
  });
  const files = new Set(
    [...vertex.origins, ...fragment.origins].map((o) => o.file).filter((f) => f !== '<defines>'),
  );
  return { result: createProgram(gl, { vertex, fragment, vertexFile, fragmentFile }), files };
}

const keyOf = (
  /** @type {string} */ v,
  /** @type {string} */ f,
  /** @type {Record<string, any>} */ d,
) =>
  `${v}|${f}|${Object.keys(d)
    .filter((k) => d[k] !== false)
    .sort()
    .map((k) => `${k}=${d[k]}`)
    .join(',')}`;

/**
 * Compile (or fetch) a program and return its result without registering a live handle:
 * for listings compiled to show their log.
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 * @param {{ defines?: Record<string, string|number|boolean> }} [opts]
 */
export function getProgram(gl, vertexFile, fragmentFile, { defines = {} } = {}) {
  return compileVariant(gl, vertexFile, fragmentFile, defines, new Map()).result;
}

/** Messages of the last program that fell back to the lecture's text (null when none). */
let fallbackMessage = /** @type {string|null} */ (null);
export const takeFallbackMessage = () => {
  const m = fallbackMessage;
  fallbackMessage = null;
  return m;
};

/**
 * The live handle's program for these files and defines. The app's own shaders must compile:
 * a failure of the original text throws. A failing *edited* text falls back to the original and
 * leaves a message (takeFallbackMessage).
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 * @param {{ defines?: Record<string, string|number|boolean> }} [opts]
 * @returns {ProgramInfo}
 */
export function requireProgram(gl, vertexFile, fragmentFile, { defines = {} } = {}) {
  const reg = registry(gl);
  const key = keyOf(vertexFile, fragmentFile, defines);
  const existing = reg.get(key);
  if (existing) return existing.info;
  let { result, files } = compileVariant(gl, vertexFile, fragmentFile, defines);
  if (!result.ok && overrides.size) {
    fallbackMessage = result.diagnostics.map(formatDiagnostic).join('\n');
    ({ result, files } = compileVariant(gl, vertexFile, fragmentFile, defines, new Map()));
  }
  if (!result.ok)
    throw new Error(`shader failed: ${result.diagnostics.map(formatDiagnostic).join('\n')}`);
  const handle = {
    info: result.info,
    vertexFile,
    fragmentFile,
    defines,
    files,
    userValues: new Map(),
  };
  reg.set(key, handle);
  return handle.info;
}

/** The live handles of a context (for the editor's pipeline panel). @param {WebGL2RenderingContext} gl */
export function liveHandles(gl) {
  return [...registry(gl).values()];
}

/** Files the page's live programs are built from, entry shaders first. @param {WebGL2RenderingContext} gl */
export function editableFiles(gl) {
  const entries = new Set();
  const included = new Set();
  for (const h of registry(gl).values()) {
    for (const f of h.files)
      (f === h.vertexFile || f === h.fragmentFile ? entries : included).add(f);
  }
  return [...entries, ...[...included].filter((f) => !entries.has(f))];
}

/** The file's original (lecture) text. @param {string} file */
export function originalText(file) {
  return file in chunks ? chunks[file] : shaderSource(file);
}

/** The file's current text (edited or original). @param {string} file */
export function currentText(file) {
  return overrides.get(file) ?? originalText(file);
}

/** Current edits, file -> text. */
export function currentEdits() {
  return Object.fromEntries(overrides);
}

/**
 * Apply edited texts (null: back to the original). Every live program built from an edited file
 * is recompiled; only if all succeed are they swapped in and the edits kept. Otherwise nothing
 * changes and the diagnostics say where (in the edited file's own line numbers).
 * @param {WebGL2RenderingContext} gl
 * @param {Record<string, string|null>} edits
 * @returns {{ ok: boolean, diagnostics: Diagnostic[], recompiled: number }}
 */
export function applyEdits(gl, edits) {
  const next = new Map(overrides);
  for (const [file, text] of Object.entries(edits)) {
    if (text === null || text === originalText(file)) next.delete(file);
    else next.set(file, text);
  }
  const touched = [...registry(gl).values()].filter((h) =>
    Object.keys(edits).some((f) => h.files.has(f)),
  );
  /** @type {Diagnostic[]} */
  const diagnostics = [];
  const compiled = [];
  for (const h of touched) {
    const { result, files } = compileVariant(gl, h.vertexFile, h.fragmentFile, h.defines, next);
    diagnostics.push(...result.diagnostics);
    compiled.push({ h, result, files });
  }
  const ok = compiled.every((c) => c.result.ok);
  if (!ok) {
    for (const c of compiled) if (c.result.ok) gl.deleteProgram(c.result.info.program);
    return { ok, diagnostics: dedupe(diagnostics), recompiled: 0 };
  }
  overrides.clear();
  for (const [k, v] of next) overrides.set(k, v);
  for (const { h, result, files } of compiled) {
    if (!result.ok) continue;
    gl.deleteProgram(h.info.program);
    Object.assign(h.info, result.info);
    h.files = files;
    reapplyUserValues(gl, h);
  }
  return { ok, diagnostics: dedupe(diagnostics), recompiled: compiled.length };
}

/** Set the edited texts (stored edits, a share link) before any program is compiled, replacing
 * those of the page shown before. */
export function presetEdits(/** @type {Record<string, string>} */ edits) {
  overrides.clear();
  for (const [k, v] of Object.entries(edits)) if (typeof v === 'string') overrides.set(k, v);
}

/** After a context loss: forget every program of this context (they are gone with it). */
export function forgetContext(/** @type {WebGL2RenderingContext} */ gl) {
  registries.delete(gl);
}

/**
 * A value the student set in the pipeline panel for a uniform the page does not drive.
 * @param {WebGL2RenderingContext} gl @param {Handle} h @param {string} name @param {any} value
 */
export function setUserUniform(gl, h, name, value) {
  h.userValues.set(name, value);
  const u = h.info.uniforms.get(name);
  if (!u) return;
  gl.useProgram(h.info.program);
  u.set(value);
}

function reapplyUserValues(/** @type {WebGL2RenderingContext} */ gl, /** @type {Handle} */ h) {
  if (!h.userValues.size) return;
  gl.useProgram(h.info.program);
  for (const [name, v] of h.userValues) h.info.uniforms.get(name)?.set(v);
}

function dedupe(/** @type {Diagnostic[]} */ d) {
  const seen = new Set();
  return d.filter((x) => {
    const k = formatDiagnostic(x);
    if (seen.has(k)) return false;
    seen.add(k);
    return true;
  });
}
