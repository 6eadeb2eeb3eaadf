/**
 * A lit sphere computed per pixel, with no mesh (slide "Outros Buffers"): the same smooth
 * lighting the float-buffers page renders on the GPU (shaders/float/sphere.frag), here in
 * float64 as the reference each buffer format is measured against. Orthographic view down −z,
 * the sphere of radius r at the origin, one directional light, Blinn-Phong (ambient + diffuse +
 * specular) scaled by an intensity, so that a dim image needs few 8-bit levels.
 *
 * Extremes: at the silhouette z = √(r² − x² − y²) → 0 and n turns sideways (no NaN: the square
 * root's argument is tested before); outside the disc the pixel is the black background; the
 * light direction is normalised once (a zero vector is refused); β ≥ 1.
 */

/**
 * @typedef {{ radius: number, light: [number, number, number], color: [number, number, number],
 *   ambient: number, diffuse: number, specular: number, shininess: number, intensity: number }} SphereScene
 */

/** The page's default scene: a warm sphere lit from the upper left, dim enough to band in 8 bits. */
export const DIM_SPHERE = Object.freeze({
  radius: 0.8,
  light: /** @type {[number, number, number]} */ ([-0.5, 0.6, 0.62]),
  color: /** @type {[number, number, number]} */ ([1, 0.75, 0.5]),
  ambient: 0.05,
  diffuse: 0.8,
  specular: 0.5,
  shininess: 40,
  intensity: 1 / 16,
});

/**
 * The unit light direction of a scene. @param {SphereScene} s @returns {[number, number, number]}
 */
export function lightDirection(s) {
  const [x, y, z] = s.light;
  const len = Math.hypot(x, y, z);
  if (!(len > 0)) throw new Error('the light direction is the zero vector');
  return [x / len, y / len, z / len];
}

/**
 * Radiance at view-plane point (x, y), into out[0..2] from `o`. @param {SphereScene} s
 * @param {[number, number, number]} l  unit light direction @param {number} x @param {number} y
 * @param {Float64Array|number[]} out @param {number} o
 */
function sphereRadiance(s, l, x, y, out, o = 0) {
  const r2 = s.radius * s.radius;
  const q = r2 - x * x - y * y;
  if (!(q > 0)) {
    out[o] = out[o + 1] = out[o + 2] = 0;
    return;
  }
  const z = Math.sqrt(q);
  const nx = x / s.radius;
  const ny = y / s.radius;
  const nz = z / s.radius;
  // h = (l + v)/|l + v| with v = (0, 0, 1); |l + v| > 0 unless l = −v (lit from behind: no highlight).
  const hx = l[0];
  const hy = l[1];
  const hz = l[2] + 1;
  const hl = Math.hypot(hx, hy, hz);
  const ndl = Math.max(0, nx * l[0] + ny * l[1] + nz * l[2]);
  const ndh = hl > 0 ? Math.max(0, (nx * hx + ny * hy + nz * hz) / hl) : 0;
  const spec = ndl > 0 ? s.specular * Math.pow(ndh, s.shininess) : 0;
  const k = s.intensity;
  for (let c = 0; c < 3; c++) out[o + c] = k * (s.color[c] * (s.ambient + s.diffuse * ndl) + spec);
}

/**
 * The view-plane point of a sample at pixel (px, py) + (sx, sy) of a width × height image
 * (y up, as GL's rows), the shorter side spanning [−1, 1]. @returns {[number, number]}
 */
function viewPoint(
  /** @type {number} */ px,
  /** @type {number} */ py,
  /** @type {number} */ sx,
  /** @type {number} */ sy,
  /** @type {number} */ width,
  /** @type {number} */ height,
) {
  const m = Math.min(width, height);
  return [((px + sx) * 2 - width) / m, ((py + sy) * 2 - height) / m];
}

/**
 * The k-th jitter of the 16 × 16 grid, in [0, 1)², in an order whose every prefix of 4^j samples
 * covers each cell of the 2^j × 2^j grid once (the bits of k split between x and y, reversed):
 * a running mean of the first N frames is already spread over the pixel.
 * @param {number} k  0 to 255 (taken mod 256) @returns {[number, number]}
 */
export function jitter(k) {
  let x = 0;
  let y = 0;
  const i = k & 255;
  for (let b = 0; b < 4; b++) {
    x |= ((i >> (2 * b)) & 1) << (3 - b);
    y |= ((i >> (2 * b + 1)) & 1) << (3 - b);
  }
  return [(x + 0.5) / 16, (y + 0.5) / 16];
}

/** How many jitters the grid has (the accumulation's limit). */
export const JITTERS = 256;

/**
 * The image, RGBA per pixel (alpha 1), rows bottom-up: each pixel the mean of `samples` jitters
 * (1: the pixel's centre; 256: the whole grid, the antialiased reference).
 * @param {SphereScene} s @param {number} width @param {number} height @param {number} [samples]
 */
export function renderSphere(s, width, height, samples = 1) {
  const l = lightDirection(s);
  const out = new Float64Array(width * height * 4);
  const c = new Float64Array(3);
  const offsets =
    samples === 1 ? [[0.5, 0.5]] : Array.from({ length: samples }, (_, k) => jitter(k));
  for (let py = 0; py < height; py++) {
    for (let px = 0; px < width; px++) {
      const o = (py * width + px) * 4;
      for (const [sx, sy] of offsets) {
        const [x, y] = viewPoint(px, py, sx, sy, width, height);
        sphereRadiance(s, l, x, y, c);
        out[o] += c[0];
        out[o + 1] += c[1];
        out[o + 2] += c[2];
      }
      out[o] /= offsets.length;
      out[o + 1] /= offsets.length;
      out[o + 2] /= offsets.length;
      out[o + 3] = 1;
    }
  }
  return out;
}

/**
 * RGB error of `image` (read back, any array of RGBA values in [0, 1]) against `reference`:
 * root mean square, maximum, and the share of channels off by more than half an 8-bit step.
 * @param {ArrayLike<number>} image @param {ArrayLike<number>} reference
 */
export function imageError(image, reference) {
  let sum = 0;
  let max = 0;
  let over = 0;
  let n = 0;
  for (let i = 0; i < reference.length; i += 4) {
    for (let c = 0; c < 3; c++) {
      const e = Math.abs(image[i + c] - reference[i + c]);
      sum += e * e;
      if (e > max) max = e;
      if (e > 0.5 / 255) over++;
      n++;
    }
  }
  return { rmse: Math.sqrt(sum / n), max, over: over / n };
}
