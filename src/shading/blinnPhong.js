/**
 * The lecture's Blinn-Phong model (slides "Modelo Blinn-Phong" and "Atenuação por distância"),
 * as a pure reference in JS. It is the same math, guard for guard, as
 * `shaders/chunks/blinn_phong.glsl`; the browser tests compare the two pixel by pixel.
 *
 *   L = kd Id max(0, l.n) + ks Is max(0, n.h)^beta + ka Ia,   h = (l + v) / |l + v|
 *   attenuation = 1 / (a + b d + c d^2), applied to the diffuse and specular terms
 *   (the convention of Angel & Shreiner, the textbook this lecture follows); ambient is not attenuated.
 *
 * Everything is in eye coordinates: the eye is at the origin, so v = normalize(-P).
 *
 * Extremes (documented results, never NaN or Infinity):
 * - zero normal: n is taken towards the eye (n = v); zero eye vector: v = (0, 0, 1).
 * - light on the surface point (point light, |L| ~ 0): l = n, d = 0 (full diffuse, attenuation 1/a).
 * - l = -v (|l + v| ~ 0): the half vector is undefined; no highlight (n.h taken as 0).
 * - shininess 0: (n.h)^0 = 1 wherever the point is lit (the limit from n.h > 0, also at n.h = 0).
 * - n.h <= 0 with any shininess above 0, however small (10^-3): no highlight, max(n.h, 0)^s = 0.
 *   (Flooring the base at a tiny value instead gave 0.93 there at s = 10^-3.)
 * - huge shininess (10^4 and more): the highlight shrinks to the mirror direction, value in [0, 1].
 * - specular is cut where l.n <= 0 (no highlight on the unlit side).
 * - a = b = c = 0: the denominator is floored at MIN_ATTENUATION_DENOMINATOR, so attenuation is
 *   at most 1 / MIN_ATTENUATION_DENOMINATOR (finite; the colour saturates after clamping).
 * - negative shininess or attenuation coefficients are outside the model: the page clamps them.
 */

/** Lengths below this are treated as zero (same constant as BP_EPS in the shader). */
const EPSILON = 1e-6;
/** Floor of the attenuation denominator (same as BP_MIN_DENOM in the shader). */
export const MIN_ATTENUATION_DENOMINATOR = 1e-4;

const f = Math.fround;

/**
 * @typedef {[number, number, number, number] | Float32Array} RGBA
 * @typedef {object} Light
 * @property {RGBA} position  eye coordinates; w = 1 point light, w = 0 direction towards the light
 * @property {RGBA} ambient
 * @property {RGBA} diffuse
 * @property {RGBA} specular
 * @property {[number, number, number]} attenuation  a, b, c
 * @typedef {object} Material
 * @property {RGBA} ambient
 * @property {RGBA} diffuse
 * @property {RGBA} specular
 * @property {number} shininess
 * @typedef {object} LightTerms  what the shader receives for one light: products computed on the CPU
 * @property {Float32Array} ambientProduct  La * Ka
 * @property {Float32Array} diffuseProduct  Ld * Kd
 * @property {Float32Array} specularProduct  Ls * Ks
 * @property {Float32Array} position
 * @property {Float32Array} attenuation
 */

/**
 * The lecture's products, `ambientProduct = La * Ka` and so on, component by component.
 * @param {LightTerms} out
 * @param {Light} light
 * @param {Material} material
 * @returns {LightTerms} out
 */
export function lightProducts(out, light, material) {
  for (let i = 0; i < 4; i++) {
    out.ambientProduct[i] = light.ambient[i] * material.ambient[i];
    out.diffuseProduct[i] = light.diffuse[i] * material.diffuse[i];
    out.specularProduct[i] = light.specular[i] * material.specular[i];
    out.position[i] = light.position[i];
  }
  for (let i = 0; i < 3; i++) out.attenuation[i] = light.attenuation[i];
  return out;
}

/** @returns {LightTerms} zeroed terms to fill with lightProducts */
export function createLightTerms() {
  return {
    ambientProduct: new Float32Array(4),
    diffuseProduct: new Float32Array(4),
    specularProduct: new Float32Array(4),
    position: new Float32Array(4),
    attenuation: new Float32Array([1, 0, 0]),
  };
}

/**
 * Attenuation factor 1 / (a + b d + c d^2), denominator floored.
 * @param {ArrayLike<number>} abc
 * @param {number} d distance, >= 0
 */
export function attenuation(abc, d) {
  const denom = abc[0] + abc[1] * d + abc[2] * d * d;
  return 1 / Math.max(denom, MIN_ATTENUATION_DENOMINATOR);
}

/**
 * The steepest slope of the specular factor cos^s α against the angle α between n and h:
 * max over α of s sin α cos^(s-1) α, reached at tan² α = 1 / (s - 1): √s (1 - 1/s)^((s-1)/2),
 * which is 1 at s = 1 and tends to √(s / e) as s grows. Extremes: s = 0 gives a constant factor
 * (slope 0); 0 < s < 1 has an infinite slope at α = 90° (Infinity); s = 1e6 gives about 607.
 * @param {number} s  shininess, >= 0
 */
export function specularSlope(s) {
  if (!(s > 0)) return 0;
  if (s < 1) return Infinity;
  if (s === 1) return 1;
  return Math.sqrt(s) * Math.exp(((s - 1) / 2) * Math.log1p(-1 / s));
}

/**
 * The largest angle (radians) by which a unit normal may be off with every channel of the
 * colour within `levels` / 255 of the exact normal's, for these lights and this material: the
 * colour's slope against the normal's angle is at most, per channel, the sum over the lights of
 * the largest attenuation (1 / a, b and c >= 0 at d >= 0) times (Ld Kd + Ls Ks slope(s)), the
 * diffuse n·l having slope at most 1 and the specular (n·h)^s specularSlope(s) (the ambient
 * term does not depend on the normal; a light switched off, `enabled: false`, adds nothing). 0
 * where a slope is infinite (shininess under 1); Infinity where nothing depends on the normal.
 * @param {ReadonlyArray<Light>} lights @param {Material} material @param {number} [levels]
 */
export function normalTolerance(lights, material, levels = 1) {
  const slope = specularSlope(material.shininess);
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    let sum = 0;
    for (const light of lights) {
      if (/** @type {{ enabled?: boolean }} */ (light).enabled === false) continue;
      const att = 1 / Math.max(light.attenuation[0], MIN_ATTENUATION_DENOMINATOR);
      const spec = light.specular[c] * material.specular[c];
      sum += att * (light.diffuse[c] * material.diffuse[c] + (spec > 0 ? spec * slope : 0));
    }
    worst = Math.max(worst, sum);
  }
  return worst > 0 ? levels / 255 / worst : Infinity;
}

// Scratch vectors (no allocation per call).
const n = new Float64Array(3);
const l = new Float64Array(3);
const e = new Float64Array(3);
const Lv = new Float64Array(3);
const Ev = new Float64Array(3);

/**
 * Normalise `v` into `out`, or copy `fallback` when |v| <= EPSILON.
 * @param {Float64Array|number[]} out
 * @param {number} x @param {number} y @param {number} z
 * @param {ArrayLike<number>} fallback
 * @returns {number} the length of v
 */
function safeNormalize(out, x, y, z, fallback) {
  const len = Math.hypot(x, y, z);
  if (len > EPSILON) {
    out[0] = x / len;
    out[1] = y / len;
    out[2] = z / len;
  } else {
    out[0] = fallback[0];
    out[1] = fallback[1];
    out[2] = fallback[2];
  }
  return len;
}

const EYE_FALLBACK = [0, 0, 1];

/**
 * One light's contribution, given the unnormalised vectors the shaders interpolate:
 * N (normal), L (surface to light: light.xyz - P for a point light, light.xyz for a directional one)
 * and E (surface to eye, -P). Adds ambient + attenuation * (diffuse + specular) into `out` (rgb),
 * or with `ambientAttenuated` attenuation * (ambient + diffuse + specular) (classic OpenGL).
 * @param {Float64Array|number[]} out rgb accumulator
 * @param {ArrayLike<number>} N
 * @param {ArrayLike<number>} L
 * @param {ArrayLike<number>} E
 * @param {number} w  the light's w: 1 point, 0 directional
 * @param {LightTerms} t
 * @param {number} shininess >= 0
 * @param {boolean} [ambientAttenuated] the ambient term attenuated too (ATTENUATE_AMBIENT)
 * @param {(x: number) => number} [round]  applied to each step's result where the chunk's
 *   EMULATE_MEDIUMP rounds to half (half.js's toHalf); none by default
 */
export function addLight(out, N, L, E, w, t, shininess, ambientAttenuated = false, round = same) {
  const H = round;
  safeNormalize(e, H(f(E[0])), H(f(E[1])), H(f(E[2])), EYE_FALLBACK);
  roundAll(e, H);
  safeNormalize(n, H(f(N[0])), H(f(N[1])), H(f(N[2])), e);
  roundAll(n, H);
  const dist = safeNormalize(l, f(L[0]), f(L[1]), f(L[2]), n);
  roundAll(l, H);
  const nDotL = H(n[0] * l[0] + n[1] * l[1] + n[2] * l[2]);
  const kd = Math.max(nDotL, 0);
  const hx = H(l[0] + e[0]);
  const hy = H(l[1] + e[1]);
  const hz = H(l[2] + e[2]);
  const hl = Math.hypot(hx, hy, hz);
  const nDotH = H(
    hl > EPSILON ? Math.min(Math.max((n[0] * hx + n[1] * hy + n[2] * hz) / hl, 0), 1) : 0,
  );
  // No highlight where n·h <= 0 at any shininess above 0; shininess 0 is x^0 = 1 (same in the chunk).
  const s = f(shininess);
  const ks = H(nDotL <= 0 ? 0 : s === 0 ? 1 : nDotH > 0 ? Math.pow(nDotH, s) : 0);
  const att = w === 0 ? 1 : attenuation(t.attenuation, dist > EPSILON ? dist : 0);
  const ambient = ambientAttenuated ? att : 1;
  for (let i = 0; i < 3; i++) {
    out[i] += H(
      ambient * t.ambientProduct[i] + att * (kd * t.diffuseProduct[i] + ks * t.specularProduct[i]),
    );
  }
  return out;
}

/** No rounding. @param {number} x */
const same = (x) => x;
/** @param {Float64Array} v @param {(x: number) => number} H */
function roundAll(v, H) {
  if (H === same) return;
  v[0] = H(v[0]);
  v[1] = H(v[1]);
  v[2] = H(v[2]);
}

/**
 * The full model at one eye-space point: sum over lights, alpha 1, as the shaders write it
 * (before the framebuffer clamps to [0, 1]).
 * @param {Float64Array|number[]} out rgba
 * @param {ArrayLike<number>} P eye-space position
 * @param {ArrayLike<number>} N normal (any length)
 * @param {LightTerms[]} lights
 * @param {number} shininess
 * @param {{ ambientAttenuated?: boolean }} [opts]
 */
export function blinnPhong(out, P, N, lights, shininess, { ambientAttenuated = false } = {}) {
  out[0] = out[1] = out[2] = 0;
  for (const t of lights) {
    const p = t.position;
    const w = p[3] === 0 ? 0 : 1;
    Lv[0] = w ? p[0] - P[0] : p[0];
    Lv[1] = w ? p[1] - P[1] : p[1];
    Lv[2] = w ? p[2] - P[2] : p[2];
    Ev[0] = -P[0];
    Ev[1] = -P[1];
    Ev[2] = -P[2];
    addLight(out, N, Lv, Ev, w, t, shininess, ambientAttenuated);
  }
  out[3] = 1;
  return out;
}
