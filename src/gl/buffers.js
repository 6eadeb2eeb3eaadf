/**
 * Upload any indexed mesh into one interleaved vertex buffer and vertex arrays, at the fixed
 * attribute locations of program.js. Indices are 16-bit where they fit: below 65536 vertices
 * directly, above in runs of triangles that stay within a window of 65536 vertices (one draw
 * each, the attributes offset to the window), which is the case of meshes built piece by piece
 * (the teapot's patches); 32-bit otherwise.
 */
import { ATTRIBUTE_LOCATIONS } from './program.js';

/**
 * @typedef {{ positions: Float32Array, normals?: Float32Array, uvs?: Float32Array,
 *   tangents?: Float32Array, colors?: Float32Array, patchCoords?: Float32Array,
 *   indices?: Uint16Array|Uint32Array, primitive?: 'triangles'|'lines' }} Mesh
 *   primitive: how the vertices (or indices) are read, triangles by default; patchCoords: (u, v,
 *   patch index) a vertex, for normals evaluated per fragment from a Bézier patch (PATCH_NORMALS)
 * @typedef {{ vao: WebGLVertexArrayObject, count: number, offset: number }} GpuPart  offset in bytes
 * @typedef {{ parts: GpuPart[], vao: WebGLVertexArrayObject, buffers: WebGLBuffer[], count: number,
 *   indexType: number|null, mode: number, bytes: number, attributes: string[],
 *   dispose: () => void }} GpuMesh  bytes: on the GPU (vertices and indices); attributes: uploaded
 */

const LAYOUT = /** @type {const} */ ([
  ['positions', 3, ATTRIBUTE_LOCATIONS.vPosition],
  ['normals', 3, ATTRIBUTE_LOCATIONS.vNormal],
  ['uvs', 2, ATTRIBUTE_LOCATIONS.vTexCoord],
  ['tangents', 4, ATTRIBUTE_LOCATIONS.vTangent],
  ['colors', 4, ATTRIBUTE_LOCATIONS.vColor],
  ['patchCoords', 3, ATTRIBUTE_LOCATIONS.vPatch],
]);

/**
 * Interleave the mesh's attributes (only those present and wanted) into one Float32Array.
 * Pure.
 * @param {Mesh} mesh
 * @param {string[]} [want] attribute names to keep (default: all present)
 */
function interleave(mesh, want) {
  const parts = LAYOUT.filter(([k]) => mesh[k] && (!want || want.includes(k)));
  const n = mesh.positions.length / 3;
  const stride = parts.reduce((s, [, c]) => s + c, 0);
  const data = new Float32Array(n * stride);
  let offset = 0;
  const attribs = [];
  for (const [k, c, loc] of parts) {
    const src = /** @type {Float32Array} */ (mesh[k]);
    for (let v = 0; v < n; v++) {
      for (let j = 0; j < c; j++) data[v * stride + offset + j] = src[v * c + j];
    }
    attribs.push({ name: k, components: c, location: loc, offset: offset * 4 });
    offset += c;
  }
  return { data, stride: stride * 4, attribs, vertexCount: n };
}

/**
 * Split the triangles, in order, into runs whose vertices all fall in one window of 65536, so
 * that each run can be drawn with 16-bit indices rebased to the window's first vertex. Returns
 * null when that would take more than `maxParts` runs (a mesh whose triangles jump around).
 * Pure, exported for tests.
 * @param {ArrayLike<number>} indices
 * @param {number} [maxParts]
 * @returns {{ base: number, first: number, count: number }[]|null}  first/count in indices
 */
export function splitFor16Bit(indices, maxParts = 8) {
  const parts = [];
  let lo = Infinity;
  let hi = -Infinity;
  let first = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t];
    const b = indices[t + 1];
    const c = indices[t + 2];
    const nlo = Math.min(lo, a, b, c);
    const nhi = Math.max(hi, a, b, c);
    if (nhi - nlo < 65536) {
      lo = nlo;
      hi = nhi;
      continue;
    }
    parts.push({ base: lo, first, count: t - first });
    if (parts.length >= maxParts) return null;
    first = t;
    lo = Math.min(a, b, c);
    hi = Math.max(a, b, c);
  }
  if (indices.length > first) parts.push({ base: lo, first, count: indices.length - first });
  return parts;
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {Mesh} mesh
 * @param {{ attributes?: string[], mode?: number }} [opts]
 * @returns {GpuMesh}
 */
export function uploadMesh(gl, mesh, { attributes, mode } = {}) {
  const { data, stride, attribs, vertexCount } = interleave(mesh, attributes);
  // The element-array binding belongs to the bound vertex array: with one bound, binding the
  // index buffer below would attach it to that array (another mesh's). Leaves none bound.
  gl.bindVertexArray(null);
  const vbo = /** @type {WebGLBuffer} */ (gl.createBuffer());
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
  const buffers = [vbo];
  /** One vertex array whose attributes start at vertex `base`. */
  const vertexArray = (/** @type {number} */ base, /** @type {WebGLBuffer|null} */ ibo) => {
    const vao = /** @type {WebGLVertexArrayObject} */ (gl.createVertexArray());
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    for (const a of attribs) {
      gl.enableVertexAttribArray(a.location);
      gl.vertexAttribPointer(
        a.location,
        a.components,
        gl.FLOAT,
        false,
        stride,
        base * stride + a.offset,
      );
    }
    if (ibo) gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
    gl.bindVertexArray(null);
    return vao;
  };
  /** @type {GpuPart[]} */
  const parts = [];
  let indexType = null;
  let bytes = data.byteLength;
  if (!mesh.indices) {
    parts.push({ vao: vertexArray(0, null), count: vertexCount, offset: 0 });
  } else {
    const src = mesh.indices;
    // 16-bit indices where they fit: directly below 65536 vertices, else per window of 65536.
    const split =
      vertexCount <= 65536 ? [{ base: 0, first: 0, count: src.length }] : splitFor16Bit(src);
    const ibo = /** @type {WebGLBuffer} */ (gl.createBuffer());
    buffers.push(ibo);
    if (split) {
      const idx = new Uint16Array(src.length);
      for (const p of split)
        for (let i = p.first; i < p.first + p.count; i++) idx[i] = src[i] - p.base;
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
      bytes += idx.byteLength;
      indexType = gl.UNSIGNED_SHORT;
      for (const p of split)
        parts.push({ vao: vertexArray(p.base, ibo), count: p.count, offset: p.first * 2 });
    } else {
      const idx = src instanceof Uint32Array ? src : Uint32Array.from(src);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
      bytes += idx.byteLength;
      indexType = gl.UNSIGNED_INT;
      parts.push({ vao: vertexArray(0, ibo), count: idx.length, offset: 0 });
    }
  }
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  return {
    parts,
    vao: parts[0].vao,
    buffers,
    count: parts.reduce((s, p) => s + p.count, 0),
    indexType,
    mode: mode ?? (mesh.primitive === 'lines' ? gl.LINES : gl.TRIANGLES),
    bytes,
    attributes: attribs.map((a) => a.name),
    dispose() {
      for (const p of parts) gl.deleteVertexArray(p.vao);
      for (const b of buffers) gl.deleteBuffer(b);
    },
  };
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {GpuMesh} m
 */
export function drawMesh(gl, m) {
  const parts = m.parts;
  for (let i = 0; i < parts.length; i++) {
    const p = parts[i];
    gl.bindVertexArray(p.vao);
    if (m.indexType !== null) gl.drawElements(m.mode, p.count, m.indexType, p.offset);
    else gl.drawArrays(m.mode, 0, p.count);
  }
  gl.bindVertexArray(null);
}
