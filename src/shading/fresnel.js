/**
 * Fresnel reflectance (slide "Mapeamento de ambiente": how much a glass or water surface
 * reflects, against what it refracts), for light going from index n1 into index n2 at incidence
 * cos θi (θi from the normal). Pure functions of numbers.
 *
 * - exact: the Fresnel equations for unpolarised light, the mean of the s and p reflectances.
 * - schlick: Schlick's approximation R0 + (1 − R0)(1 − cos θ)^5, R0 = ((n1 − n2)/(n1 + n2))².
 *   Going into a denser medium, θ is the incidence angle. Coming out of one (n1 > n2) it must be
 *   the transmitted angle θt, and beyond the critical angle there is no transmitted ray at all:
 *   total internal reflection, R = 1. `schlickNaive` is the formula used with θi regardless: it
 *   never reaches 1 and is wrong past the critical angle (shown on the page).
 *
 * Extremes: cos θ is clamped to [0, 1] (grazing and normal incidence included); n1 = n2 reflects
 * nothing; at exactly the critical angle R = 1.
 */

/** cos θt by Snell's law, or NaN past the critical angle. @param {number} ci @param {number} n1 @param {number} n2 */
export function transmittedCos(ci, n1, n2) {
  const c = Math.min(1, Math.max(0, ci));
  const s2 = (n1 / n2) ** 2 * (1 - c * c);
  return s2 >= 1 ? NaN : Math.sqrt(1 - s2);
}

/** @param {number} ci cos θi @param {number} n1 @param {number} n2 */
export function fresnelExact(ci, n1, n2) {
  const c = Math.min(1, Math.max(0, ci));
  const ct = transmittedCos(c, n1, n2);
  if (Number.isNaN(ct)) return 1;
  const rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct);
  const rp = (n2 * c - n1 * ct) / (n2 * c + n1 * ct);
  return 0.5 * (rs * rs + rp * rp);
}

/** @param {number} ci cos θi @param {number} n1 @param {number} n2 */
export function fresnelSchlick(ci, n1, n2) {
  const r0 = ((n1 - n2) / (n1 + n2)) ** 2;
  let c = Math.min(1, Math.max(0, ci));
  if (n1 > n2) {
    const ct = transmittedCos(c, n1, n2);
    if (Number.isNaN(ct)) return 1;
    c = ct;
  }
  return r0 + (1 - r0) * (1 - c) ** 5;
}

/** Schlick with the incidence angle whatever the media (wrong coming out of glass). */
export function schlickNaive(
  /** @type {number} */ ci,
  /** @type {number} */ n1,
  /** @type {number} */ n2,
) {
  const r0 = ((n1 - n2) / (n1 + n2)) ** 2;
  const c = Math.min(1, Math.max(0, ci));
  return r0 + (1 - r0) * (1 - c) ** 5;
}

/**
 * The curves the page plots: angle θi in degrees from 0 to 90, exact, Schlick and their
 * difference, for n1 → n2. @param {number} n1 @param {number} n2 @param {number} [steps]
 */
export function fresnelCurves(n1, n2, steps = 180) {
  const angle = [];
  const exact = [];
  const schlick = [];
  const naive = [];
  for (let i = 0; i <= steps; i++) {
    const deg = (90 * i) / steps;
    const c = Math.cos((deg * Math.PI) / 180);
    angle.push(deg);
    exact.push(fresnelExact(c, n1, n2));
    schlick.push(fresnelSchlick(c, n1, n2));
    naive.push(schlickNaive(c, n1, n2));
  }
  return { angle, exact, schlick, naive };
}
