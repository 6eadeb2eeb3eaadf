/**
 * Every GLSL file under shaders/, loaded as text at build time (Vite's `?raw`).
 * Entry shaders are named by their path below shaders/ ("phong.frag", "lecture/printed-phong.vert");
 * chunks by their name below shaders/chunks/ without ".glsl" (used as `#include <blinn_phong>`).
 */
import { assembleShader } from './preprocess.js';

const files = import.meta.glob('/shaders/**/*.{vert,frag,glsl}', {
  query: '?raw',
  import: 'default',
  eager: true,
});

/** @type {Record<string, string>} */
export const sources = {};
/** @type {Record<string, string>} */
export const chunks = {};
for (const [path, text] of Object.entries(files)) {
  const rel = path.replace(/^\/shaders\//, '');
  if (rel.startsWith('chunks/'))
    chunks[rel.slice(7).replace(/\.glsl$/, '')] = /** @type {string} */ (text);
  else sources[rel] = /** @type {string} */ (text);
}

/**
 * @param {string} name entry name below shaders/
 * @returns {string}
 */
export function shaderSource(name) {
  const s = sources[name];
  if (s === undefined) throw new Error(`no shader file shaders/${name}`);
  return s;
}

/**
 * Assemble a shader file (or an edited text standing for it) with defines and chunks.
 * @param {string} name
 * @param {{ defines?: Record<string, string|number|boolean>, text?: string,
 *   chunks?: Record<string, string>, prelude?: string, epilogue?: string }} [opts]
 */
export function assemble(
  name,
  { defines = {}, text, chunks: ch = chunks, prelude, epilogue } = {},
) {
  return assembleShader(name, text ?? shaderSource(name), {
    defines,
    chunks: ch,
    prelude,
    epilogue,
  });
}
