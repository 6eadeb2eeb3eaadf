/**
 * Cubic Bézier patches: Bernstein basis and its derivative, and the tensor-product patch
 * P(u, v) = sum_ij B_i(u) B_j(v) P_ij with its partials dP/du, dP/dv. Pure.
 */

/**
 * The four cubic Bernstein polynomials at t, and their derivatives.
 * @param {Float64Array|number[]} b @param {Float64Array|number[]} db @param {number} t
 */
export function bernstein3(b, db, t) {
  const s = 1 - t;
  b[0] = s * s * s;
  b[1] = 3 * t * s * s;
  b[2] = 3 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3 * s * s;
  db[1] = 3 * s * s - 6 * t * s;
  db[2] = 6 * t * s - 3 * t * t;
  db[3] = 3 * t * t;
}

const bu = new Float64Array(4);
const dbu = new Float64Array(4);
const bv = new Float64Array(4);
const dbv = new Float64Array(4);

/**
 * Evaluate a bicubic patch. Control point (row i, column j) is cp[(i * 4 + j)], rows along v,
 * columns along u: P(u, v) = sum_i sum_j B_i(v) B_j(u) cp[i][j].
 * @param {ArrayLike<number>} points  all control points, 3 floats each
 * @param {ArrayLike<number>} patch  16 indices into points
 * @param {number} u @param {number} v
 * @param {Float64Array} [pos] @param {Float64Array} [du] @param {Float64Array} [dv]
 */
export function evalPatch(points, patch, u, v, pos, du, dv) {
  bernstein3(bu, dbu, u);
  bernstein3(bv, dbv, v);
  for (let k = 0; k < 3; k++) {
    let p = 0;
    let pu = 0;
    let pv = 0;
    for (let i = 0; i < 4; i++) {
      for (let j = 0; j < 4; j++) {
        const c = points[patch[i * 4 + j] * 3 + k];
        p += bv[i] * bu[j] * c;
        pu += bv[i] * dbu[j] * c;
        pv += dbv[i] * bu[j] * c;
      }
    }
    if (pos) pos[k] = p;
    if (du) du[k] = pu;
    if (dv) dv[k] = pv;
  }
}
