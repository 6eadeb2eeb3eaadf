/**
 * Textures made by code, as RGBA8 pixel arrays (row 0 at the bottom, as GL reads them): pure,
 * testable in Node.
 */

/**
 * The playground's default texture: an 8 x 8 checkerboard of two greys over a uv gradient (red
 * grows with u, green with v), so orientation, wrapping and filtering all show.
 * @param {number} size  width and height in pixels (a multiple of 8)
 * @returns {Uint8Array} size * size * 4 bytes
 */
export function uvChecker(size) {
  const out = new Uint8Array(size * size * 4);
  const cell = size / 8;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = (y * size + x) * 4;
      const dark = (Math.floor(x / cell) + Math.floor(y / cell)) % 2 === 0;
      const k = dark ? 0.55 : 1;
      out[i] = Math.round((k * (255 * (x + 0.5))) / size);
      out[i + 1] = Math.round((k * (255 * (y + 0.5))) / size);
      out[i + 2] = Math.round(k * 160);
      out[i + 3] = 255;
    }
  }
  return out;
}

/**
 * A black-and-white checkerboard of `cells` × `cells` squares, RGBA8, row 0 at the bottom: the
 * hardest case for a filter (all its energy at the highest frequencies).
 * @param {number} size @param {number} [cells]
 */
export function checker(size, cells = 8) {
  const out = new Uint8Array(size * size * 4);
  const cell = size / cells;
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const v = (Math.floor(x / cell) + Math.floor(y / cell)) % 2 === 0 ? 235 : 20;
      out.set([v, v, v, 255], (y * size + x) * 4);
    }
  return out;
}

/** 3 × 5 digit glyphs, rows top to bottom, bits left to right. */
const DIGITS = [
  [7, 5, 5, 5, 7],
  [2, 6, 2, 2, 7],
  [7, 1, 7, 4, 7],
  [7, 1, 7, 1, 7],
  [5, 5, 7, 1, 1],
  [7, 4, 7, 1, 7],
  [7, 4, 7, 5, 7],
  [7, 1, 1, 1, 1],
  [7, 5, 7, 5, 7],
  [7, 5, 7, 1, 7],
];

/**
 * The uv checker with each of its 8 × 8 cells numbered "ij" (i the column, j the row, from the
 * lower left): where a surface's (u, v) go can be read off the picture, seams and poles
 * included. RGBA8, row 0 at the bottom; size a multiple of 64.
 * @param {number} size
 */
export function uvGridNumbers(size) {
  const out = uvChecker(size);
  const cell = size / 8;
  const px = Math.max(1, Math.floor(cell / 16)); // one glyph pixel
  for (let cj = 0; cj < 8; cj++)
    for (let ci = 0; ci < 8; ci++) {
      const x0 = ci * cell + Math.floor((cell - 7 * px) / 2);
      const y0 = cj * cell + Math.floor((cell - 5 * px) / 2);
      [ci, cj].forEach((d, k) => {
        const g = DIGITS[d];
        for (let r = 0; r < 5; r++)
          for (let c = 0; c < 3; c++) {
            if (!((g[r] >> (2 - c)) & 1)) continue;
            for (let yy = 0; yy < px; yy++)
              for (let xx = 0; xx < px; xx++) {
                const x = x0 + (k * 4 + c) * px + xx;
                const y = y0 + (4 - r) * px + yy; // rows bottom-up
                out.set([255, 255, 255, 255], (y * size + x) * 4);
              }
          }
      });
    }
  return out;
}

/**
 * A small seeded integer hash to [0, 1) (deterministic: the same texture on every machine).
 * @param {number} x @param {number} y @param {number} seed
 */
function hash2(x, y, seed) {
  let h = (Math.imul(x, 374761393) + Math.imul(y, 668265263) + Math.imul(seed, 2147483647)) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  return ((h ^ (h >>> 16)) >>> 0) / 4294967296;
}

/**
 * Tileable value noise, `octaves` octaves from a `base` × `base` lattice, in [0, 1], as a
 * Float32Array of size × size (row 0 at the bottom).
 * @param {number} size @param {{ base?: number, octaves?: number, seed?: number }} [opts]
 */
function valueNoise(size, { base = 8, octaves = 4, seed = 1 } = {}) {
  const out = new Float32Array(size * size);
  let amp = 0.5;
  let total = 0;
  for (let o = 0; o < octaves; o++) {
    const n = base << o;
    for (let y = 0; y < size; y++)
      for (let x = 0; x < size; x++) {
        const fx = (x / size) * n;
        const fy = (y / size) * n;
        const ix = Math.floor(fx);
        const iy = Math.floor(fy);
        const tx = fx - ix;
        const ty = fy - iy;
        const sx = tx * tx * (3 - 2 * tx);
        const sy = ty * ty * (3 - 2 * ty);
        const at = (/** @type {number} */ i, /** @type {number} */ j) =>
          hash2(i % n, j % n, seed + o);
        const a = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * sx;
        const b = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * sx;
        out[y * size + x] += amp * (a + (b - a) * sy);
      }
    total += amp;
    amp /= 2;
  }
  for (let i = 0; i < out.length; i++) out[i] /= total;
  return out;
}

/** Value noise as a grey RGBA8 texture. @param {number} size @param {number} [seed] */
export function noiseTexture(size, seed = 1) {
  const n = valueNoise(size, { seed });
  const out = new Uint8Array(size * size * 4);
  for (let i = 0; i < n.length; i++) {
    const v = Math.round(n[i] * 255);
    out.set([v, v, v, 255], i * 4);
  }
  return out;
}

/**
 * An orange peel: orange, darker in fine pits (high-octave noise). RGBA8, row 0 at the bottom.
 * @param {number} size @param {number} [seed]
 */
export function orangePeel(size, seed = 7) {
  const n = valueNoise(size, { base: 32, octaves: 3, seed });
  const out = new Uint8Array(size * size * 4);
  for (let i = 0; i < n.length; i++) {
    const k = 0.75 + 0.35 * n[i];
    out.set(
      [Math.min(255, Math.round(245 * k)), Math.round(128 * k), Math.round(22 * k), 255],
      i * 4,
    );
  }
  return out;
}
