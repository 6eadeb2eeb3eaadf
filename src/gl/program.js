/**
 * Program compile and link with errors in the user's line numbers, and attribute/uniform
 * introspection read once at link time (setters from a table keyed by GL type; unchanged values
 * skip the GL call).
 */
import { parseCompileLog } from './preprocess.js';

/**
 * @typedef {import('./preprocess.js').AssembledSource} AssembledSource
 * @typedef {import('./preprocess.js').Diagnostic} Diagnostic
 * @typedef {{ name: string, type: number, size: number, location: WebGLUniformLocation,
 *   set: (v: any) => void, driven?: boolean }} UniformInfo  driven: the page sets it
 * @typedef {{ name: string, type: number, size: number, location: number }} AttributeInfo
 * @typedef {{ program: WebGLProgram, uniforms: Map<string, UniformInfo>,
 *   attributes: Map<string, AttributeInfo>, varyings: string[], key: string }} ProgramInfo
 * @typedef {{ ok: true, info: ProgramInfo, diagnostics: Diagnostic[] } |
 *   { ok: false, diagnostics: Diagnostic[] }} ProgramResult
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {number} type
 * @param {AssembledSource} src
 * @param {string} file
 */
function compile(gl, type, src, file) {
  const shader = /** @type {WebGLShader} */ (gl.createShader(type));
  gl.shaderSource(shader, src.code);
  gl.compileShader(shader);
  const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS);
  const log = gl.getShaderInfoLog(shader) || '';
  const diagnostics = parseCompileLog(log, src.origins, file);
  if (!ok && !diagnostics.some((d) => d.severity === 'error')) {
    diagnostics.push({ file, line: 0, severity: 'error', message: 'compilation failed' });
  }
  if (!ok && gl.isContextLost()) {
    diagnostics.push({ file, line: 0, severity: 'error', message: 'the WebGL context is lost' });
  }
  return { shader, ok, diagnostics };
}

/**
 * Fixed attribute locations, bound before every link, so that one vertex array serves every program
 * (the lecture's names and the playground's/three.js-style names share slots).
 */
export const ATTRIBUTE_LOCATIONS = Object.freeze({
  vPosition: 0,
  vNormal: 1,
  vTexCoord: 2,
  vTangent: 3,
  vColor: 4,
  vPatch: 5,
});

/**
 * Compile and link. Never throws for bad GLSL: the result says what failed, where.
 * @param {WebGL2RenderingContext} gl
 * @param {{ vertex: AssembledSource, fragment: AssembledSource,
 *   vertexFile?: string, fragmentFile?: string }} sources
 * @returns {ProgramResult}
 */
export function createProgram(
  gl,
  { vertex, fragment, vertexFile = 'vertex', fragmentFile = 'fragment' },
) {
  const vs = compile(gl, gl.VERTEX_SHADER, vertex, vertexFile);
  const fs = compile(gl, gl.FRAGMENT_SHADER, fragment, fragmentFile);
  const diagnostics = [...vs.diagnostics, ...fs.diagnostics];
  if (!vs.ok || !fs.ok) {
    gl.deleteShader(vs.shader);
    gl.deleteShader(fs.shader);
    return { ok: false, diagnostics };
  }
  const program = /** @type {WebGLProgram} */ (gl.createProgram());
  gl.attachShader(program, vs.shader);
  gl.attachShader(program, fs.shader);
  for (const [name, loc] of Object.entries(ATTRIBUTE_LOCATIONS))
    gl.bindAttribLocation(program, loc, name);
  gl.linkProgram(program);
  gl.deleteShader(vs.shader);
  gl.deleteShader(fs.shader);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = (gl.getProgramInfoLog(program) || 'link failed').replace(/\0/g, '').trim();
    gl.deleteProgram(program);
    diagnostics.push({ file: 'link', line: 0, severity: 'error', message: log });
    return { ok: false, diagnostics };
  }
  return {
    ok: true,
    diagnostics,
    info: introspect(gl, program, vertex, `${vertex.key}||${fragment.key}`),
  };
}

/** Varyings the vertex stage writes, read from its source (GL has no query for ES 1.00 varyings). */
function declaredVaryings(/** @type {string} */ code) {
  const out = [];
  const re = /^\s*(?:varying|out)\s+(?:(?:highp|mediump|lowp|flat|smooth)\s+)*\w+\s+([^;]+);/gm;
  for (let m; (m = re.exec(code));) {
    for (const part of m[1].split(',')) out.push(part.trim().replace(/\[.*$/, ''));
  }
  return out;
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {WebGLProgram} program
 * @param {AssembledSource} vertex
 * @param {string} key
 * @returns {ProgramInfo}
 */
function introspect(gl, program, vertex, key) {
  const uniforms = new Map();
  const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; i++) {
    const u = /** @type {WebGLActiveInfo} */ (gl.getActiveUniform(program, i));
    const name = u.name.replace(/\[0\]$/, '');
    const location = /** @type {WebGLUniformLocation} */ (gl.getUniformLocation(program, u.name));
    uniforms.set(name, {
      name,
      type: u.type,
      size: u.size,
      location,
      set: makeSetter(gl, u, location),
    });
  }
  const attributes = new Map();
  const na = gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES);
  for (let i = 0; i < na; i++) {
    const a = /** @type {WebGLActiveInfo} */ (gl.getActiveAttrib(program, i));
    attributes.set(a.name, {
      name: a.name,
      type: a.type,
      size: a.size,
      location: gl.getAttribLocation(program, a.name),
    });
  }
  return { program, uniforms, attributes, varyings: declaredVaryings(vertex.code), key };
}

// GL type -> [components, kind] ; kind: f float vector, i int vector, m matrix
const GL = {
  FLOAT: 0x1406,
  FLOAT_VEC2: 0x8b50,
  FLOAT_VEC3: 0x8b51,
  FLOAT_VEC4: 0x8b52,
  INT: 0x1404,
  INT_VEC2: 0x8b53,
  INT_VEC3: 0x8b54,
  INT_VEC4: 0x8b55,
  BOOL: 0x8b56,
  BOOL_VEC2: 0x8b57,
  BOOL_VEC3: 0x8b58,
  BOOL_VEC4: 0x8b59,
  FLOAT_MAT2: 0x8b5a,
  FLOAT_MAT3: 0x8b5b,
  FLOAT_MAT4: 0x8b5c,
  SAMPLER_2D: 0x8b5e,
  SAMPLER_CUBE: 0x8b60,
};
export const GL_TYPES = GL;

/** @type {Record<number, { n: number, call: string, matrix?: boolean, int?: boolean }>} */
const TYPE_TABLE = {
  [GL.FLOAT]: { n: 1, call: 'uniform1fv' },
  [GL.FLOAT_VEC2]: { n: 2, call: 'uniform2fv' },
  [GL.FLOAT_VEC3]: { n: 3, call: 'uniform3fv' },
  [GL.FLOAT_VEC4]: { n: 4, call: 'uniform4fv' },
  [GL.INT]: { n: 1, call: 'uniform1iv', int: true },
  [GL.INT_VEC2]: { n: 2, call: 'uniform2iv', int: true },
  [GL.INT_VEC3]: { n: 3, call: 'uniform3iv', int: true },
  [GL.INT_VEC4]: { n: 4, call: 'uniform4iv', int: true },
  [GL.BOOL]: { n: 1, call: 'uniform1iv', int: true },
  [GL.BOOL_VEC2]: { n: 2, call: 'uniform2iv', int: true },
  [GL.BOOL_VEC3]: { n: 3, call: 'uniform3iv', int: true },
  [GL.BOOL_VEC4]: { n: 4, call: 'uniform4iv', int: true },
  [GL.FLOAT_MAT2]: { n: 4, call: 'uniformMatrix2fv', matrix: true },
  [GL.FLOAT_MAT3]: { n: 9, call: 'uniformMatrix3fv', matrix: true },
  [GL.FLOAT_MAT4]: { n: 16, call: 'uniformMatrix4fv', matrix: true },
  [GL.SAMPLER_2D]: { n: 1, call: 'uniform1iv', int: true },
  [GL.SAMPLER_CUBE]: { n: 1, call: 'uniform1iv', int: true },
};

/**
 * A setter for one uniform that keeps the last value and skips the GL call when it is unchanged.
 * Accepts a number (scalars) or any array-like of the right length (arrays: size * n).
 * @param {WebGL2RenderingContext} gl
 * @param {WebGLActiveInfo} u
 * @param {WebGLUniformLocation} location
 */
function makeSetter(gl, u, location) {
  const entry = TYPE_TABLE[u.type];
  if (!entry) return () => {};
  const len = entry.n * u.size;
  const cache = entry.int ? new Int32Array(len) : new Float32Array(len);
  let primed = false;
  const fn = /** @type {any} */ (gl)[entry.call].bind(gl);
  return (/** @type {number|ArrayLike<number>|boolean} */ v) => {
    let changed = !primed;
    // Compare after the store, so that the cache's own rounding (float32, int32) decides.
    if (typeof v === 'number' || typeof v === 'boolean') {
      const old = cache[0];
      cache[0] = Number(v);
      if (cache[0] !== old) changed = true;
    } else {
      const m = Math.min(len, v.length);
      for (let i = 0; i < m; i++) {
        const old = cache[i];
        cache[i] = v[i];
        if (cache[i] !== old) changed = true;
      }
    }
    if (!changed) return;
    primed = true;
    if (entry.matrix) fn(location, false, cache);
    else fn(location, cache);
  };
}

/**
 * Set the uniforms named in `values` that the program has; others are ignored (the compiler may
 * remove an unused uniform).
 * @param {ProgramInfo} info
 * @param {Record<string, any>} values
 */
export function setUniforms(info, values) {
  for (const name in values) {
    const u = info.uniforms.get(name);
    if (u) {
      u.driven = true;
      u.set(values[name]);
    }
  }
}
