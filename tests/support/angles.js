/** Angle between two 3-vectors in degrees, by atan2(|a x b|, a . b) (accurate near 0 and 180). */
export const angle = (/** @type {ArrayLike<number>} */ a, /** @type {ArrayLike<number>} */ b) =>
  (Math.atan2(
    Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]),
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
  ) *
    180) /
  Math.PI;
