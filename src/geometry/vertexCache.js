/**
 * A model of SwiftShader's post-transform vertex cache, to measure how many vertex-shader runs an
 * index order costs on the browser the course (and its CI) renders with.
 *
 * Facts, from SwiftShader's sources (src/Device/VertexProcessor.hpp, src/Pipeline/VertexRoutine.cpp,
 * src/Device/Renderer.cpp):
 * - a draw is cut into batches of 128 triangles (128 / samples with multisampling), in order from
 *   the draw's first index; each batch's vertex task checks its indices one at a time;
 * - the cache is direct-mapped, 64 entries, slot = index & 63, tagged with the index, kept in the
 *   batch's pooled task data: cleared for a new draw, but a batch can find the entries of an
 *   earlier batch of the same draw. tests/probe/cache.js measures that (in `npm run bench`): batches
 *   that all walk the same 64 vertices take about half the time of batches with 64 vertices each
 *   of their own, so entries do carry over. This model starts every batch empty, the pessimistic
 *   case; `{ batch: Infinity }` gives the other bound (one cache for the whole draw);
 * - on a miss at index-stream position k the shader runs once, SIMD-wide (4 lanes), on the four
 *   stream entries k..k+3, whatever they are, and writes all four to the cache (k last, so it stays).
 * So a run costs the same whether its four lanes hold four new vertices or one: an order whose new
 * vertices follow each other in the stream needs up to four times fewer runs than one that brings
 * them in one at a time (parametric.js orders its grids that way).
 */

const SWIFTSHADER_CACHE = Object.freeze({ batch: 128, size: 64, lanes: 4 });

/**
 * Vertex-shader runs (each `lanes` wide) the index stream costs under the model.
 * @param {ArrayLike<number>} indices  a triangle list
 * @param {{ batch?: number, size?: number, lanes?: number }} [model]  size: a power of two
 * @returns {{ runs: number, runsPerTriangle: number, lanesPerVertex: number }}
 *   lanesPerVertex: shader lanes per distinct vertex (1 is the floor, 4 the worst when every run
 *   brings one new vertex)
 */
export function vertexShaderRuns(indices, model = {}) {
  const { batch, size, lanes } = { ...SWIFTSHADER_CACHE, ...model };
  const tag = new Float64Array(size);
  const mask = size - 1;
  const n = indices.length - (indices.length % 3);
  const distinct = new Set();
  let runs = 0;
  for (let b = 0; b < n; b += batch * 3) {
    tag.fill(-1);
    const end = Math.min(n, b + batch * 3);
    for (let k = b; k < end; k++) {
      const v = indices[k];
      distinct.add(v);
      if (tag[v & mask] === v) continue;
      runs++;
      // Lanes past the batch's end run on padding, not on the next batch's indices.
      for (let j = Math.min(lanes - 1, end - 1 - k); j >= 0; j--) {
        const w = indices[k + j];
        tag[w & mask] = w;
      }
    }
  }
  const triangles = n / 3;
  return {
    runs,
    runsPerTriangle: triangles ? runs / triangles : 0,
    lanesPerVertex: distinct.size ? (runs * lanes) / distinct.size : 0,
  };
}
