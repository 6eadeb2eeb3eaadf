/**
 * Area-weighted vertex normals through a WebAssembly SIMD kernel (wasm/normals.wat): the same
 * result as normals.js `vertexNormals(..., { weighting: 'area' })` to float32 rounding, several
 * times faster on large meshes. Falls back to null where WebAssembly SIMD is missing.
 *
 * Indices must be below the vertex count (as for any index buffer); the kernel works in its own
 * memory, so bad indices can only spoil this result.
 */
import { NORMALS_WASM_BASE64 } from './wasm/normals-wasm.js';

/** @type {{ exports: any, memory: WebAssembly.Memory }|null|false} */
let kernel = null;

function decode(/** @type {string} */ b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** The instantiated kernel, or null where WebAssembly (SIMD) is not available. */
export function wasmKernel() {
  if (kernel === null) {
    try {
      const mod = new WebAssembly.Module(decode(NORMALS_WASM_BASE64));
      const inst = new WebAssembly.Instance(mod, {});
      kernel = {
        exports: inst.exports,
        memory: /** @type {WebAssembly.Memory} */ (inst.exports.memory),
      };
    } catch {
      kernel = false;
    }
  }
  return kernel || null;
}

const align16 = (/** @type {number} */ n) => (n + 15) & ~15;

/**
 * @param {Float32Array} positions
 * @param {Uint16Array|Uint32Array} indices
 * @param {Float32Array} [out]
 * @returns {Float32Array|null} null when the kernel is not available
 */
export function areaVertexNormalsWasm(positions, indices, out) {
  const k = wasmKernel();
  if (!k) return null;
  const nv = positions.length / 3;
  const ni = indices.length - (indices.length % 3);
  const posOff = align16(ni * 4);
  const accOff = align16(posOff + nv * 12 + 16);
  const outOff = accOff + nv * 16;
  const need = outOff + nv * 12;
  const have = k.memory.buffer.byteLength;
  if (need > have) k.memory.grow(Math.ceil((need - have) / 65536));
  const buf = k.memory.buffer;
  new Uint32Array(buf, 0, ni).set(ni === indices.length ? indices : indices.subarray(0, ni));
  new Float32Array(buf, posOff, nv * 3).set(positions);
  new Float32Array(buf, accOff, nv * 4).fill(0);
  k.exports.accumulate(0, ni, posOff, accOff);
  k.exports.normalize(accOff, nv, outOff);
  const result = out ?? new Float32Array(nv * 3);
  result.set(new Float32Array(buf, outOff, nv * 3));
  return result;
}
