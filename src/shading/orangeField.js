/**
 * The orange's dimples (slides "Modelando uma laranja"): a seeded 3-D field on the unit sphere,
 * h(p) = (1/M) Σ cos(k dᵢ·p + φᵢ) over M plane waves with directions dᵢ and phases φᵢ drawn from
 * a seeded generator (mulberry32): the same orange on every machine, no uv seam or pole artefact
 * (it is a function of the point, not of (u, v)), and an analytic gradient
 * ∇h = −(k/M) Σ sin(k dᵢ·p + φᵢ) dᵢ (a unit test holds it to central differences).
 */
import { spherePoint } from './dimples.js';

/** mulberry32: a small seeded generator of numbers in [0, 1). @param {number} seed */
function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * @param {{ seed?: number, waves?: number, k?: number }} [opts]
 */
export function orangeField({ seed = 2026, waves = 48, k = 45 } = {}) {
  const rand = mulberry32(seed);
  const dirs = new Float64Array(waves * 3);
  const phases = new Float64Array(waves);
  for (let i = 0; i < waves; i++) {
    // A uniform direction on the sphere.
    const z = 2 * rand() - 1;
    const a = 2 * Math.PI * rand();
    const r = Math.sqrt(1 - z * z);
    dirs.set([r * Math.cos(a), r * Math.sin(a), z], i * 3);
    phases[i] = 2 * Math.PI * rand();
  }
  return {
    /** h at (x, y, z), in about [−1, 1]. */
    value(/** @type {number} */ x, /** @type {number} */ y, /** @type {number} */ z) {
      let s = 0;
      for (let i = 0; i < waves; i++)
        s += Math.cos(
          k * (dirs[i * 3] * x + dirs[i * 3 + 1] * y + dirs[i * 3 + 2] * z) + phases[i],
        );
      return s / Math.sqrt(waves);
    },
    /** ∇h at (x, y, z) into out. */
    gradient(
      /** @type {number} */ x,
      /** @type {number} */ y,
      /** @type {number} */ z,
      /** @type {number[]|Float64Array} */ out,
    ) {
      out[0] = out[1] = out[2] = 0;
      for (let i = 0; i < waves; i++) {
        const s =
          -k *
          Math.sin(k * (dirs[i * 3] * x + dirs[i * 3 + 1] * y + dirs[i * 3 + 2] * z) + phases[i]);
        out[0] += s * dirs[i * 3];
        out[1] += s * dirs[i * 3 + 1];
        out[2] += s * dirs[i * 3 + 2];
      }
      const n = Math.sqrt(waves);
      out[0] /= n;
      out[1] /= n;
      out[2] /= n;
      return out;
    },
  };
}

/**
 * The field baked over (u, v) at texel centres: heights (RGBA32F, h in r) and the peel's colour
 * (RGBA8: orange, darker in the pits), rows bottom-up.
 * @param {ReturnType<typeof orangeField>} field @param {number} width @param {number} height
 */
export function bakeOrange(field, width, height) {
  const heights = new Float32Array(width * height * 4);
  const peel = new Uint8Array(width * height * 4);
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++) {
      const [x, y, z] = spherePoint((i + 0.5) / width, (j + 0.5) / height);
      const h = field.value(x, y, z);
      const o = (j * width + i) * 4;
      heights[o] = h;
      heights[o + 3] = 1;
      const k = 0.88 + 0.06 * Math.max(-2, Math.min(2, h));
      peel[o] = Math.min(255, Math.round(250 * k));
      peel[o + 1] = Math.round(135 * k);
      peel[o + 2] = Math.round(20 * k);
      peel[o + 3] = 255;
    }
  return { heights, peel };
}
