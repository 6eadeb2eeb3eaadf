/**
 * Consistent orientation (slide "Orientação consistente"): neighbouring triangles agree when every
 * interior edge is traversed in opposite directions by its two triangles. `orient` repairs by
 * flipping across shared edges (breadth-first over each connected piece) and reports what cannot be
 * made consistent: a non-orientable surface (Möbius strip, Klein bottle) and non-manifold edges
 * (shared by more than two triangles). "Caution: not always possible."
 */

/**
 * Undirected edge key -> list of [triangle, direction] (+1 when the triangle runs a -> b with
 * a < b, -1 otherwise).
 * @param {ArrayLike<number>} indices
 */
function edgeMap(indices) {
  /** @type {Map<number, number[]>} */
  const edges = new Map();
  const nt = indices.length / 3;
  let maxV = 0;
  for (let i = 0; i < indices.length; i++) if (indices[i] > maxV) maxV = indices[i];
  const stride = maxV + 1;
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const a = indices[t * 3 + k];
      const b = indices[t * 3 + ((k + 1) % 3)];
      if (a === b) continue; // degenerate edge
      const key = a < b ? a * stride + b : b * stride + a;
      const list = edges.get(key);
      const entry = [t, a < b ? 1 : -1];
      if (list) list.push(...entry);
      else edges.set(key, entry);
    }
  }
  return edges;
}

/**
 * @typedef {{ consistent: boolean, inconsistentEdges: number, boundaryEdges: number,
 *   nonManifoldEdges: number, interiorEdges: number }} OrientationReport
 */

/**
 * @param {ArrayLike<number>} indices
 * @returns {OrientationReport}
 */
export function checkOrientation(indices) {
  let inconsistentEdges = 0;
  let boundaryEdges = 0;
  let nonManifoldEdges = 0;
  let interiorEdges = 0;
  for (const list of edgeMap(indices).values()) {
    const uses = list.length / 2;
    if (uses === 1) boundaryEdges++;
    else if (uses > 2) nonManifoldEdges++;
    else {
      interiorEdges++;
      if (list[1] === list[3]) inconsistentEdges++;
    }
  }
  return {
    consistent: inconsistentEdges === 0,
    inconsistentEdges,
    boundaryEdges,
    nonManifoldEdges,
    interiorEdges,
  };
}

/**
 * Repair the orientation: the first triangle of each connected piece keeps its winding, and every
 * neighbour across a manifold edge is flipped to agree. Non-manifold edges are not crossed.
 * `conflicts` counts the edges still inconsistent afterwards (0 unless the piece is non-orientable).
 * @param {Uint16Array|Uint32Array} indices  not modified
 * @param {ArrayLike<number>} [positions]  when given, a closed result is turned to face outwards
 * @returns {{ indices: Uint16Array|Uint32Array, flipped: number, orientable: boolean,
 *   components: number, conflicts: number, nonManifoldEdges: number }}
 */
export function orient(indices, positions) {
  const nt = indices.length / 3;
  const out = /** @type {Uint16Array|Uint32Array} */ (indices.slice());
  const edges = edgeMap(indices);
  // Adjacency: for each triangle, [neighbour, sameDirection(1|0)] over manifold edges.
  /** @type {number[][]} */
  const adj = Array.from({ length: nt }, () => []);
  let nonManifoldEdges = 0;
  for (const list of edges.values()) {
    if (list.length === 4) {
      const [t0, d0, t1, d1] = list;
      const same = d0 === d1 ? 1 : 0;
      adj[t0].push(t1, same);
      adj[t1].push(t0, same);
    } else if (list.length > 4) nonManifoldEdges++;
  }
  const flip = new Int8Array(nt).fill(-1); // -1 unvisited, 0 keep, 1 flip
  let components = 0;
  let conflicts = 0;
  const queue = new Int32Array(nt);
  for (let s = 0; s < nt; s++) {
    if (flip[s] >= 0) continue;
    components++;
    flip[s] = 0;
    let head = 0;
    let tail = 0;
    queue[tail++] = s;
    while (head < tail) {
      const t = queue[head++];
      const a = adj[t];
      for (let i = 0; i < a.length; i += 2) {
        const nb = a[i];
        // Agree when the two run the shared edge in opposite directions after flipping.
        const want = a[i + 1] ? 1 - flip[t] : flip[t];
        if (flip[nb] < 0) {
          flip[nb] = want;
          queue[tail++] = nb;
        } else if (flip[nb] !== want) conflicts++;
      }
    }
  }
  let flipped = 0;
  for (let t = 0; t < nt; t++) {
    if (flip[t] === 1) {
      flipped++;
      flipTriangle(out, t);
    }
  }
  // A closed piece (no boundary) should face outwards: if its signed volume is negative, flip it.
  if (positions && conflicts === 0) {
    const report = checkOrientation(out);
    if (report.boundaryEdges === 0 && signedVolume(positions, out) < 0) {
      for (let t = 0; t < nt; t++) flipTriangle(out, t);
      flipped = nt - flipped;
    }
  }
  const remaining = conflicts ? checkOrientation(out).inconsistentEdges : 0;
  return {
    indices: out,
    flipped,
    orientable: conflicts === 0,
    components,
    conflicts: remaining,
    nonManifoldEdges,
  };
}

/** @param {Uint16Array|Uint32Array} idx @param {number} t */
function flipTriangle(idx, t) {
  const tmp = idx[t * 3 + 1];
  idx[t * 3 + 1] = idx[t * 3 + 2];
  idx[t * 3 + 2] = tmp;
}

/**
 * Signed volume enclosed by a closed mesh (positive when counter-clockwise seen from outside).
 * @param {ArrayLike<number>} p
 * @param {ArrayLike<number>} idx
 */
export function signedVolume(p, idx) {
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3;
    const b = idx[t + 1] * 3;
    const c = idx[t + 2] * 3;
    v +=
      p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) -
      p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
      p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
  }
  return v / 6;
}
