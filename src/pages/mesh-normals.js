/**
 * Vertex normals by averaging (slides "Vetor normal", "Tonalização suave", "Tonalização de
 * malhas"): face normals on the left; on the right Gouraud's unweighted average (the slide's
 * n = (n1 + n2 + n3 + n4) / |...|), or the area- or angle-weighted average, with a crease angle
 * above which a vertex is split. On surfaces with analytic normals, each method's angular error.
 * URL: `model`, `crease`, `vectors=1`. "Show the normals" draws them as segments, as the slides
 * do: each face's from its centroid on the left, each vertex's on the right (after the split, one
 * per copy).
 */
import { weld, weldIndexed } from '../geometry/mesh.js';
import { vertexNormals, splitByCrease, angularError, flatShaded } from '../geometry/normals.js';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid, torus } from '../geometry/surfaces.js';
import { faceNormalSegments, normalSegments, normalLength } from '../geometry/normalLines.js';
import { createMeshScene, NORMAL_COLOURS, lines } from '../app/scene/meshScene.js';
import { createViews } from '../app/scene/viewports.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { modelOptions } from '../app/ui/names.js';
// The page's text: Markdown a language, beside this file (mesh-normals/text.pt.md, text.en.md).
import TEXT from './mesh-normals/text.md';

/**
 * A tessellated surface welded into one indexed mesh, with the analytic normal of each vertex.
 * @param {import('../geometry/parametric.js').ParametricSurface} s @param {number} nu @param {number} nv
 */
function weldedSurface(s, nu, nv) {
  const g = tessellate(s, { nu, nv });
  const { positions, indices, map } = weldIndexed(g.positions, g.indices, 1e-6);
  const analytic = new Float32Array(positions.length);
  for (let i = map.length - 1; i >= 0; i--)
    analytic.set(/** @type {Float32Array} */ (g.normals).subarray(i * 3, i * 3 + 3), map[i] * 3);
  return { positions, indices: /** @type {Uint32Array} */ (indices), analytic };
}

function cube() {
  const soup = [];
  const q = [
    [
      [1, -1, -1],
      [1, 1, -1],
      [1, 1, 1],
      [1, -1, 1],
    ],
    [
      [-1, -1, -1],
      [-1, -1, 1],
      [-1, 1, 1],
      [-1, 1, -1],
    ],
    [
      [-1, 1, -1],
      [-1, 1, 1],
      [1, 1, 1],
      [1, 1, -1],
    ],
    [
      [-1, -1, -1],
      [1, -1, -1],
      [1, -1, 1],
      [-1, -1, 1],
    ],
    [
      [-1, -1, 1],
      [1, -1, 1],
      [1, 1, 1],
      [-1, 1, 1],
    ],
    [
      [-1, -1, -1],
      [-1, 1, -1],
      [1, 1, -1],
      [1, -1, -1],
    ],
  ];
  for (const [a, b, c, d] of q) soup.push(a, b, c, a, c, d);
  const m = weld(soup.map((p) => p.map((x) => x * 0.7)).flat());
  return { positions: m.positions, indices: Uint32Array.from(m.indices), analytic: null };
}

/** The two views' draw options (their names in the scene report). */
const FLAT = Object.freeze({ label: 'flat' });
const SMOOTH = Object.freeze({ label: 'averaged' });

/** @type {Record<string, () => { positions: Float32Array, indices: Uint32Array, analytic: Float32Array|null }>} */
const MODELS = {
  sphere: () => weldedSurface(ellipsoid(1, 1, 1), 10, 6),
  torus: () => weldedSurface(torus(1, 0.4), 14, 8),
  cube,
};

const METHODS = /** @type {const} */ (['unweighted', 'area', 'angle']);
/** The weightings' names in both languages. */
const METHOD_LABELS = Object.freeze({
  unweighted: { pt: 'sem peso', en: 'unweighted' },
  area: { pt: 'por área', en: 'by area' },
  angle: { pt: 'por ângulo', en: 'by angle' },
});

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
          options: modelOptions(['sphere', 'torus', 'cube']),
          label: { pt: 'modelo', en: 'model' },
        },
        {
          key: 'weighting',
          type: 'choice',
          value: 'unweighted',
          url: false,
          rebuild: true,
          options: METHODS.map((value) => ({ value, label: METHOD_LABELS[value] })),
          label: { pt: 'ponderação', en: 'weighting' },
        },
        {
          key: 'crease',
          type: 'number',
          value: 180,
          min: 0,
          max: 180,
          step: 1,
          rebuild: true,
          label: { pt: 'ângulo de quina (°)', en: 'crease angle (°)' },
        },
        {
          key: 'vectors',
          type: 'boolean',
          value: false,
          label: { pt: 'mostrar as normais', en: 'show the normals' },
          change: () => buildLines(),
        },
      ],
      { rebuild: () => build() },
    );
    /** @type {import('../gl/buffers.js').Mesh[]} flat (left), averaged (right) */
    let shown = [];
    /** The normals as segments: face normals (left), vertex normals (right); built when shown. */
    /** @type {import('../gl/buffers.js').Mesh[]} */
    let normalLines = [];
    /** The model and its averaged mesh last built (what the segments show). */
    /** @type {{ m: { positions: Float32Array, indices: Uint32Array }, smooth: { positions: Float32Array, normals?: Float32Array } }|null} */
    let built = null;
    const buildLines = () => {
      normalLines = [];
      if (!params.vectors || !built) return;
      const { m, smooth } = built;
      const len = normalLength(m.positions);
      normalLines = [
        lines(faceNormalSegments(m.positions, m.indices, len)),
        lines(normalSegments(smooth.positions, /** @type {Float32Array} */ (smooth.normals), len)),
      ];
    };
    const table = el('table', { 'data-testid': 'errors' }, ctx.text);
    const build = () => {
      const m = MODELS[params.model]();
      // Left: flat (each triangle its own normal).
      const flat = flatShaded(m);
      // Right: averaged, split at the crease angle.
      const weighting = /** @type {'unweighted'|'area'} */ (
        params.weighting === 'angle' ? 'unweighted' : params.weighting
      );
      const smooth =
        params.crease < 180
          ? splitByCrease(m, params.crease, { weighting })
          : {
              positions: m.positions,
              indices: m.indices,
              normals: vertexNormals(m.positions, m.indices, {
                weighting: /** @type {any} */ (params.weighting),
              }),
            };
      shown = [flat, smooth];
      built = { m, smooth };
      buildLines();
      // Angular error of each method against the analytic normals.
      tableHead(ctx, table, [
        { pt: 'método', en: 'method' },
        { pt: 'erro médio', en: 'mean error' },
        { pt: 'erro máximo', en: 'max error' },
      ]);
      for (const w of METHODS) {
        const tr = el('tr', {}, table);
        ctx.bindText(el('td', {}, tr), METHOD_LABELS[w]);
        if (!m.analytic) {
          ctx.bindText(el('td', { colspan: '2' }, tr), {
            pt: 'sem normal analítica',
            en: 'no analytic normal',
          });
          continue;
        }
        const e = angularError(vertexNormals(m.positions, m.indices, { weighting: w }), m.analytic);
        numberCell(ctx, tr, `${e.mean.toFixed(3)}°`);
        numberCell(ctx, tr, `${e.max.toFixed(3)}°`);
      }
      ctx.invalidate();
    };
    ctx.bindLecture(ctx.text, TEXT, { errors: table });
    build();
    const views = createViews(ctx, 2, 1, [
      { pt: 'normais das faces', en: 'face normals' },
      { pt: 'normais médias por vértice', en: 'averaged vertex normals' },
    ]);
    return {
      params,
      draw() {
        scene.begin();
        const vps = views.layout();
        scene.draw(shown[0], vps[0], FLAT);
        scene.draw(shown[1], vps[1], SMOOTH);
        if (normalLines.length) {
          scene.drawLines(normalLines[0], vps[0], NORMAL_COLOURS.face);
          scene.drawLines(normalLines[1], vps[1], NORMAL_COLOURS.vertex);
        }
        views.place();
      },
    };
  },
};
