/**
 * Cube maps (slide "Mapeamento de ambiente"): the GL convention that maps a direction to a face
 * and a texel, its inverse, and a static environment made by code, a sky gradient over a brown
 * ground with a grid every 15° of longitude and latitude, so that a reflection's distortions can
 * be read. Pure; no GL.
 *
 * Faces in GL's order: +X, −X, +Y, −Y, +Z, −Z. For face f and face coordinates s, t in [−1, 1]
 * (texel column and row, row 0 first in memory) the direction is the OpenGL specification's
 * table ("Cube Map Texture Selection") read backwards.
 */

/** The direction (not normalised) of face `f` at (s, t). @param {number} f @param {number} s @param {number} t @returns {[number, number, number]} */
export function cubeDirection(f, s, t) {
  switch (f) {
    case 0:
      return [1, -t, -s];
    case 1:
      return [-1, -t, s];
    case 2:
      return [s, 1, t];
    case 3:
      return [s, -1, -t];
    case 4:
      return [s, -t, 1];
    default:
      return [-s, -t, -1];
  }
}

/**
 * The face and (s, t) a direction selects (the major axis; ties go to x, then y). The zero
 * vector selects +X at its centre.
 * @param {number} x @param {number} y @param {number} z @returns {[number, number, number]}
 */
export function cubeLookup(x, y, z) {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  const az = Math.abs(z);
  if (ax === 0 && ay === 0 && az === 0) return [0, 0, 0];
  if (ax >= ay && ax >= az) return x > 0 ? [0, -z / ax, -y / ax] : [1, z / ax, -y / ax];
  if (ay >= az) return y > 0 ? [2, x / ay, z / ay] : [3, x / ay, -z / ay];
  return z > 0 ? [4, x / az, -y / az] : [5, -x / az, -y / az];
}

/**
 * The environment's colour in direction d (unit): sky from pale at the horizon to deep blue at
 * the zenith, a brown ground below, a sun, and grid lines every 15°. Into out[0..2] in [0, 1].
 * @param {[number, number, number]} d @param {number[]|Float64Array} out
 */
function skyColor(d, out) {
  const [x, y, z] = d;
  const lat = Math.asin(Math.max(-1, Math.min(1, y))) * (180 / Math.PI);
  const lon = Math.atan2(x, -z) * (180 / Math.PI);
  if (y >= 0) {
    const k = Math.sqrt(y);
    out[0] = 0.75 - 0.6 * k;
    out[1] = 0.85 - 0.45 * k;
    out[2] = 0.95 - 0.15 * k;
  } else {
    const k = Math.min(1, -y * 3);
    out[0] = 0.45 - 0.15 * k;
    out[1] = 0.33 - 0.12 * k;
    out[2] = 0.2 - 0.08 * k;
  }
  // A sun at longitude 30°, latitude 35°.
  const sun = [Math.cos(0.61) * Math.sin(0.52), Math.sin(0.61), -Math.cos(0.61) * Math.cos(0.52)];
  const sd = x * sun[0] + y * sun[1] + z * sun[2];
  if (sd > 0.995) out[0] = out[1] = out[2] = 1;
  // Grid lines: within 0.6° of a multiple of 15° (longitude lines fade towards the poles).
  const near = (/** @type {number} */ a) => Math.abs(a - 15 * Math.round(a / 15)) < 0.6;
  if (near(lat) || (Math.abs(lat) < 80 && near(lon))) {
    out[0] *= 0.35;
    out[1] *= 0.35;
    out[2] *= 0.35;
  }
}

/**
 * The six faces of the static environment, RGBA8 each, `size` × `size` (row t = −1 first).
 * @param {number} size @returns {Uint8Array[]}
 */
export function skyCubeFaces(size) {
  const faces = [];
  const c = [0, 0, 0];
  for (let f = 0; f < 6; f++) {
    const px = new Uint8Array(size * size * 4);
    for (let j = 0; j < size; j++)
      for (let i = 0; i < size; i++) {
        const [x, y, z] = cubeDirection(f, (2 * (i + 0.5)) / size - 1, (2 * (j + 0.5)) / size - 1);
        const l = Math.hypot(x, y, z);
        skyColor([x / l, y / l, z / l], c);
        const o = (j * size + i) * 4;
        px[o] = Math.round(c[0] * 255);
        px[o + 1] = Math.round(c[1] * 255);
        px[o + 2] = Math.round(c[2] * 255);
        px[o + 3] = 255;
      }
    faces.push(px);
  }
  return faces;
}
