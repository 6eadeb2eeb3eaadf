/**
 * Programs by shader file names and defines, compiled once per variant (the sorted defines are the
 * cache key), as live handles: when the student edits a file, every program built from it is
 * recompiled and, if all compile and link, swapped in place (pages keep their handles); if any
 * fails, nothing changes and the last good programs keep rendering.
 */
import { assemble, shaderSource, chunks } from '../../gl/shaderLib.js';
import { createProgram } from '../../gl/program.js';
import { formatDiagnostic } from '../../gl/preprocess.js';
import { guardLoops, DECLARATION, loopBoundWarnings } from '../../gl/loopGuard.js';
import { createTarget } from '../../gl/framebuffers.js';
import { programKey } from '../../shading/features.js';

/**
 * @typedef {import('../../gl/program.js').ProgramInfo} ProgramInfo
 * @typedef {import('../../gl/preprocess.js').Diagnostic} Diagnostic
 * @typedef {{ info: ProgramInfo, vertexFile: string, fragmentFile: string,
 *   defines: Record<string, string|number|boolean>, files: Set<string>,
 *   userValues: Map<string, any>, loops: number }} Handle
 *   loops: how many of the student's loops the compiled program guards (loopGuard.js)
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

/** Guarded texts by the student's text (one file's text serves every variant built from it). */
const guardCache = new Map();
/**
 * A student's file text with its loops guarded (loopGuard.js); parsed only when it has a loop
 * keyword, and once per text.
 * @param {string} text @returns {{ code: string, loops: number }}
 */
function guardText(text) {
  let g = guardCache.get(text);
  if (!g) {
    g = /\b(for|while|do)\b/.test(text)
      ? guardLoops(text, { declare: false })
      : { code: text, loops: 0 };
    if (guardCache.size >= 64) guardCache.delete(guardCache.keys().next().value);
    guardCache.set(text, g);
  }
  return g;
}

/**
 * The probe variant of an assembled, guarded shader: its main renamed and one appended that
 * writes whether the cap was hit (loopGuard.js). The appended lines map to '<loop probe>'.
 * @param {import('../../gl/preprocess.js').AssembledSource} src @param {'vertex'|'fragment'} stage
 */
function probeVariant(src, stage) {
  const g = guardLoops(src.code, { guardLine: () => false, probe: true, stage, declare: false });
  const extra = g.code.split('\n').length - src.origins.length;
  const origins = [...src.origins];
  for (let i = 0; i < extra; i++) origins.push({ file: '<loop probe>', line: i + 1 });
  return { ...src, code: g.code, origins };
}

/**
 * Compile one variant from the current texts (edited where edited). Never throws for bad GLSL.
 * The loops of the student's edited texts are guarded (loopGuard.js), line for line, so that
 * messages keep the student's numbering; the counter is declared in the prelude.
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 * @param {Record<string, string|number|boolean>} defines
 * @param {Map<string, string>} [texts] texts to use instead of the current overrides
 * @param {{ probe?: boolean }} [opts] probe: the variant that reports a capped loop
 */
function compileVariant(
  gl,
  vertexFile,
  fragmentFile,
  defines,
  texts = overrides,
  { probe = false } = {},
) {
  const guarded = new Map([...texts].map(([f, t]) => [f, guardText(t)]));
  const ch = [...guarded.keys()].some((k) => k in chunks)
    ? {
        ...chunks,
        ...Object.fromEntries(
          [...guarded].filter(([k]) => k in chunks).map(([k, g]) => [k, g.code]),
        ),
      }
    : chunks;
  const fragmentText = texts.get(fragmentFile) ?? originalText(fragmentFile);
  const conv = conventions.find((c) => c.applies(fragmentFile))?.wrap(fragmentText) ?? {};
  const anyLoops = probe || [...guarded.values()].some((g) => g.loops > 0);
  const withCounter = (/** @type {string|undefined} */ prelude) =>
    anyLoops ? [prelude, DECLARATION].filter(Boolean).join('\n') : prelude;
  let vertex = assemble(vertexFile, {
    defines,
    text: guarded.get(vertexFile)?.code,
    chunks: ch,
    prelude: withCounter(conv.vertexPrelude),
  });
  let fragment = assemble(fragmentFile, {
    defines,
    text: guarded.get(fragmentFile)?.code ?? fragmentText,
    chunks: ch,
    prelude: withCounter(conv.fragmentPrelude),
    epilogue: conv.fragmentEpilogue,
  });
  const files = new Set(
    [...vertex.origins, ...fragment.origins]
      .map((o) => o.file)
      .filter((f) => f !== '<defines>' && f !== '<prelude>' && f !== '<epilogue>'),
  );
  let loops = 0;
  for (const f of files) loops += guarded.get(f)?.loops ?? 0;
  if (probe) {
    vertex = probeVariant(vertex, 'vertex');
    fragment = probeVariant(fragment, 'fragment');
  }
  const result = createProgram(gl, { vertex, fragment, vertexFile, fragmentFile });
  return { result, files, loops };
}

/**
 * Compile a program and return its result without registering a live handle (the student's
 * edits do not reach it, the editor does not list it): for listings compiled to show their log,
 * and for the exercises' solutions and the texts they grade. `texts` stand for some of the files
 * (their loops guarded as an edit's are); the rest are the site's own.
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 * `probe`: the variant whose picture says where a guarded loop hit its cap (red: in the fragment
 * stage, green: in the vertex stage; loopGuard.js). The result says how many loops are guarded.
 * @param {{ defines?: Record<string, string|number|boolean>, texts?: Record<string, string>,
 *   probe?: boolean }} [opts]
 */
export function getProgram(
  gl,
  vertexFile,
  fragmentFile,
  { defines = {}, texts = {}, probe = false } = {},
) {
  const r = compileVariant(gl, vertexFile, fragmentFile, defines, new Map(Object.entries(texts)), {
    probe,
  });
  return Object.assign(r.result, { loops: r.loops });
}

/**
 * What the compiler says about a listing (the lecture's as printed): its messages, or
 * '' when it compiled and linked without one. The program, if any, is deleted at once.
 * @param {WebGL2RenderingContext} gl @param {string} vertexFile @param {string} fragmentFile
 */
export function compileLog(gl, vertexFile, fragmentFile) {
  const r = getProgram(gl, vertexFile, fragmentFile);
  if (r.ok) {
    gl.deleteProgram(r.info.program);
    return '';
  }
  return r.diagnostics.map(formatDiagnostic).join('\n');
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
  const key = programKey(vertexFile, fragmentFile, defines);
  const existing = reg.get(key);
  if (existing) return existing.info;
  let { result, files, loops } = compileVariant(gl, vertexFile, fragmentFile, defines);
  if (!result.ok && overrides.size) {
    fallbackMessage = result.diagnostics.map(formatDiagnostic).join('\n');
    ({ result, files, loops } = compileVariant(gl, vertexFile, fragmentFile, defines, new Map()));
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
    loops,
  };
  reg.set(key, handle);
  return handle.info;
}

/** The live handles of a context (for the editor's pipeline panel). @param {WebGL2RenderingContext} gl */
export function liveHandles(gl) {
  return [...registry(gl).values()];
}

/**
 * Files the page's live programs are built from, entry shaders first; not the lines the app adds
 * around them (`<prelude>`, `<epilogue>`, `<loop probe>`), which are not files a student edits.
 * @param {WebGL2RenderingContext} gl
 */
export function editableFiles(gl) {
  const entries = new Set();
  const included = new Set();
  for (const h of registry(gl).values()) {
    for (const f of h.files)
      if (f.startsWith('<')) continue;
      else (f === h.vertexFile || f === h.fragmentFile ? entries : included).add(f);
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
    const { result, files, loops } = compileVariant(
      gl,
      h.vertexFile,
      h.fragmentFile,
      h.defines,
      next,
    );
    diagnostics.push(...result.diagnostics);
    compiled.push({ h, result, files, loops });
  }
  // Beside the compiler's messages: what this renderer lets pass and a phone may not.
  for (const [file, text] of Object.entries(edits))
    if (text !== null) diagnostics.push(...loopBoundWarnings(file, text));
  const ok = compiled.every((c) => c.result.ok);
  if (!ok) {
    for (const c of compiled) if (c.result.ok) gl.deleteProgram(c.result.info.program);
    return { ok, diagnostics: dedupe(diagnostics), recompiled: 0 };
  }
  overrides.clear();
  for (const [k, v] of next) overrides.set(k, v);
  for (const { h, result, files, loops } of compiled) {
    if (!result.ok) continue;
    // What the page drove in the old program it drives in the new one (the pipeline panel must
    // not offer controls for them before the next frame has set them).
    for (const [name, u] of result.info.uniforms)
      if (h.info.uniforms.get(name)?.driven) u.driven = true;
    gl.deleteProgram(h.info.program);
    Object.assign(h.info, result.info);
    h.files = files;
    h.loops = loops;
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
 * Run `fn` with `program` bound, then bind again what was bound before: the renderer's record
 * (gl/renderer.js) names the bound program and skips `useProgram` when it believes a draw's
 * program is bound, so a uniform write outside it must leave the binding as it found it. (A
 * program deleted while bound, as a recompile does, is not bound again: nothing draws with it.)
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} program @param {() => void} fn
 */
function withProgram(gl, program, fn) {
  const was = gl.getParameter(gl.CURRENT_PROGRAM);
  if (was !== program) gl.useProgram(program);
  try {
    fn();
  } finally {
    if (was !== program) gl.useProgram(was && gl.isProgram(was) ? was : null);
  }
}

/**
 * A value the student set in the pipeline panel for a uniform the page does not drive.
 * @param {WebGL2RenderingContext} gl @param {Handle} h @param {string} name @param {any} value
 */
export function setUserUniform(gl, h, name, value) {
  h.userValues.set(name, value);
  const u = h.info.uniforms.get(name);
  if (!u) return;
  withProgram(gl, h.info.program, () => u.set(value));
}

function reapplyUserValues(/** @type {WebGL2RenderingContext} */ gl, /** @type {Handle} */ h) {
  if (!h.userValues.size) return;
  withProgram(gl, h.info.program, () => {
    for (const [name, v] of h.userValues) h.info.uniforms.get(name)?.set(v);
  });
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

/** How many of the student's loops the live programs guard. @param {WebGL2RenderingContext} gl */
export function guardedLoops(gl) {
  let n = 0;
  for (const h of registry(gl).values()) n += h.loops;
  return n;
}

/**
 * Draw one frame with the probe variant of every program that guards a loop, into a target of the
 * canvas's size; the page's programs are back in place as soon as the frame is submitted. The
 * frame runs on the GPU like any other: `finish()`, called once it has finished (a fence says
 * when), reads it back and counts the pixels whose fragment (or vertex) loops hit the cap. Costs
 * one frame and one read-back: run it after a recompile, not every frame.
 * @param {WebGL2RenderingContext} gl
 * @param {(target: ReturnType<typeof createTarget>) => void} draw the page's frame, into `target`
 * @returns {{ finish: () => number, cancel: () => void }|null} null: nothing to probe
 */
export function startLoopProbe(gl, draw) {
  const swapped = [];
  for (const h of registry(gl).values()) {
    if (!h.loops) continue;
    const { result } = compileVariant(gl, h.vertexFile, h.fragmentFile, h.defines, overrides, {
      probe: true,
    });
    if (!result.ok) continue; // (a probe that does not compile: nothing to report from it)
    swapped.push({ h, saved: { ...h.info }, probe: result.info });
  }
  if (!swapped.length) return null;
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const target = createTarget(gl, w, h);
  try {
    for (const s of swapped) {
      Object.assign(s.h.info, s.probe);
      reapplyUserValues(gl, s.h);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    draw(target);
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    for (const s of swapped) {
      gl.deleteProgram(s.probe.program); // deleted once the frame no longer uses it
      Object.assign(s.h.info, s.saved);
    }
  }
  let open = true;
  return {
    finish() {
      if (!open) return 0;
      open = false;
      const px = new Uint8Array(w * h * 4);
      gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      target.dispose();
      let capped = 0;
      for (let i = 0; i < px.length; i += 4) if (px[i] > 127 || px[i + 1] > 127) capped++;
      return capped;
    },
    cancel() {
      if (open && !gl.isContextLost()) target.dispose();
      open = false;
    },
  };
}
