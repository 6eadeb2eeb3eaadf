/**
 * Grading, pure (no GL, no DOM): the student's picture against the solution's, check by check,
 * both read back from a float target (RGBA32F) so that NaN and infinity stay visible. The page's
 * "Check" and `npm run grade` both call these; nothing else decides a verdict.
 *
 * A pixel is "off" when one of its colour channels, clamped to [0, 1] as the screen shows it, is
 * more than `levels` 8-bit levels from the solution's; a non-finite channel (NaN, ±Infinity) makes
 * the pixel non-finite, counted apart, and never passes. A check passes when no pixel is
 * non-finite and at most `share` of the pixels are off.
 */

/**
 * @typedef {{ levels: number, share: number }} Tolerance
 *   levels: how far a channel may be (8-bit levels); share: the part of the pixels that may be off
 * @typedef {{ off: number, nonFinite: number, pixels: number, share: number, maxError: number,
 *   heat: Uint8ClampedArray, regions: Record<Region, number> }} Comparison
 *   off: pixels off (finite ones); maxError: the largest finite channel error, in levels;
 *   heat: an RGBA image of where they differ (heatMap); regions: off and non-finite pixels by
 *   the region of the solution's picture they fall in
 * @typedef {'highlight'|'lit'|'dark'|'edge'|'background'} Region
 */

/** Levels of one channel value as the screen shows it: clamped to [0, 1], times 255. */
const level = (/** @type {number} */ v) => (v <= 0 ? 0 : v >= 1 ? 255 : v * 255);

/**
 * The region of each pixel of the solution's picture: background (the clear colour's alpha 0),
 * edge (an object pixel beside the background), and inside the object by brightness: the
 * highlight (the brightest 3 % of the object's pixels, if clearly above the rest), lit, dark (at
 * most a fifth of the object's brightest value: ambient only).
 * @param {Float32Array} solution RGBA, w × h @param {number} w @param {number} h
 * @returns {Uint8Array} 0 background, 1 edge, 2 dark, 3 lit, 4 highlight
 */
export function regionsOf(solution, w, h) {
  const out = new Uint8Array(w * h);
  const lum = new Float32Array(w * h);
  const object = [];
  for (let i = 0; i < w * h; i++) {
    const a = solution[i * 4 + 3];
    if (!(a > 0.5)) continue;
    const l =
      0.2126 * level(solution[i * 4]) +
      0.7152 * level(solution[i * 4 + 1]) +
      0.0722 * level(solution[i * 4 + 2]);
    lum[i] = Number.isFinite(l) ? l : 0;
    object.push(lum[i]);
  }
  if (!object.length) return out;
  object.sort((a, b) => a - b);
  const top = object[object.length - 1];
  const p97 = object[Math.floor(object.length * 0.97)] ?? top;
  const median = object[object.length >> 1];
  const highlight = p97 > median + 20 ? p97 : Infinity;
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const i = y * w + x;
      if (!(solution[i * 4 + 3] > 0.5)) continue;
      let edge = false;
      for (const [dx, dy] of NEIGHBOURS) {
        const nx = x + dx;
        const ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h || !(solution[(ny * w + nx) * 4 + 3] > 0.5))
          edge = true;
      }
      out[i] = edge ? 1 : lum[i] >= highlight ? 4 : lum[i] <= top / 5 ? 2 : 3;
    }
  return out;
}
const NEIGHBOURS = [
  [1, 0],
  [-1, 0],
  [0, 1],
  [0, -1],
];
const REGION_NAMES = /** @type {const} */ (['background', 'edge', 'dark', 'lit', 'highlight']);

/**
 * Compare the student's picture with the solution's.
 * @param {Float32Array} student RGBA, w × h, as read back from a float target
 * @param {Float32Array} solution the same size
 * @param {number} w @param {number} h @param {Tolerance} tol
 * @param {Uint8Array} [regions] regionsOf(solution) when already made
 * @returns {Comparison}
 */
export function compare(student, solution, w, h, tol, regions = regionsOf(solution, w, h)) {
  if (student.length !== w * h * 4 || solution.length !== w * h * 4)
    throw new Error(
      `pictures of ${student.length / 4} and ${solution.length / 4} pixels, not ${w * h}`,
    );
  let off = 0;
  let nonFinite = 0;
  let maxError = 0;
  const heat = new Uint8ClampedArray(w * h * 4);
  /** @type {Record<Region, number>} */
  const byRegion = { background: 0, edge: 0, dark: 0, lit: 0, highlight: 0 };
  for (let i = 0; i < w * h; i++) {
    let finite = true;
    let err = 0;
    for (let c = 0; c < 3; c++) {
      const s = student[i * 4 + c];
      if (!Number.isFinite(s)) finite = false;
      else err = Math.max(err, Math.abs(level(s) - level(solution[i * 4 + c])));
    }
    const j = i * 4;
    // The solution's picture, dimmed, under the error: red where off, magenta where not finite.
    const base =
      (0.25 * (level(solution[j]) + level(solution[j + 1]) + level(solution[j + 2]))) / 3;
    if (!finite) {
      nonFinite++;
      byRegion[REGION_NAMES[regions[i]]]++;
      heat[j] = 255;
      heat[j + 1] = 0;
      heat[j + 2] = 255;
    } else {
      if (err > maxError) maxError = err;
      if (err > tol.levels) {
        off++;
        byRegion[REGION_NAMES[regions[i]]]++;
        const t = Math.min(1, err / 64);
        heat[j] = 128 + 127 * t;
        heat[j + 1] = 40 * (1 - t);
        heat[j + 2] = 0;
      } else {
        heat[j] = heat[j + 1] = heat[j + 2] = base;
      }
    }
    heat[j + 3] = 255;
  }
  return { off, nonFinite, pixels: w * h, share: off / (w * h), maxError, heat, regions: byRegion };
}

/**
 * Whether a comparison passes the tolerance. @param {Pick<Comparison, 'nonFinite'|'share'>} c
 * @param {Tolerance} tol
 */
export const passes = (c, tol) => c.nonFinite === 0 && c.share <= tol.share;

/**
 * Where the wrong pixels are, as a sentence in both languages: the region holding most of them,
 * and the share. Null when nothing is wrong. `lit: false` for a picture that is not shaded (a
 * texture or a reflection): the regions are named by brightness, with no lighting advice.
 * @param {Pick<Comparison, 'regions'|'off'|'nonFinite'>} c @param {{ lit?: boolean }} [opts]
 * @returns {import('../app/ui/i18n.js').Msg|null}
 */
export function whereWrong(c, { lit = true } = {}) {
  const total = c.off + c.nonFinite;
  if (!total) return null;
  /** @type {[Region, number][]} */
  const sorted = /** @type {any} */ (Object.entries(c.regions)).sort(
    (/** @type {[string, number]} */ a, /** @type {[string, number]} */ b) => b[1] - a[1],
  );
  const [name, n] = sorted[0];
  const pct = Math.round((100 * n) / total);
  const where = (lit ? REGION_TEXT : UNLIT_REGION_TEXT)[name];
  return {
    pt: `${pct} % dos pixels errados estão ${where.pt}.`,
    en: `${pct} % of the wrong pixels are ${where.en}.`,
  };
}
/** @type {Record<Region, import('../app/ui/i18n.js').Msg>} */
const REGION_TEXT = {
  highlight: {
    pt: 'no brilho especular (os 3 % mais claros do objeto): veja o termo especular',
    en: 'in the highlight (the brightest 3 % of the object): look at the specular term',
  },
  lit: {
    pt: 'no lado iluminado: veja o termo difuso e a direção da luz',
    en: 'on the lit side: look at the diffuse term and the light direction',
  },
  dark: {
    pt: 'no lado escuro (só luz ambiente): veja o termo ambiente e o que deveria ser zero ali',
    en: 'on the dark side (ambient light only): look at the ambient term and what should be zero there',
  },
  edge: {
    pt: 'no contorno do objeto: veja a geometria, as normais de incidência rasante e a posição',
    en: "on the object's outline: look at the geometry, the normals at grazing angles and the position",
  },
  background: {
    pt: 'no fundo, fora do objeto: o shader desenha onde não devia (ou o fundo mudou)',
    en: 'in the background, outside the object: the shader draws where it should not (or the background changed)',
  },
};

/** @type {Record<Region, import('../app/ui/i18n.js').Msg>} */
const UNLIT_REGION_TEXT = {
  highlight: {
    pt: 'na parte mais clara da imagem (os 3 % mais claros do objeto)',
    en: 'in the brightest part of the picture (the brightest 3 % of the object)',
  },
  lit: { pt: 'nos tons médios do objeto', en: "in the object's middle tones" },
  dark: { pt: 'nas partes escuras do objeto', en: "in the object's dark parts" },
  edge: {
    pt: 'no contorno do objeto: veja o que acontece em incidência rasante',
    en: "on the object's outline: look at what happens at grazing angles",
  },
  background: REGION_TEXT.background,
};

/**
 * The score and verdict of a set of checks: the share of checks passed (0 to 100, rounded).
 * @param {ReadonlyArray<{ pass: boolean }>} checks
 */
export function score(checks) {
  if (!checks.length) return 0;
  return Math.round((100 * checks.filter((c) => c.pass).length) / checks.length);
}

/**
 * How much two pictures disagree, for naming a known mistake: the share of pixels where one is
 * not finite and the other is, or a channel differs by more than `levels` (both not finite
 * agrees: the same NaN the mistake makes).
 * @param {Float32Array} a @param {Float32Array} b @param {number} levels
 */
export function disagreement(a, b, levels) {
  let n = 0;
  const pixels = a.length / 4;
  for (let i = 0; i < pixels; i++) {
    let fa = true;
    let fb = true;
    let err = 0;
    for (let c = 0; c < 3; c++) {
      const x = a[i * 4 + c];
      const y = b[i * 4 + c];
      if (!Number.isFinite(x)) fa = false;
      if (!Number.isFinite(y)) fb = false;
      if (fa && fb) err = Math.max(err, Math.abs(level(x) - level(y)));
    }
    if (fa !== fb || (fa && err > levels)) n++;
  }
  return n / pixels;
}
