/**
 * Shader vs reference: the site's Blinn-Phong shaders, read back, against the JS reference
 * (src/shading/blinnPhong.js) within 1/255 per channel: per fragment at every interior pixel,
 * per vertex at the pixels that sit on vertices. Cases include the extremes the reference
 * documents (shininess 0 and 10^4, a = b = c = 0, a zero normal, the light on the surface).
 */
import { describe, it, expect, afterAll, beforeAll } from 'vitest';
import { addLight, createLightTerms } from '../../src/shading/blinnPhong.js';
import { toHalf } from '../../src/shading/half.js';
import { openPage } from '../support/pages.js';

/** @type {import('puppeteer-core').Page} */
let page;
beforeAll(async () => {
  ({ page } = await openPage('tests/probe/reference.html', { waitReady: false }));
  await page.waitForFunction('window.probeReady === true');
});
afterAll(() => page?.close());

const coord = (/** @type {number} */ i, /** @type {number} */ size) => ((i + 0.5) / size) * 2 - 1;
const f = Math.fround;

const BASE = {
  ambientProduct: [0.05, 0.04, 0.03, 1],
  diffuseProduct: [0.6, 0.35, 0.1, 1],
  specularProduct: [0.35, 0.35, 0.45, 1],
};

/** @type {Record<string, { field: number[], shininess: number, light: any, ambientAttenuated?: boolean, half?: boolean }>} */
const CASES = {
  'point light with attenuation': {
    field: [0.5, 0, 0, 0, 0.3, 0, 0, 0, 1],
    shininess: 30,
    light: { ...BASE, position: [0.4, 0.6, 0.5, 1], attenuation: [1, 0.3, 0.1] },
  },
  // Classic OpenGL's choice (ATTENUATE_AMBIENT): the ambient term attenuated too; a strong
  // ambient and a fast fall-off, so that the difference is many 8-bit levels.
  'point light, ambient attenuated too': {
    field: [0.5, 0, 0, 0, 0.3, 0, 0, 0, 1],
    shininess: 30,
    ambientAttenuated: true,
    light: {
      ...BASE,
      ambientProduct: [0.5, 0.4, 0.3, 1],
      position: [0.4, 0.6, 0.5, 1],
      attenuation: [0.5, 0.8, 0.3],
    },
  },
  'directional light, shininess 200': {
    field: [0.8, 0.1, 0, -0.2, 0.7, 0, 0, 0, 1],
    shininess: 200,
    light: { ...BASE, position: [0.3, 0.5, 1, 0], attenuation: [1, 0, 0] },
  },
  'shininess 0': {
    field: [0.5, 0, 0, 0, 0.5, 0, 0, 0, 1],
    shininess: 0,
    light: {
      ...BASE,
      specularProduct: [0.2, 0.2, 0.2, 1],
      position: [0, 0, 1, 0],
      attenuation: [1, 0, 0],
    },
  },
  'shininess 10^4': {
    field: [0.3, 0, 0, 0, 0.3, 0, 0, 0, 1],
    shininess: 1e4,
    light: { ...BASE, position: [0, 0, 0, 1], attenuation: [1, 0, 0] },
  },
  // Lit from behind (l = -z) with normals turned away from the eye: around the centre n·h > 0
  // and the tiny exponent gives almost 1; farther out n·l > 0 but n·h <= 0, where there is no
  // highlight at any shininess above 0 (flooring the base gave 0.93 there).
  'shininess 10^-3, n·h <= 0 where lit': {
    field: [3, 0, 0, 0, 3, 0, 0, 0, -1],
    shininess: 1e-3,
    light: { ...BASE, position: [0, 0, -1, 0], attenuation: [1, 0, 0] },
  },
  // A phone's fp16 mediump, emulated (EMULATE_MEDIUMP): every step rounded to half, in the
  // shader's chunk and in the reference at the same steps (half.js).
  'emulated mediump (fp16), point light, shininess 60': {
    field: [0.6, 0.1, 0, -0.1, 0.5, 0, 0, 0, 1],
    shininess: 60,
    half: true,
    light: { ...BASE, position: [0.3, 0.4, 0.6, 1], attenuation: [1, 0.2, 0.05] },
  },
  'emulated mediump (fp16), directional light, shininess 1000': {
    field: [0.3, 0, 0, 0, 0.3, 0, 0, 0, 1],
    shininess: 1000,
    half: true,
    light: { ...BASE, position: [0.1, 0.1, 1, 0], attenuation: [1, 0, 0] },
  },
  'a = b = c = 0': {
    field: [0.4, 0, 0, 0, 0.4, 0, 0, 0, 1],
    shininess: 10,
    light: {
      ambientProduct: [0, 0, 0, 1],
      diffuseProduct: [4e-5, 2e-5, 1e-5, 1],
      specularProduct: [1e-5, 1e-5, 1e-5, 1],
      position: [0.2, 0.2, 0, 1],
      attenuation: [0, 0, 0],
    },
  },
  'zero normal at one vertex': {
    // N = (x - x0, y - y0, 0), zero at pixel (21, 21), a vertex of the grid.
    field: [1, 0, -coord(21, 64), 0, 1, -coord(21, 64), 0, 0, 0],
    shininess: 20,
    light: { ...BASE, position: [0.3, 0.3, 1, 0], attenuation: [1, 0, 0] },
  },
  'light on the surface': {
    field: [0.2, 0, 0, 0, 0.2, 0, 0, 0, 1],
    shininess: 15,
    light: { ...BASE, position: [coord(30, 64), coord(33, 64), -2, 1], attenuation: [1, 0.5, 0.5] },
  },
};

/** Reference colour at an eye-space point of the test plane, as an 8-bit value per channel. */
function reference(/** @type {any} */ spec, /** @type {number} */ x, /** @type {number} */ y) {
  const t = createLightTerms();
  t.ambientProduct.set(spec.light.ambientProduct);
  t.diffuseProduct.set(spec.light.diffuseProduct);
  t.specularProduct.set(spec.light.specularProduct);
  t.position.set(spec.light.position);
  t.attenuation.set(spec.light.attenuation);
  const F = spec.field;
  const P = [f(x), f(y), -2];
  const N = [
    F[0] * P[0] + F[1] * P[1] + F[2],
    F[3] * P[0] + F[4] * P[1] + F[5],
    F[6] * P[0] + F[7] * P[1] + F[8],
  ];
  const p = t.position;
  const w = p[3] === 0 ? 0 : 1;
  const L = w ? [p[0] - P[0], p[1] - P[1], p[2] - P[2]] : [p[0], p[1], p[2]];
  const c = addLight(
    new Float64Array(3),
    N,
    L,
    [-P[0], -P[1], -P[2]],
    w,
    t,
    spec.shininess,
    !!spec.ambientAttenuated,
    spec.half ? toHalf : undefined,
  );
  return [...c].map((v) => Math.min(1, Math.max(0, v)) * 255);
}

/**
 * @param {'gouraud'|'phong'} shader
 * @param {string} name
 */
async function compare(shader, name) {
  const spec = CASES[name];
  const r = await page.evaluate((s) => window.runProbe(s), { ...spec, shader });
  expect(r.error).toBe(0);
  const { size, step, pixels } = r;
  let checked = 0;
  let worst = { d: 0, at: '' };
  for (let j = 1; j < size - 1; j++) {
    for (let i = 1; i < size - 1; i++) {
      if (shader === 'gouraud' && (i % step !== 0 || j % step !== 0)) continue;
      const ref = reference(spec, coord(i, size), coord(j, size));
      for (let k = 0; k < 3; k++) {
        const d = Math.abs(pixels[(j * size + i) * 4 + k] - ref[k]);
        if (d > worst.d)
          worst = {
            d,
            at: `pixel (${i}, ${j}) channel ${k}: got ${pixels[(j * size + i) * 4 + k]}, want ${ref[k].toFixed(2)}`,
          };
      }
      expect(pixels[(j * size + i) * 4 + 3]).toBe(255);
      checked++;
    }
  }
  expect(checked).toBeGreaterThan(shader === 'gouraud' ? 350 : 3000);
  expect(worst.d, worst.at).toBeLessThanOrEqual(1);
}

describe('per-fragment shader (phong.vert/frag) matches the reference at every pixel', () => {
  for (const name of Object.keys(CASES)) it(name, () => compare('phong', name));
});

describe('per-vertex shader (gouraud.vert/frag) matches the reference at the vertices', () => {
  for (const name of Object.keys(CASES)) it(name, () => compare('gouraud', name));
});
