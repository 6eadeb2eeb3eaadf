/**
 * Programs by shader file names and defines, compiled once per variant (the sorted defines are the
 * cache key).
 */
import { assemble } from '../gl/shaderLib.js';
import { createProgram } from '../gl/program.js';
import { formatDiagnostic } from '../gl/preprocess.js';

/** @type {WeakMap<WebGL2RenderingContext, Map<string, import('../gl/program.js').ProgramResult>>} */
const caches = new WeakMap();

/**
 * @param {WebGL2RenderingContext} gl
 * @param {string} vertexFile  below shaders/
 * @param {string} fragmentFile
 * @param {{ defines?: Record<string, string|number|boolean>, vertexText?: string,
 *   fragmentText?: string }} [opts]
 * @returns {import('../gl/program.js').ProgramResult}
 */
export function getProgram(
  gl,
  vertexFile,
  fragmentFile,
  { defines = {}, vertexText, fragmentText } = {},
) {
  let cache = caches.get(gl);
  if (!cache) caches.set(gl, (cache = new Map()));
  const vertex = assemble(vertexFile, { defines, text: vertexText });
  const fragment = assemble(fragmentFile, { defines, text: fragmentText });
  const key = `${vertex.key}||${fragment.key}||${vertexText ?? ''}||${fragmentText ?? ''}`;
  let result = cache.get(key);
  if (!result) {
    result = createProgram(gl, { vertex, fragment, vertexFile, fragmentFile });
    cache.set(key, result);
  }
  return result;
}

/**
 * Like getProgram, for the app's own shaders: a failure is a bug, so it throws with the messages.
 * @returns {import('../gl/program.js').ProgramInfo}
 */
export function requireProgram(
  /** @type {WebGL2RenderingContext} */ gl,
  /** @type {string} */ vertexFile,
  /** @type {string} */ fragmentFile,
  /** @type {{ defines?: Record<string, string|number|boolean> }} */ opts = {},
) {
  const r = getProgram(gl, vertexFile, fragmentFile, opts);
  if (!r.ok) throw new Error(`shader failed: ${r.diagnostics.map(formatDiagnostic).join('\n')}`);
  return r.info;
}
