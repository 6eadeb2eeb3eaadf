/**
 * Implicit surfaces f(x, y, z) = 0 (slides "Vetor normal à esfera", "Superfícies implícitas"):
 * on the left rendered exactly by ray marching, the normal being the analytic gradient; on the
 * right the same surface tessellated from its parametric form. Below, the error of the
 * central-difference gradient against the analytic one as the step varies.
 */
import { mat4, vec3 } from 'gl-matrix';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid, torus, superellipsoid } from '../geometry/surfaces.js';
import {
  implicitSphere,
  implicitEllipsoid,
  implicitTorus,
  implicitSuperquadric,
  gradientErrorByStep,
  DEFAULT_STEP,
} from '../geometry/implicit.js';
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { BACKGROUND, FULL_SCREEN } from '../app/scene/scene.js';
import { createMeshScene } from '../app/scene/meshScene.js';
import {
  createFrameUniforms,
  updateMatrices,
  updateLight,
  oneLightValues,
} from '../shading/frame.js';
import { createViews } from '../app/scene/viewports.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { modelOptions } from '../app/ui/names.js';
// The page's text: Markdown a language, beside this file (implicit/text.pt.md, text.en.md).
import TEXT from './implicit/text.md';

const AXES = [1.2, 0.8, 0.6];
const TORUS = [1, 0.4];
const SQ = [0.5, 0.5];

/**
 * The surfaces, with f and ∇f as the page shows them, and whether central differences have a
 * bias on them (a third derivative that is not zero: not on a quadratic).
 * @type {Record<string, { id: number, shape: number[], f: string, grad: string, biased: boolean,
 *   implicit: () => any, parametric: () => any }>}
 */
const SURFACES = {
  sphere: {
    id: 0,
    shape: [1, 1, 1],
    f: 'f = x² + y² + z² − 1',
    grad: '∇f = (2x, 2y, 2z) = 2p',
    biased: false,
    implicit: () => implicitSphere(),
    parametric: () => ellipsoid(1, 1, 1),
  },
  ellipsoid: {
    id: 1,
    shape: AXES,
    f: `f = (x/${AXES[0]})² + (y/${AXES[1]})² + (z/${AXES[2]})² − 1`,
    grad: `∇f = (2x/${AXES[0]}², 2y/${AXES[1]}², 2z/${AXES[2]}²)`,
    biased: false,
    implicit: () => implicitEllipsoid(...AXES),
    parametric: () => ellipsoid(...AXES),
  },
  torus: {
    id: 2,
    shape: [...TORUS, 0],
    f: `f = (q − ${TORUS[0]})² + z² − ${TORUS[1]}²,  q = √(x² + y²)`,
    grad: `∇f = (2(q − ${TORUS[0]}) x/q, 2(q − ${TORUS[0]}) y/q, 2z)`,
    biased: true,
    implicit: () => implicitTorus(...TORUS),
    parametric: () => torus(...TORUS),
  },
  superquadric: {
    id: 3,
    shape: [...SQ, 0],
    // With ε1 = ε2 = 0.5: (|x|^(2/ε2) + |y|^(2/ε2))^(ε2/ε1) + |z|^(2/ε1) − 1 = x⁴ + y⁴ + z⁴ − 1.
    f: 'f = x⁴ + y⁴ + z⁴ − 1  (ε1 = ε2 = 0.5)',
    grad: '∇f = (4x³, 4y³, 4z³)',
    biased: true,
    implicit: () => implicitSuperquadric(...SQ),
    parametric: () => superellipsoid({ e1: SQ[0], e2: SQ[1] }),
  },
};

const TESSELLATED = Object.freeze({ label: 'tessellated' });

const STEPS = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3, DEFAULT_STEP, 1e-2, 1e-1, 0.5];

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** @param {number} e an integer, written as an exponent: -7 -> ⁻⁷ */
const exponent = (e) =>
  (e < 0 ? '⁻' : '') + [...String(Math.abs(e))].map((d) => SUPERSCRIPT[Number(d)]).join('');

/**
 * A step h as the page writes it everywhere (table, verdict, text): a power, 10⁻⁷, 5·10⁻¹, and
 * the default step as what it is, 2⁻⁸.
 * @param {number} h
 */
function stepText(h) {
  if (h === DEFAULT_STEP) return `2${exponent(Math.round(Math.log2(h)))}`;
  const e = Math.floor(Math.log10(h) + 1e-9);
  const m = Math.round(h / 10 ** e);
  return m === 1 ? `10${exponent(e)}` : `${m}·10${exponent(e)}`;
}

/** An angle in degrees as the table writes it (English form; numbers() makes the Portuguese). */
const degrees = (/** @type {number} */ d) => `${d.toExponential(2)}°`;

/**
 * @typedef {{ h: number, mean: number, max: number }} StepRow
 */

/**
 * What the table shows on a quadric (no bias): only rounding, largest at the smallest step, and
 * far below its decimal neighbours at 2⁻⁸ when it is (x ± 2⁻⁸ is exact in float32 for most
 * coordinates, x ± 10⁻³ for none), as measured here.
 * @param {StepRow[]} rows  in the order of STEPS @param {StepRow} best
 * @returns {import('../app/ui/i18n.js').Msg}
 */
function unbiasedVerdict(rows, best) {
  const first = rows[0];
  const i = rows.findIndex((r) => r.h === DEFAULT_STEP);
  // How far below its decimal neighbours the power of 2 is (above 1: a dip in the table).
  const dip = Math.min(rows[i - 1].mean, rows[i + 1].mean) / rows[i].mean;
  const far = dip >= 10;
  const largest = numbers(degrees(first.mean));
  const smallest = stepText(first.h);
  const pow2 = stepText(DEFAULT_STEP);
  return {
    pt:
      `Sem viés: f é quadrática (f‴ = 0), e as diferenças centrais seriam exatas para qualquer h; só resta o arredondamento, maior no menor passo (${largest.pt} em h\u00a0=\u00a0${smallest}) e muito menor nos grandes. ` +
      (dip > 1
        ? `Não cai por igual: em h\u00a0=\u00a0${pow2}, uma potência de 2, o erro fica ${far ? 'bem abaixo' : 'abaixo'} dos passos decimais vizinhos, porque x ± ${pow2} é exato em float32 para a maioria das coordenadas (x ± 10⁻³ não é para nenhuma). `
        : '') +
      `Aqui o melhor é h\u00a0=\u00a0${stepText(best.h)}.`,
    en:
      `No bias: f is quadratic (f‴ = 0), so central differences would be exact for any h; only rounding is left, largest at the smallest step (${largest.en} at h\u00a0=\u00a0${smallest}) and far smaller at the large ones. ` +
      (dip > 1
        ? `It does not fall evenly: at h\u00a0=\u00a0${pow2}, a power of 2, the error is ${far ? 'far below' : 'below'} the decimal steps beside it, because x ± ${pow2} is exact in float32 for most coordinates (x ± 10⁻³ is for none). `
        : '') +
      `Here the best is h\u00a0=\u00a0${stepText(best.h)}.`,
  };
}

/**
 * What the table shows where f‴ ≠ 0: the bias's h² at the large steps (the measured ratio from
 * 10⁻² to 10⁻¹), rounding at the small ones, and the step between that is best here.
 * @param {StepRow[]} rows @param {StepRow} best
 * @returns {import('../app/ui/i18n.js').Msg}
 */
function biasedVerdict(rows, best) {
  const a = /** @type {StepRow} */ (rows.find((r) => r.h === 1e-2));
  const b = /** @type {StepRow} */ (rows.find((r) => r.h === 1e-1));
  const ratio = numbers(`×${Math.round(b.mean / a.mean)}`);
  const span = `h\u00a0=\u00a0${stepText(a.h)}`;
  const to = stepText(b.h);
  return {
    pt: `Com viés: f‴ ≠ 0 nesta superfície. Nos passos grandes o erro cresce com h² (medido: ${ratio.pt} de ${span} a ${to}, onde h² dá ×100); nos pequenos, domina o arredondamento. O melhor passo equilibra os dois (aqui h\u00a0=\u00a0${stepText(best.h)}).`,
    en: `Biased: f‴ ≠ 0 on this surface. At the large steps the error grows as h² (measured: ${ratio.en} from ${span} to ${to}, where h² gives ×100); at the small ones, rounding takes over. The best step balances the two (here h\u00a0=\u00a0${stepText(best.h)}).`,
  };
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const scene = createMeshScene(ctx);
    const { values: params } = ctx.declare(
      [
        {
          key: 'surface',
          type: 'choice',
          value: 'sphere',
          rebuild: true,
          options: modelOptions(['sphere', 'ellipsoid', 'torus', 'superquadric']),
          label: { pt: 'superfície', en: 'surface' },
        },
        {
          key: 'tessellation',
          type: 'number',
          value: 24,
          min: 4,
          max: 64,
          integer: true,
          url: false,
          rebuild: true,
          label: { pt: 'tesselação', en: 'tessellation' },
        },
      ],
      { rebuild: () => build() },
    );
    /** @type {Record<string, import('../gl/program.js').ProgramInfo>} */
    const marchers = {};
    const u = createFrameUniforms(1);
    const vp = mat4.create();
    const inv = mat4.create();
    const eye = vec3.create();
    const values = {
      ...oneLightValues(u),
      inverseViewProjection: inv,
      viewMatrix: u.view,
      eyePosition: eye,
      shape: new Float32Array(3),
      background: BACKGROUND,
    };
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let mesh = null;
    /** The exact view: a full-screen pass that marches rays to the surface (no depth test). */
    /** @type {import('../app/scene/scene.js').Item} */
    const exact = {
      mesh: FULL_SCREEN_QUAD,
      program: undefined,
      uniforms: values,
      state: FULL_SCREEN,
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    const formula = el('p', { class: 'formula', 'data-testid': 'formula' }, ctx.text);
    const verdict = el('p', { 'data-testid': 'cd-verdict' }, ctx.text);
    const table = el('table', { 'data-testid': 'cd-errors' }, ctx.text);
    const build = () => {
      const s = SURFACES[params.surface];
      values.shape.set(s.shape);
      marchers[params.surface] ??= ctx.scene.programFiles('fullscreen.vert', 'raymarch.frag', {
        SURFACE: s.id,
      });
      const n = Math.round(params.tessellation);
      const m = tessellate(s.parametric(), { nu: 2 * n, nv: n });
      mesh = m;
      // Central differences against the analytic gradient, at the tessellation's vertices.
      const rows = gradientErrorByStep(s.implicit(), m.positions, STEPS);
      tableHead(ctx, table, [
        { pt: 'passo h', en: 'step h' },
        { pt: 'erro médio', en: 'mean error' },
        { pt: 'erro máximo', en: 'max error' },
        { pt: '', en: '' },
      ]);
      formula.textContent = `${s.f};   ${s.grad}`;
      // The step the table marks is the one measured best here, not the textbook's.
      const best = rows.reduce((a, r) => (r.mean < a.mean ? r : a), rows[0]);
      ctx.bindText(verdict, s.biased ? biasedVerdict(rows, best) : unbiasedVerdict(rows, best));
      for (const r of rows) {
        // The best row in bold, and said in words at its end (not by colour alone).
        const tr = el('tr', r === best ? { class: 'best', style: 'font-weight: bold' } : {}, table);
        numberCell(ctx, tr, stepText(r.h));
        numberCell(ctx, tr, degrees(r.mean));
        numberCell(ctx, tr, degrees(r.max));
        const mark = el('td', { style: 'white-space: nowrap' }, tr);
        if (r === best) ctx.bindText(mark, { pt: '← o melhor', en: '← the best' });
      }
      ctx.invalidate();
    };
    ctx.bindLecture(ctx.text, TEXT, {
      formula: formula,
      verdict: verdict,
      errors: table,
    });
    build();
    const views = createViews(ctx, 2, 1, [
      { pt: 'exata (ray marching)', en: 'exact (ray marching)' },
      { pt: 'tesselada', en: 'tessellated' },
    ]);
    return {
      params,
      draw() {
        scene.begin();
        const vps = views.layout();
        // (Indexed, not destructured: destructuring an array makes an iterator every frame.)
        const r0 = vps[0];
        ctx.orbit.viewMatrix(u.view);
        updateMatrices(u, r0[2] / r0[3]);
        updateLight(u, 0, scene.light, scene.material);
        mat4.multiply(vp, u.projectionMatrix, u.view);
        mat4.invert(inv, vp);
        vec3.copy(eye, ctx.orbit.eye);
        values.shininess = scene.material.shininess;
        exact.program = marchers[params.surface];
        exact.viewport = vps[0];
        ctx.scene.draw(exact);
        scene.draw(/** @type {any} */ (mesh), vps[1], TESSELLATED);
        views.place();
      },
    };
  },
};
