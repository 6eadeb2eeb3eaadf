/**
 * Area-weighted vertex normals through a WebAssembly SIMD kernel (wasm/normals.wat): the same
 * result as normals.js `vertexNormals(..., { weighting: 'area' })` to float32 rounding, several
 * times faster on large meshes. Everything returns null where WebAssembly SIMD is missing.
 *
 * Two ways in:
 * - `createNormalsWorkspace`: the mesh lives in the kernel's own memory (typed-array views the
 *   caller fills, or keeps deforming, in place); `compute()` touches only the bytes the work needs
 *   (indices and positions read, normals written, plus the kernel's accumulator) and allocates
 *   nothing, so it can run every frame;
 * - `areaVertexNormalsWasm`: for meshes in ordinary typed arrays, copied into a shared workspace
 *   and the normals copied out (the copies cost about as much as the kernel itself).
 *
 * Indices must be below the vertex count (as for any index buffer). Each workspace has a memory of
 * its own, so bad indices can only spoil what is in that memory (addresses wrap at 32 bits: the
 * result, even the positions and indices) or trap in the kernel; the calls after a trapped one, or
 * after indices past their vertex count, are still right (tests/unit/normals-wasm.test.js).
 */
import { NORMALS_WASM_BASE64 } from './wasm/normals-wasm.js';

/** @type {WebAssembly.Module|null|false} */
let compiled = null;

function decode(/** @type {string} */ b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** The compiled kernel, or null where WebAssembly (SIMD) is not available. */
export function wasmKernel() {
  if (compiled === null) {
    try {
      compiled = new WebAssembly.Module(decode(NORMALS_WASM_BASE64));
    } catch {
      compiled = false;
    }
  }
  return compiled || null;
}

const align16 = (/** @type {number} */ n) => (n + 15) & ~15;

/**
 * @typedef {object} NormalsWorkspace
 * @property {number} maxVertices
 * @property {number} maxIndices
 * @property {Uint32Array} indices  maxIndices entries, in the kernel's memory
 * @property {Float32Array} positions  3 floats a vertex, in the kernel's memory
 * @property {Float32Array} normals  3 floats a vertex: compute()'s output
 * @property {(vertexCount?: number, indexCount?: number) => Float32Array} compute  area-weighted
 *   unit normals of the first vertexCount positions over the first indexCount indices (default:
 *   all) into `normals`, which it returns; zero or non-finite sums give (0, 0, 1)
 */

/**
 * A mesh of up to `maxVertices` vertices and `maxIndices` indices in the kernel's memory.
 * Layout: positions (3 x f32) at address 0, where the kernel finds a position at index * 12 with
 * no base to add, then 16 bytes of padding (it reads a position as one 128-bit word); indices
 * (u32); accumulator (4 x f32 a vertex: each sum is one aligned 128-bit add; at the 12-byte stride
 * neighbouring sums would overlap and defeat store forwarding); normals (3 x f32 a vertex).
 * @param {number} maxVertices
 * @param {number} maxIndices
 * @returns {NormalsWorkspace|null}
 */
export function createNormalsWorkspace(maxVertices, maxIndices) {
  const mod = wasmKernel();
  if (!mod) return null;
  const inst = new WebAssembly.Instance(mod, {});
  const k =
    /** @type {{ memory: WebAssembly.Memory, accumulate: Function, normalize: Function }} */ (
      /** @type {unknown} */ (inst.exports)
    );
  const idxOff = align16(maxVertices * 12 + 16);
  const accOff = align16(idxOff + maxIndices * 4);
  const outOff = accOff + maxVertices * 16;
  const need = outOff + maxVertices * 12;
  const have = k.memory.buffer.byteLength;
  if (need > have) k.memory.grow(Math.ceil((need - have) / 65536));
  const buf = k.memory.buffer;
  const acc = new Float32Array(buf, accOff, maxVertices * 4);
  const normals = new Float32Array(buf, outOff, maxVertices * 3);
  // acc[0, zeroBelow) is known to be zero (a new memory is all zeros).
  let zeroBelow = maxVertices;
  return {
    maxVertices,
    maxIndices,
    indices: new Uint32Array(buf, idxOff, maxIndices),
    positions: new Float32Array(buf, 0, maxVertices * 3),
    normals,
    compute(vertexCount = maxVertices, indexCount = maxIndices) {
      const nv = Math.max(0, Math.min(maxVertices, vertexCount | 0));
      const ni = Math.max(0, Math.min(maxIndices, indexCount | 0));
      // normalize() leaves the sums it read at zero, so a run of calls at one vertex count never
      // clears the accumulator separately; slots past the last count may have been written by
      // out-of-range indices, so they are cleared when the count grows over them.
      if (nv > zeroBelow) acc.fill(0, zeroBelow * 4, nv * 4);
      zeroBelow = 0; // until normalize() has run
      k.accumulate(idxOff, ni - (ni % 3), accOff);
      k.normalize(accOff, nv, outOff);
      zeroBelow = nv;
      return normals;
    },
  };
}

/** @type {NormalsWorkspace|null} */
let shared = null;

/**
 * @param {Float32Array} positions
 * @param {Uint16Array|Uint32Array} indices
 * @param {Float32Array} [out]
 * @returns {Float32Array|null} null when the kernel is not available
 */
export function areaVertexNormalsWasm(positions, indices, out) {
  if (!wasmKernel()) return null;
  const nv = positions.length / 3;
  const ni = indices.length - (indices.length % 3);
  if (!shared || shared.maxVertices < nv || shared.maxIndices < ni) {
    // Grow geometrically, so that meshes growing a little at a time do not rebuild it each call.
    const grow = (/** @type {number} */ need, /** @type {number} */ had) =>
      Math.max(need, Math.ceil(had * 1.5));
    shared = /** @type {NormalsWorkspace} */ (
      createNormalsWorkspace(grow(nv, shared?.maxVertices ?? 0), grow(ni, shared?.maxIndices ?? 0))
    );
  }
  shared.indices.set(ni === indices.length ? indices : indices.subarray(0, ni));
  shared.positions.set(positions);
  const normals = shared.compute(nv, ni);
  const result = out ?? new Float32Array(nv * 3);
  result.set(normals.subarray(0, nv * 3));
  return result;
}
