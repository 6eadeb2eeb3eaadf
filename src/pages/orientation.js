/**
 * Consistent orientation and the triangle normal (slides "Orientação consistente",
 * "Normal de um triângulo"): front faces orange, back faces blue (gl_FrontFacing); each
 * triangle's normal (p1 − p0) × (p2 − p0), in stored order, drawn from its centroid; some
 * triangles flipped on purpose (their normals point inward); a button repairs them by flipping
 * across shared edges, and the report says when that cannot work (Möbius strip, Klein bottle).
 */
import { weldIndexed, fitToSphere } from '../geometry/mesh.js';
import { checkOrientation, orient } from '../geometry/orientation.js';
import { flatShaded } from '../geometry/normals.js';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid, torus, mobiusStrip, kleinBottle } from '../geometry/surfaces.js';
import { faceNormalSegments, normalLength } from '../geometry/normalLines.js';
import { createMeshScene, lines, NORMAL_COLOURS } from '../app/scene/meshScene.js';
import { el } from '../app/ui/dom.js';
import { modelOptions } from '../app/ui/names.js';
// The page's text: Markdown a language, beside this file (orientation/text.pt.md, text.en.md).
import TEXT from './orientation/text.md';

/** @type {Record<string, () => import('../geometry/parametric.js').ParametricSurface>} */
const MODELS = {
  sphere: () => ellipsoid(1, 1, 1),
  torus: () => torus(1, 0.4),
  mobius: () => mobiusStrip(0.4),
  klein: () => kleinBottle(),
};

/** Flip every triangle whose (seeded) random draw falls below `share`. */
function scramble(
  /** @type {Uint16Array|Uint32Array} */ idx,
  /** @type {number} */ share,
  seed = 12345,
) {
  const out = idx.slice();
  let s = seed;
  for (let t = 0; t < out.length; t += 3) {
    s = (s * 16807) % 2147483647;
    if (s / 2147483647 < share) [out[t + 1], out[t + 2]] = [out[t + 2], out[t + 1]];
  }
  return out;
}

const TWO_TONE = Object.freeze({ twoTone: true });
/** The normals' length, a share of the model's radius: short enough to tell them apart. */
const NORMAL_SHARE = 0.09;

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const scene = createMeshScene(ctx);
    const { values: params } = ctx.declare(
      [
        {
          key: 'model',
          type: 'choice',
          value: 'sphere',
          rebuild: true,
          options: modelOptions(['sphere', 'torus', 'mobius', 'klein']),
          label: { pt: 'modelo', en: 'model' },
        },
        {
          key: 'flipped',
          type: 'number',
          value: 0.15,
          min: 0,
          max: 0.5,
          step: 0.01,
          url: false,
          rebuild: true,
          label: { pt: 'fração virada', en: 'share flipped' },
        },
        {
          key: 'normals',
          type: 'boolean',
          value: true,
          label: { pt: 'normais dos triângulos', en: 'triangle normals' },
        },
        {
          key: 'repair',
          type: 'action',
          run: () => repair(),
          label: { pt: 'reparar orientação', en: 'repair orientation' },
        },
        {
          key: 'scramble',
          type: 'action',
          run: () => reScramble(),
          label: { pt: 'virar outros', en: 'flip others' },
        },
      ],
      { rebuild: () => build() },
    );
    /** @type {{ positions: Float32Array, indices: Uint16Array|Uint32Array }} */
    let topo = { positions: new Float32Array(0), indices: new Uint16Array(0) };
    /** @type {Uint16Array|Uint32Array} */
    let current = new Uint16Array(0);
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let shown = null;
    /** Each triangle's normal from its centroid, in the current winding (lines). */
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let normals = null;
    const report = el('div', { 'data-testid': 'report' }, ctx.text);
    const verdict = el('p', { 'data-testid': 'verdict' }, ctx.text);
    /** The last repair's verdict goes when the triangles it spoke of do. */
    const noVerdict = () => ctx.bindText(verdict, { pt: '', en: '' });

    const upload = () => {
      shown = flatShaded({ positions: topo.positions, indices: current });
      normals = lines(
        faceNormalSegments(topo.positions, current, normalLength(topo.positions, NORMAL_SHARE)),
      );
      const r = checkOrientation(current);
      ctx.bindText(report, {
        pt: `Arestas internas: ${r.interiorEdges}; inconsistentes: ${r.inconsistentEdges}; de borda: ${r.boundaryEdges}; não-variedade: ${r.nonManifoldEdges}. ${r.consistent ? 'Orientação consistente.' : 'Orientação inconsistente.'}`,
        en: `Interior edges: ${r.interiorEdges}; inconsistent: ${r.inconsistentEdges}; boundary: ${r.boundaryEdges}; non-manifold: ${r.nonManifoldEdges}. ${r.consistent ? 'Consistently oriented.' : 'Not consistently oriented.'}`,
      });
      ctx.invalidate();
    };
    const build = () => {
      noVerdict();
      const g = tessellate(MODELS[params.model](), { nu: 32, nv: 16, normals: false });
      fitToSphere(g.positions, 1.3);
      const w = weldIndexed(g.positions, g.indices, 1e-5);
      topo = { positions: w.positions, indices: w.indices };
      current = scramble(topo.indices, params.flipped);
      upload();
    };
    const actions = {
      repair() {
        const r = orient(current, topo.positions);
        current = r.indices;
        ctx.bindText(
          verdict,
          r.orientable
            ? {
                pt: `Reparado: ${r.flipped} triângulos virados, ${r.components} componente(s).`,
                en: `Repaired: ${r.flipped} triangles flipped, ${r.components} component(s).`,
              }
            : {
                pt: `Impossível: a superfície não é orientável; restam ${r.conflicts} arestas inconsistentes, onde as cores se encontram.`,
                en: `Impossible: the surface is not orientable; ${r.conflicts} inconsistent edges remain, where the colours meet.`,
              },
        );
        upload();
      },
      scramble() {
        current = scramble(topo.indices, params.flipped, Math.floor(Math.random() * 1e9) + 1);
        noVerdict();
        upload();
      },
    };
    const repair = () => actions.repair();
    const reScramble = () => actions.scramble();

    ctx.bindLecture(ctx.text, TEXT, { report: report, verdict: verdict });
    build();
    if (ctx.params.has('repaired')) actions.repair();

    return {
      params,
      draw() {
        scene.begin();
        const rect = scene.fullRect();
        scene.draw(/** @type {any} */ (shown), rect, TWO_TONE);
        if (params.normals && normals) scene.drawLines(normals, rect, NORMAL_COLOURS.face);
      },
    };
  },
};
