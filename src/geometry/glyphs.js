/**
 * A field of supertoroid glyphs driven by a synthetic tensor field, after the lecture's DT-MRI
 * figure ("campo supertorial"): at each grid point a symmetric 3x3 tensor with eigenvalues
 * l1 >= l2 >= l3 and principal direction e1; the glyph is a supertoroid whose axis follows e1,
 * scaled by the eigenvalues, with sharper exponents where the field is more anisotropic (the
 * linear-anisotropy measure cl = (l1 - l2) / l1).
 */
import { tessellate } from './parametric.js';
import { supertoroid } from './surfaces.js';

/**
 * The synthetic field: fibres curling around the centre, anisotropy growing outwards.
 * @param {number} x in [-1, 1] @param {number} y in [-1, 1]
 */
function syntheticTensor(x, y) {
  const r = Math.min(1, Math.hypot(x, y));
  const angle = Math.atan2(y, x) + Math.PI / 2; // tangent to circles
  const dir = [Math.cos(angle), Math.sin(angle), 0.3 * x * y];
  const len = Math.hypot(...dir);
  const l1 = 1;
  const l2 = 1 - 0.8 * r;
  const l3 = 0.3 + 0.1 * (1 - r);
  return { e1: dir.map((c) => c / len), l: [l1, l2, l3] };
}

/**
 * Merge the glyphs into one mesh (positions, normals, indices).
 * @param {{ cols?: number, rows?: number, nu?: number, nv?: number }} [opts]
 */
export function glyphField({ cols = 7, rows = 5, nu = 20, nv = 12 } = {}) {
  const parts = [];
  let vertices = 0;
  let indices = 0;
  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < cols; i++) {
      const x = cols > 1 ? (i / (cols - 1)) * 2 - 1 : 0;
      const y = rows > 1 ? (j / (rows - 1)) * 2 - 1 : 0;
      const { e1, l } = syntheticTensor(x, y);
      const cl = (l[0] - l[1]) / l[0];
      const g = tessellate(
        supertoroid({ e1: 0.3 + 0.7 * (1 - cl), e2: 0.3 + 0.7 * (1 - cl), a4: 1.5 }),
        { nu, nv },
      );
      parts.push({ g, x, y, e1, l });
      vertices += g.positions.length / 3;
      indices += g.indices.length;
    }
  }
  const positions = new Float32Array(vertices * 3);
  const normals = new Float32Array(vertices * 3);
  const idx = vertices <= 65536 ? new Uint16Array(indices) : new Uint32Array(indices);
  const spacing = 2.4 / Math.max(cols, rows);
  let vo = 0;
  let io = 0;
  for (const { g, x, y, e1, l } of parts) {
    // Orthonormal frame with the glyph's axis (its local z) along e1.
    const w = e1;
    const a = Math.abs(w[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const uAxis = normalize(cross(a, w));
    const vAxis = cross(w, uAxis);
    const s = [l[1], l[2], l[0]].map((v) => v * spacing * 0.3); // outer radius 2.5 local units
    const cx = x * 1.2 * (cols / Math.max(cols, rows));
    const cy = y * 1.2 * (rows / Math.max(cols, rows));
    const n = g.positions.length / 3;
    for (let k = 0; k < n; k++) {
      const px = g.positions[k * 3] * s[0];
      const py = g.positions[k * 3 + 1] * s[1];
      const pz = g.positions[k * 3 + 2] * s[2];
      // Normals transform by the inverse scale, then the same rotation.
      const nx = /** @type {Float32Array} */ (g.normals)[k * 3] / s[0];
      const ny = /** @type {Float32Array} */ (g.normals)[k * 3 + 1] / s[1];
      const nz = /** @type {Float32Array} */ (g.normals)[k * 3 + 2] / s[2];
      const nl = Math.hypot(nx, ny, nz);
      for (let c = 0; c < 3; c++) {
        positions[(vo + k) * 3 + c] =
          uAxis[c] * px + vAxis[c] * py + w[c] * pz + (c === 0 ? cx : c === 1 ? cy : 0);
        normals[(vo + k) * 3 + c] = (uAxis[c] * nx + vAxis[c] * ny + w[c] * nz) / nl;
      }
    }
    for (let k = 0; k < g.indices.length; k++) idx[io + k] = g.indices[k] + vo;
    vo += n;
    io += g.indices.length;
  }
  return { positions, normals, indices: idx };
}

/** @param {number[]} a @param {number[]} b */
function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
/** @param {number[]} a */
function normalize(a) {
  const l = Math.hypot(...a);
  return a.map((c) => c / l);
}
