/**
 * Upload any indexed mesh into one interleaved vertex buffer and a vertex array, at the fixed
 * attribute locations of program.js. 16-bit indices where the vertex count allows.
 */
import { ATTRIBUTE_LOCATIONS } from './program.js';

/**
 * @typedef {{ positions: Float32Array, normals?: Float32Array, uvs?: Float32Array,
 *   tangents?: Float32Array, indices?: Uint16Array|Uint32Array }} Mesh
 * @typedef {{ vao: WebGLVertexArrayObject, buffers: WebGLBuffer[], count: number,
 *   indexType: number|null, mode: number, dispose: () => void }} GpuMesh
 */

const LAYOUT = /** @type {const} */ ([
  ['positions', 3, ATTRIBUTE_LOCATIONS.vPosition],
  ['normals', 3, ATTRIBUTE_LOCATIONS.vNormal],
  ['uvs', 2, ATTRIBUTE_LOCATIONS.vTexCoord],
  ['tangents', 4, ATTRIBUTE_LOCATIONS.vTangent],
]);

/**
 * Interleave the mesh's attributes (only those present and wanted) into one Float32Array.
 * Pure, exported for tests.
 * @param {Mesh} mesh
 * @param {string[]} [want] attribute names to keep (default: all present)
 */
export function interleave(mesh, want) {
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
 * @param {WebGL2RenderingContext} gl
 * @param {Mesh} mesh
 * @param {{ attributes?: string[], mode?: number }} [opts]
 * @returns {GpuMesh}
 */
export function uploadMesh(gl, mesh, { attributes, mode } = {}) {
  const { data, stride, attribs, vertexCount } = interleave(mesh, attributes);
  const vao = /** @type {WebGLVertexArrayObject} */ (gl.createVertexArray());
  gl.bindVertexArray(vao);
  const vbo = /** @type {WebGLBuffer} */ (gl.createBuffer());
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
  for (const a of attribs) {
    gl.enableVertexAttribArray(a.location);
    gl.vertexAttribPointer(a.location, a.components, gl.FLOAT, false, stride, a.offset);
  }
  const buffers = [vbo];
  let count = vertexCount;
  let indexType = null;
  if (mesh.indices) {
    const small = vertexCount <= 65536;
    const idx =
      small && !(mesh.indices instanceof Uint16Array)
        ? Uint16Array.from(mesh.indices)
        : mesh.indices;
    const ibo = /** @type {WebGLBuffer} */ (gl.createBuffer());
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
    buffers.push(ibo);
    count = idx.length;
    indexType = idx instanceof Uint16Array ? gl.UNSIGNED_SHORT : gl.UNSIGNED_INT;
  }
  gl.bindVertexArray(null);
  return {
    vao,
    buffers,
    count,
    indexType,
    mode: mode ?? gl.TRIANGLES,
    dispose() {
      gl.deleteVertexArray(vao);
      for (const b of buffers) gl.deleteBuffer(b);
    },
  };
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {GpuMesh} m
 */
export function drawMesh(gl, m) {
  gl.bindVertexArray(m.vao);
  if (m.indexType !== null) gl.drawElements(m.mode, m.count, m.indexType, 0);
  else gl.drawArrays(m.mode, 0, m.count);
  gl.bindVertexArray(null);
}
