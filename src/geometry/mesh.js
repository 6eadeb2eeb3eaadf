/**
 * Indexed triangle meshes (slides "Triângulos" and "Indexação de triângulos"):
 * `verts` (positions, 3 floats a vertex) + `tInd` (indices, 3 a triangle).
 *
 * @typedef {{ positions: Float32Array, indices: Uint16Array|Uint32Array, normals?: Float32Array,
 *   uvs?: Float32Array, tangents?: Float32Array }} IndexedMesh
 */

/** Smallest index array type for `vertexCount` vertices. */
function indexArray(/** @type {number} */ length, /** @type {number} */ vertexCount) {
  return vertexCount <= 65536 ? new Uint16Array(length) : new Uint32Array(length);
}

/**
 * Weld a triangle list into verts + tInd: positions closer than `tolerance` (per coordinate, on a
 * grid of that size, neighbouring cells included) become one vertex. The first position seen
 * stands for its group. tolerance 0 welds only bit-equal positions.
 * @param {ArrayLike<number>|number[][][]} tris  9 numbers a triangle, or tris[i][k] = [x, y, z]
 * @param {{ tolerance?: number }} [opts]
 * @returns {IndexedMesh}
 */
export function weld(tris, { tolerance = 1e-6 } = {}) {
  const flat =
    Array.isArray(tris) && Array.isArray(tris[0])
      ? /** @type {number[][][]} */ (tris).flat(2)
      : /** @type {ArrayLike<number>} */ (tris);
  const n = Math.floor(flat.length / 3);
  // A hash table of grid cells (typed arrays, chained by vertex): bucket -> first vertex, and
  // next[v] -> the next vertex in v's bucket. Cells that share a bucket are only extra candidates:
  // the distance test decides. Cell coordinates wrap to 32 bits for hashing (positions of 1e6 at a
  // tolerance of 1e-6 are 1e12 cells), which again only adds candidates.
  let size = 16;
  while (size < 2 * n) size *= 2;
  const mask = size - 1;
  const head = new Int32Array(size).fill(-1);
  const next = new Int32Array(Math.max(1, n));
  const out = new Float64Array(n * 3);
  const indices = new Uint32Array(n);
  const inv = tolerance > 0 ? 1 / tolerance : 0;
  const bits = new Float32Array(3);
  const bitsU = new Uint32Array(bits.buffer);
  const hash = (/** @type {number} */ a, /** @type {number} */ b, /** @type {number} */ c) =>
    (Math.imul(a | 0, 73856093) ^ Math.imul(b | 0, 19349663) ^ Math.imul(c | 0, 83492791)) & mask;
  let nv = 0;
  for (let i = 0; i < n; i++) {
    const x = flat[i * 3];
    const y = flat[i * 3 + 1];
    const z = flat[i * 3 + 2];
    let found = -1;
    let home;
    if (tolerance > 0) {
      const cx = Math.floor(x * inv);
      const cy = Math.floor(y * inv);
      const cz = Math.floor(z * inv);
      home = hash(cx, cy, cz);
      search: for (let dx = -1; dx <= 1; dx++) {
        for (let dy = -1; dy <= 1; dy++) {
          for (let dz = -1; dz <= 1; dz++) {
            for (let v = head[hash(cx + dx, cy + dy, cz + dz)]; v >= 0; v = next[v]) {
              if (
                Math.abs(out[v * 3] - x) <= tolerance &&
                Math.abs(out[v * 3 + 1] - y) <= tolerance &&
                Math.abs(out[v * 3 + 2] - z) <= tolerance
              ) {
                found = v;
                break search;
              }
            }
          }
        }
      }
    } else {
      // Bit-equal positions (as float32, what the mesh stores) share a vertex.
      bits[0] = x + 0; // -0 and 0 are equal: one bucket
      bits[1] = y + 0;
      bits[2] = z + 0;
      home = hash(bitsU[0], bitsU[1], bitsU[2]);
      for (let v = head[home]; v >= 0; v = next[v]) {
        if (out[v * 3] === x && out[v * 3 + 1] === y && out[v * 3 + 2] === z) {
          found = v;
          break;
        }
      }
    }
    if (found < 0) {
      found = nv++;
      out[found * 3] = x;
      out[found * 3 + 1] = y;
      out[found * 3 + 2] = z;
      next[found] = head[home];
      head[home] = found;
    }
    indices[i] = found;
  }
  const idx = indexArray(n, nv);
  idx.set(indices);
  return { positions: Float32Array.from(out.subarray(0, nv * 3)), indices: idx };
}

/**
 * Back to a triangle list: 9 floats a triangle.
 * @param {IndexedMesh} mesh
 */
export function unweld(mesh) {
  const { positions: p, indices: t } = mesh;
  const out = new Float32Array(t.length * 3);
  for (let i = 0; i < t.length; i++) {
    out[i * 3] = p[t[i] * 3];
    out[i * 3 + 1] = p[t[i] * 3 + 1];
    out[i * 3 + 2] = p[t[i] * 3 + 2];
  }
  return out;
}

/**
 * Bytes each layout takes for positions only (float32), as on the slides.
 * @param {number} triangles
 * @param {number} vertices
 */
export function layoutBytes(triangles, vertices) {
  const indexBytes = vertices <= 65536 ? 2 : 4;
  return {
    triangleList: triangles * 3 * 3 * 4,
    indexed: vertices * 3 * 4 + triangles * 3 * indexBytes,
    indexBytes,
  };
}

/**
 * Drop triangles that repeat a vertex (what welding a grid's pole rows leaves).
 * @param {Uint16Array|Uint32Array} indices
 * @returns {Uint16Array|Uint32Array}
 */
export function dropDegenerate(indices) {
  const keep = [];
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t];
    const b = indices[t + 1];
    const c = indices[t + 2];
    if (a !== b && b !== c && a !== c) keep.push(a, b, c);
  }
  return indices instanceof Uint16Array ? Uint16Array.from(keep) : Uint32Array.from(keep);
}

/**
 * Centre and scale positions in place so that the mesh fits a sphere of `radius`.
 * @param {Float32Array} p @param {number} [radius]
 */
export function fitToSphere(p, radius = 1) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], p[i + k]);
      hi[k] = Math.max(hi[k], p[i + k]);
    }
  }
  const c = lo.map((l, k) => (l + hi[k]) / 2);
  let r = 0;
  for (let i = 0; i < p.length; i += 3)
    r = Math.max(r, Math.hypot(p[i] - c[0], p[i + 1] - c[1], p[i + 2] - c[2]));
  const s = r > 0 ? radius / r : 1;
  for (let i = 0; i < p.length; i += 3)
    for (let k = 0; k < 3; k++) p[i + k] = (p[i + k] - c[k]) * s;
  return p;
}

/**
 * Weld an indexed mesh's vertices by position (seams, poles, patch borders): `map` sends each
 * input vertex to its welded one; triangles that then repeat a vertex are dropped.
 * @param {Float32Array} positions @param {ArrayLike<number>} indices @param {number} [tolerance]
 */
export function weldIndexed(positions, indices, tolerance = 1e-5) {
  const { positions: wp, indices: map } = weld(positions, { tolerance });
  const wi = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) wi[i] = map[indices[i]];
  return { positions: wp, indices: dropDegenerate(wi), map };
}

/** Floats a vertex of each per-vertex array of a mesh (the widths buffers.js uploads). */
const VERTEX_WIDTHS = /** @type {const} */ ({ positions: 3, normals: 3, uvs: 2, tangents: 4 });

/**
 * Renumber the vertices in the order the triangles first use them: indices rewritten and the
 * per-vertex arrays (positions, normals, uvs, tangents) permuted, in place; unused vertices go
 * last. The triangles themselves do not change. Vertices used close together in the index stream
 * get close numbers, so a direct-mapped post-transform cache keyed by the index's low bits
 * (SwiftShader's, see vertexCache.js) sees no collisions among them, and vertex fetches walk the
 * buffer forwards.
 * @template {IndexedMesh} M
 * @param {M} mesh
 * @returns {M}
 */
export function renumberByFirstUse(mesh) {
  const idx = mesh.indices;
  const nv = mesh.positions.length / 3;
  const newOf = new Int32Array(nv).fill(-1);
  let next = 0;
  for (let i = 0; i < idx.length; i++) {
    const v = idx[i];
    if (newOf[v] < 0) newOf[v] = next++;
    idx[i] = newOf[v];
  }
  for (let v = 0; v < nv; v++) if (newOf[v] < 0) newOf[v] = next++;
  for (const [name, w] of Object.entries(VERTEX_WIDTHS)) {
    const src = /** @type {Float32Array|undefined} */ (
      mesh[/** @type {keyof IndexedMesh} */ (name)]
    );
    if (!src) continue;
    const copy = src.slice();
    for (let v = 0; v < nv; v++)
      for (let c = 0; c < w; c++) src[newOf[v] * w + c] = copy[v * w + c];
  }
  return mesh;
}
