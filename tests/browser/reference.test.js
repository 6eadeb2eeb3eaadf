/**
 * Shader vs reference: the site's Blinn-Phong shaders, read back, against the JS reference
 * (src/shading/blinnPhong.js) within 1/255 per channel: per fragment at every interior pixel,
 * per vertex at the pixels that sit on vertices. Cases include the extremes the reference
 * documents (shininess 0 and 10^4, a = b = c = 0, a zero normal, the light on the surface).
 * First the lecture's pair (phong.*, gouraud.*), then the app's lit pair (lit.vert, lit.frag,
 * which most pages draw with), its variants chosen by the feature table (programFor): 1 to 4
 * lights mixing point and directional, attenuation on and off (NO_ATTENUATION), the ambient
 * attenuated (ATTENUATE_AMBIENT), back faces (DOUBLE_SIDED turns the normal; without it a back
 * face keeps its own), per vertex (PER_VERTEX) and per fragment, normals from a Bézier patch
 * (PATCH_NORMALS), a phone's fp16 mediump emulated (EMULATE_MEDIUMP, per fragment), and the
 * geometry pages' one light (surface, with DOUBLE_SIDED and TWO_TONE), all under a model-view
 * that is not the identity.
 */
import { describe, it, expect, afterAll, beforeAll } from 'vitest';
import { mat3, mat4 } from 'gl-matrix';
import { addLight, createLightTerms } from '../../src/shading/blinnPhong.js';
import { toHalf } from '../../src/shading/half.js';
import { evalPatch } from '../../src/geometry/bezier.js';
import { programFor } from '../../src/shading/features.js';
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

/** The worst difference seen per shader family, in levels, printed once the file has run. */
const worstSeen = /** @type {Record<string, number>} */ ({});
afterAll(() => {
  if (Object.keys(worstSeen).length)
    console.log(`[reference] worst levels off: ${JSON.stringify(worstSeen)}`);
});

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
 * Every interior pixel (per fragment) or every vertex pixel (per vertex) of a probe's picture
 * against `ref` (the reference's 8-bit value per channel at an eye-space (x, y)), within 1 level.
 * @param {{ pixels: number[], size: number, step: number }} r
 * @param {boolean} perVertex
 * @param {(x: number, y: number) => number[]} ref
 * @param {string} [what] said with the worst pixel (the variant)
 * @returns {number} the worst difference, in levels
 */
function check(r, perVertex, ref, what = '') {
  const { size, step, pixels } = r;
  let checked = 0;
  let worst = { d: 0, at: '' };
  for (let j = 1; j < size - 1; j++) {
    for (let i = 1; i < size - 1; i++) {
      if (perVertex && (i % step !== 0 || j % step !== 0)) continue;
      const want = ref(coord(i, size), coord(j, size));
      for (let k = 0; k < 3; k++) {
        const d = Math.abs(pixels[(j * size + i) * 4 + k] - want[k]);
        if (d > worst.d)
          worst = {
            d,
            at: `pixel (${i}, ${j}) channel ${k}: got ${pixels[(j * size + i) * 4 + k]}, want ${want[k].toFixed(2)}${what}`,
          };
      }
      expect(pixels[(j * size + i) * 4 + 3]).toBe(255);
      checked++;
    }
  }
  expect(checked).toBeGreaterThan(perVertex ? 350 : 3000);
  expect(worst.d, worst.at).toBeLessThanOrEqual(1);
  return worst.d;
}

/**
 * @param {'gouraud'|'phong'} shader
 * @param {string} name
 */
async function compare(shader, name) {
  const spec = CASES[name];
  const r = await page.evaluate((s) => window.runProbe(s), { ...spec, shader });
  expect(r.error).toBe(0);
  const d = check(r, shader === 'gouraud', (x, y) => reference(spec, x, y));
  worstSeen[shader] = Math.max(worstSeen[shader] ?? 0, d);
}

describe('per-fragment shader (phong.vert/frag) matches the reference at every pixel', () => {
  for (const name of Object.keys(CASES)) it(name, () => compare('phong', name));
});

describe('per-vertex shader (gouraud.vert/frag) matches the reference at the vertices', () => {
  for (const name of Object.keys(CASES)) it(name, () => compare('gouraud', name));
});

// ---------------------------------------------------------------------------------------------
// The app's lit shaders (lit.vert, lit.frag): the variant programFor gives for each case's
// features, the lights packed in lit_lights.glsl's arrays, under a model-view with a turn and an
// unequal scale (the probe lays the grid out in eye space and carries it back to model space, so
// the picture is right only if the shader's model-view, projection and normal matrices bring it
// there).

const MODEL_VIEW = (() => {
  const m = mat4.fromTranslation(mat4.create(), [0.2, -0.1, -1.5]);
  mat4.rotateX(m, m, 0.5);
  mat4.rotateY(m, m, -0.35);
  return mat4.scale(m, m, [1.3, 0.7, 1.1]);
})();
/** As the probe (and the app, shading/frame.js) makes it: float32, from the model-view. */
const NORMAL_MATRIX = /** @type {mat3} */ (mat3.normalFromMat4(mat3.create(), MODEL_VIEW));

/**
 * @typedef {{ position: number[], ambientProduct: number[], diffuseProduct: number[],
 *   specularProduct: number[], attenuation: number[] }} LitLight
 */
/** Eye-space lights; the grid is the plane z = -2, the eye at the origin. @type {Record<string, LitLight>} */
const LIGHT = {
  // In front of the surface, up and to the right, falling off fast.
  point: {
    position: [0.5, 0.6, 0.3, 1],
    ambientProduct: [0.03, 0.02, 0.02, 1],
    diffuseProduct: [0.35, 0.2, 0.08, 1],
    specularProduct: [0.25, 0.25, 0.3, 1],
    attenuation: [1, 0.4, 0.15],
  },
  directional: {
    position: [-0.4, 0.2, 1, 0],
    ambientProduct: [0.02, 0.03, 0.02, 1],
    diffuseProduct: [0.1, 0.25, 0.2, 1],
    specularProduct: [0.2, 0.15, 0.1, 1],
    attenuation: [1, 0, 0],
  },
  // Close to the surface, low and to the left: the distance changes a lot across the grid.
  near: {
    position: [-0.8, -0.5, -1.4, 1],
    ambientProduct: [0.02, 0.01, 0.03, 1],
    diffuseProduct: [0.15, 0.05, 0.3, 1],
    specularProduct: [0.2, 0.2, 0.2, 1],
    attenuation: [0.6, 0.5, 0.3],
  },
  // Grazing, from below.
  grazing: {
    position: [0.6, -0.7, 0.3, 0],
    ambientProduct: [0.01, 0.01, 0.01, 1],
    diffuseProduct: [0.12, 0.12, 0.05, 1],
    specularProduct: [0.3, 0.2, 0.1, 1],
    attenuation: [1, 0, 0],
  },
};
/** A point light with a strong ambient term, for the ambient's attenuation to show. */
const AMBIENT_POINT = { ...LIGHT.near, ambientProduct: [0.3, 0.25, 0.2, 1] };

/**
 * A curved bicubic patch over the grid (model space): a bump of height z over a sheared square;
 * `mirror` turns it over (x -> -x), so that dP/du x dP/dv points the other way (a back face's).
 */
const patchPoints = (mirror = false) => {
  const H = [
    [0, 0.3, 0.2, -0.1],
    [0.2, 0.8, 0.6, 0.1],
    [0.1, 0.5, 0.9, 0.3],
    [-0.2, 0.1, 0.3, 0],
  ];
  const out = [];
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++) {
      const x = -1 + (2 * j) / 3 + 0.1 * i;
      out.push(mirror ? -x : x, -1 + (2 * i) / 3, H[i][j]);
    }
  return Array.from(Float32Array.from(out));
};
/** In row 1 of 3 (the others another surface); (u, v) affine in (x, y), a little past [0, 1]. */
const PATCH = { rows: 3, index: 1, uv: [0.55, 0, 0.5, 0.02, 0.5, 0.5] };

const FACING = [0.5, 0.1, 0, -0.1, 0.4, 0, 0, 0, 1];
const TURNED_AWAY = [0.5, 0.1, 0, -0.1, 0.4, 0, 0, 0, -1];

/**
 * @typedef {{ lights: LitLight[], field: number[], shininess: number, attenuated?: boolean,
 *   ambientAttenuated?: boolean, doubleSided?: boolean, back?: boolean, patch?: any,
 *   half?: boolean, perFragmentOnly?: boolean }} LitCase
 *   attenuated: false is NO_ATTENUATION; back: every triangle a back face; half: fp16 mediump
 *   emulated (EMULATE_MEDIUMP); perFragmentOnly: a feature the per-vertex variant does not have
 *   (the table refuses it there)
 */
/** @type {Record<string, LitCase>} */
const LIT_CASES = {
  'one point light': {
    lights: [LIGHT.point],
    field: FACING,
    shininess: 30,
  },
  'two lights, point and directional, attenuated': {
    lights: [LIGHT.point, LIGHT.directional],
    field: FACING,
    shininess: 40,
  },
  'three lights, two of them point lights': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near],
    field: [0.8, 0.1, 0, -0.2, 0.7, 0, 0, 0, 1],
    shininess: 25,
  },
  'four lights, two point and two directional, shininess 120': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near, LIGHT.grazing],
    field: [0.6, -0.2, 0.1, 0.2, 0.5, -0.1, 0, 0, 1],
    shininess: 120,
  },
  // Classic OpenGL's choice: the point lights' strong ambient terms attenuated too.
  'four lights, the ambient attenuated too (ATTENUATE_AMBIENT)': {
    lights: [
      AMBIENT_POINT,
      LIGHT.directional,
      { ...LIGHT.point, ambientProduct: [0.2, 0.2, 0.3, 1] },
      LIGHT.grazing,
    ],
    field: FACING,
    shininess: 50,
    ambientAttenuated: true,
  },
  // The scene compiles NO_ATTENUATION when no point light attenuates (a = 1, b = c = 0), where
  // the factor is 1 anyway; here the probe hands the shader coefficients that would attenuate,
  // and the reference takes none: the picture shows that the variant left the factor out.
  'no attenuation (NO_ATTENUATION), three lights': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near],
    field: FACING,
    shininess: 35,
    attenuated: false,
  },
  'zero normal at one vertex, three lights': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.grazing],
    // N = (x - x0, y - y0, 0), zero at pixel (21, 21), a vertex of the grid.
    field: [1, 0, -coord(21, 64), 0, 1, -coord(21, 64), 0, 0, 0],
    shininess: 20,
  },
  'double-sided (DOUBLE_SIDED), a front face: its own normal': {
    lights: [LIGHT.point, LIGHT.directional],
    field: FACING,
    shininess: 40,
    doubleSided: true,
    perFragmentOnly: true,
  },
  // A back face whose normal points away from the eye (the inside of the teapot's spout): lit
  // with the normal turned towards the eye, as if it were a front face.
  'double-sided (DOUBLE_SIDED), a back face: lit with the normal turned': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near],
    field: TURNED_AWAY,
    shininess: 40,
    doubleSided: true,
    back: true,
    perFragmentOnly: true,
  },
  // Without DOUBLE_SIDED the same back face keeps the normal it has: away from the lights, about
  // ambient only (the grazing light's n·l is positive where the normal leans down).
  'one-sided, a back face: its own normal, turned away': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.grazing],
    field: [0.5, 0.1, 0, -0.6, 0.4, -0.5, 0, 0, -1],
    shininess: 40,
    back: true,
  },
  'normals from a Bézier patch (PATCH_NORMALS), two lights': {
    lights: [LIGHT.point, LIGHT.directional],
    // The interpolated normal (the field) is not used where the patch's is not degenerate.
    field: [0, 0, 0.3, 0, 0, -0.2, 0, 0, -1],
    shininess: 60,
    patch: { ...PATCH, points: patchPoints() },
    perFragmentOnly: true,
  },
  'normals from a Bézier patch on a back face, double-sided, three lights': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near],
    field: [0, 0, 0.3, 0, 0, -0.2, 0, 0, 1],
    shininess: 60,
    patch: { ...PATCH, points: patchPoints(true) },
    doubleSided: true,
    back: true,
    perFragmentOnly: true,
  },
  // A phone's fp16 mediump, emulated (EMULATE_MEDIUMP): every step rounded to half, the eye
  // vector and the normal too, before and after normalising (as the chunk's blinnPhong does and
  // the reference's addLight with half.js's toHalf). A highlight at shininess 60 and a narrow
  // one at 1000, where the rounding of n and e moves it by many levels.
  'emulated mediump (EMULATE_MEDIUMP), two lights, point and directional, shininess 60': {
    lights: [LIGHT.point, LIGHT.directional],
    field: FACING,
    shininess: 60,
    half: true,
    perFragmentOnly: true,
  },
  'emulated mediump (EMULATE_MEDIUMP), three lights, shininess 1000': {
    lights: [LIGHT.point, LIGHT.directional, LIGHT.near],
    field: [0.3, 0, 0, 0, 0.3, 0, 0, 0, 1],
    shininess: 1000,
    half: true,
    perFragmentOnly: true,
  },
};

/**
 * The eye-space normal the variant's fragment takes at (x, y), before normalising: the patch's
 * (normal matrix times dP/du x dP/dv at the interpolated, clamped (u, v)) where it is not
 * degenerate, else the interpolated one; turned on a back face where `turn`.
 * @param {{ field: number[], patch?: any }} spec @param {number[]} P @param {boolean} turn
 */
function fragmentNormal(spec, P, turn) {
  const F = spec.field;
  let N = [
    F[0] * P[0] + F[1] * P[1] + F[2],
    F[3] * P[0] + F[4] * P[1] + F[5],
    F[6] * P[0] + F[7] * P[1] + F[8],
  ];
  if (spec.patch) {
    const w = spec.patch.uv;
    const clamp = (/** @type {number} */ t) => Math.min(1, Math.max(0, t));
    const u = clamp(w[0] * P[0] + w[1] * P[1] + w[2]);
    const v = clamp(w[3] * P[0] + w[4] * P[1] + w[5]);
    const du = new Float64Array(3);
    const dv = new Float64Array(3);
    evalPatch(spec.patch.points, [...Array(16).keys()], u, v, undefined, du, dv);
    const c = [
      du[1] * dv[2] - du[2] * dv[1],
      du[2] * dv[0] - du[0] * dv[2],
      du[0] * dv[1] - du[1] * dv[0],
    ];
    // lit.frag's PATCH_NORMAL_MIN: below it the interpolated normal.
    if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] > 1e-4) {
      const m = NORMAL_MATRIX;
      N = [0, 1, 2].map((i) => m[i] * c[0] + m[3 + i] * c[1] + m[6 + i] * c[2]);
    }
  }
  return turn ? N.map((x) => -x) : N;
}

/**
 * The reference's sum over the lights at an eye-space point of the grid, 8-bit per channel.
 * @param {LitCase & { twoTone?: boolean, backAmbientProduct?: number[], backDiffuseProduct?: number[] }} spec
 * @param {number} x @param {number} y
 * @param {{ turn: boolean, attenuate: boolean }} variant
 */
function litReference(spec, x, y, { turn, attenuate }) {
  const P = [f(x), f(y), -2];
  const N = fragmentNormal(spec, P, turn);
  const out = new Float64Array(3);
  for (const light of spec.lights) {
    const t = createLightTerms();
    const twoToneBack = spec.twoTone && spec.back;
    t.ambientProduct.set(twoToneBack ? (spec.backAmbientProduct ?? []) : light.ambientProduct);
    t.diffuseProduct.set(twoToneBack ? (spec.backDiffuseProduct ?? []) : light.diffuseProduct);
    t.specularProduct.set(light.specularProduct);
    t.position.set(light.position);
    t.attenuation.set(attenuate ? light.attenuation : [1, 0, 0]);
    const p = t.position;
    const w = p[3] === 0 ? 0 : 1;
    const L = w ? [p[0] - P[0], p[1] - P[1], p[2] - P[2]] : [p[0], p[1], p[2]];
    addLight(
      out,
      N,
      L,
      [-P[0], -P[1], -P[2]],
      w,
      t,
      spec.shininess,
      !!spec.ambientAttenuated,
      spec.half ? toHalf : undefined,
    );
  }
  return [...out].map((v) => Math.min(1, Math.max(0, v)) * 255);
}

/**
 * @param {import('../../src/shading/features.js').Features} features
 * @param {any} spec what the probe draws
 * @param {{ perVertex: boolean, turn: boolean, attenuate: boolean, lights: number }} expectations
 * @param {string} name
 */
async function compareLit(features, spec, expectations, name) {
  const r = await page.evaluate((s) => window.runProbe(s), {
    ...spec,
    features,
    modelView: Array.from(MODEL_VIEW),
  });
  expect(r.error).toBe(0);
  // The variant the table made: its light count compiled in, each light's array that long.
  if (features.shading !== 'surface') {
    expect(r.defines.NUM_LIGHTS).toBe(expectations.lights);
    expect(r.uniforms.lightPosition).toBe(expectations.lights);
    expect(!!r.defines.NO_ATTENUATION).toBe(!expectations.attenuate);
  }
  const d = check(
    r,
    expectations.perVertex,
    (x, y) => litReference(spec, x, y, expectations),
    ` (${features.shading}: ${Object.entries(r.defines)
      .filter(([, v]) => v !== false)
      .map(([k, v]) => (v === true ? k : `${k}=${v}`))
      .join(' ')})`,
  );
  worstSeen[name] = Math.max(worstSeen[name] ?? 0, d);
}

/** @param {'phong'|'gouraud'} shading @param {string} name */
function litCase(shading, name) {
  const c = LIT_CASES[name];
  const attenuated = c.attenuated ?? true;
  /** @type {import('../../src/shading/features.js').Features} */
  const features = {
    shading,
    lights: c.lights.length,
    attenuated,
    ambientAttenuated: !!c.ambientAttenuated,
  };
  if (shading === 'phong') {
    features.doubleSided = !!c.doubleSided;
    if (c.patch) features.patchNormals = true;
    if (c.half) features.mediump = true;
  }
  return compareLit(
    features,
    c,
    {
      perVertex: shading === 'gouraud',
      turn: shading === 'phong' && !!c.doubleSided && !!c.back,
      attenuate: attenuated,
      lights: c.lights.length,
    },
    `lit ${shading}${c.half ? ' mediump' : ''}`,
  );
}

describe('lit shaders per fragment (lit.*: Phong) match the reference at every pixel', () => {
  for (const name of Object.keys(LIT_CASES)) it(name, () => litCase('phong', name));
});

describe('lit shaders per vertex (lit.*: PER_VERTEX) match the reference at the vertices', () => {
  for (const [name, c] of Object.entries(LIT_CASES))
    if (!c.perFragmentOnly) it(name, () => litCase('gouraud', name));
  // (Why the double-sided and patch-normal cases are not here: per vertex there is no fragment
  // normal to turn or to evaluate, and the table says so.)
  it('has no double-sided or patch-normal variant: the table refuses them', () => {
    expect(() => programFor({ shading: 'gouraud', lights: 2, doubleSided: true })).toThrow();
    expect(() => programFor({ shading: 'gouraud', lights: 2, patchNormals: true })).toThrow();
  });
});

/** The geometry pages' one light (lit.* without LIGHTS: N, L, E interpolated unnormalised). */
const SURFACE_CASES = {
  'one point light, attenuated': { features: {}, back: false, turn: false },
  'double-sided (DOUBLE_SIDED), a back face: lit with the normal turned': {
    features: { doubleSided: true },
    back: true,
    turn: true,
  },
  'two-tone (TWO_TONE), a back face: its own colour, the normal turned': {
    features: { twoTone: true },
    back: true,
    turn: true,
  },
  'two-tone (TWO_TONE), a front face: the front colour': {
    features: { twoTone: true },
    back: false,
    turn: false,
  },
};

describe('lit shaders for the geometry pages (lit.*: one light) match the reference at every pixel', () => {
  for (const [name, c] of Object.entries(SURFACE_CASES))
    it(name, () => {
      const spec = {
        lights: [LIGHT.near],
        field: c.back ? TURNED_AWAY : FACING,
        shininess: 45,
        back: c.back,
        twoTone: !!c.features.twoTone,
        backAmbientProduct: [0.1, 0.02, 0.02, 1],
        backDiffuseProduct: [0.5, 0.1, 0.05, 1],
      };
      return compareLit(
        { shading: 'surface', ...c.features },
        spec,
        { perVertex: false, turn: c.turn, attenuate: true, lights: 1 },
        'surface',
      );
    });
});
