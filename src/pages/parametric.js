/**
 * Normals of parametric surfaces, n = dP/du x dP/dv (slides "Equação paramétrica da elipsóide",
 * "Superfícies paramétricas", "Klein bottle", "Supertoróides"): the ellipsoid with analytic
 * partials (and the limit at its poles), the Klein bottle exactly as the slide's code (central
 * differences, double-sided), Barr's supertoroids with robust normals, and a field of supertoroid
 * glyphs from a synthetic tensor field. "Show the normals" (URL `vectors=1`, with `resolution`)
 * draws each vertex's normal as a segment: at the ellipsoid's poles every copy of the pole vertex
 * shows the same limit direction.
 */
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid, ellipsoidGradient, kleinBottle, supertoroid } from '../geometry/surfaces.js';
import { fitToSphere, weldIndexed } from '../geometry/mesh.js';
import { angularError } from '../geometry/normals.js';
import { orient } from '../geometry/orientation.js';
import { glyphField } from '../geometry/glyphs.js';
import { normalSegments, normalLength } from '../geometry/normalLines.js';
import { createMeshScene, NORMAL_COLOURS, lines } from '../app/scene/meshScene.js';
import { el } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { modelOptions, NAMES } from '../app/ui/names.js';
// The page's text: Markdown a language, beside this file (parametric/text.pt.md, text.en.md).
import TEXT from './parametric/text.md';

const DOUBLE = Object.freeze({ doubleSided: true });
const SINGLE = Object.freeze({});
/**
 * Supertoroids with small exponents crowd whole rows of the grid into their corners: long sliver
 * triangles, thinner than the rasteriser's sub-pixel grid, whose winding flips once snapped to it.
 * Culled as back faces, they left a dotted crack through which the background showed (e1 = e2 =
 * 0.05, resolution 128). Drawn without culling, a closed mesh covers its whole silhouette whatever
 * its triangles' winding, and a flipped sliver is shaded with its own (outward) normals. Only
 * while both exponents are at most 2 (convex cross-sections): above, the arms of the star-shaped
 * sections are thinner than the depth buffer can separate, and the hidden back faces would fight
 * through the front ones, so those are culled as usual.
 */
const UNCULLED = Object.freeze({ cull: false });

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const scene = createMeshScene(ctx);
    const ELLIPSOID = NAMES.ellipsoid;
    const SUPERTOROID = NAMES.supertoroid;
    const isEllipsoid = (/** @type {any} */ v) => v.surface === 'ellipsoid';
    const isSupertoroid = (/** @type {any} */ v) => v.surface === 'supertoroid';
    /** @type {import('../app/panel/params.js').NumberParam[]} */
    const axes = ['a', 'b', 'c'].map((key, i) => ({
      key,
      type: 'number',
      value: [1.5, 1, 0.6][i],
      min: 0.1,
      max: 3,
      step: 0.05,
      rebuild: true,
      folder: ELLIPSOID,
      applies: isEllipsoid,
      label: { pt: `semieixo ${key}`, en: `semi-axis ${key}` },
    }));
    /** @type {import('../app/panel/params.js').NumberParam[]} */
    const exponents = ['e1', 'e2'].map((key, i) => ({
      key,
      type: 'number',
      value: [0.3, 3][i],
      // Where the normals are measured to hold (tests/unit/surfaces.test.js, lab-extremes.js).
      min: 0.01,
      max: 20,
      step: 0.01,
      rebuild: true,
      folder: SUPERTOROID,
      applies: isSupertoroid,
      label: { pt: `expoente ε${i + 1}`, en: `exponent ε${i + 1}` },
    }));
    const { values: params } = ctx.declare(
      [
        {
          key: 'surface',
          type: 'choice',
          value: 'ellipsoid',
          rebuild: true,
          options: modelOptions(['ellipsoid', 'klein', 'supertoroid', 'glyphs']),
          label: { pt: 'superfície', en: 'surface' },
        },
        {
          key: 'resolution',
          type: 'number',
          value: 48,
          min: 4,
          max: 128,
          integer: true,
          rebuild: true,
          applies: (v) => v.surface !== 'glyphs',
          label: { pt: 'resolução', en: 'resolution' },
        },
        {
          key: 'normals',
          type: 'choice',
          value: 'analytic',
          url: false,
          rebuild: true,
          // The Klein bottle is the slide's code (differences only); the glyphs are analytic.
          applies: (v) => isEllipsoid(v) || isSupertoroid(v),
          options: [
            { value: 'analytic', label: { pt: 'analíticas', en: 'analytic' } },
            {
              value: 'central differences',
              label: { pt: 'diferenças centrais', en: 'central differences' },
            },
          ],
          label: { pt: 'normais', en: 'normals' },
        },
        ...axes,
        ...exponents,
        {
          key: 'vectors',
          type: 'boolean',
          value: false,
          rebuild: true,
          label: { pt: 'mostrar as normais', en: 'show the normals' },
        },
      ],
      { rebuild: () => build() },
    );
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let shown = null;
    /** @type {import('../gl/buffers.js').Mesh|null} the normals as segments, when shown */
    let normalLines = null;
    const info = el('p', { 'data-testid': 'info' });
    // The slide's formulas, then what the chosen surface measured.
    ctx.bindLecture(ctx.text, TEXT, { info: info });
    const build = () => {
      const n = Math.round(params.resolution);
      const analytic = params.normals === 'analytic';
      let mesh;
      /** @type {import('../app/ui/i18n.js').Msg} */
      let msg;
      if (params.surface === 'glyphs') {
        mesh = glyphField();
        msg = {
          pt: `${mesh.indices.length / 3} triângulos em 35 glifos.`,
          en: `${mesh.indices.length / 3} triangles in 35 glyphs.`,
        };
      } else if (params.surface === 'ellipsoid') {
        const { a, b, c } = params;
        const m = tessellate(ellipsoid(a, b, c), { nu: 2 * n, nv: n, analytic });
        const ref = new Float32Array(m.positions.length);
        const g = [0, 0, 0];
        for (let i = 0; i < ref.length; i += 3) {
          ellipsoidGradient(g, m.positions.subarray(i, i + 3), a, b, c);
          const l = Math.hypot(...g);
          ref.set([g[0] / l, g[1] / l, g[2] / l], i);
        }
        const e = angularError(/** @type {Float32Array} */ (m.normals), ref);
        mesh = m;
        msg = {
          pt: numbers(
            `Pu × Pv aponta para dentro nesta ordem de parâmetros (usamos −Pu × Pv) e se anula nos polos, onde usamos o limite (${m.stats.limit} vértices). Erro contra o gradiente (x/a², y/b², z/c²): máximo ${e.max.toExponential(2)}°.`,
          ).pt,
          en: `Pu × Pv points inwards in this parameter order (we use −Pu × Pv) and vanishes at the poles, where the limit is used (${m.stats.limit} vertices). Error against the gradient (x/a², y/b², z/c²): max ${e.max.toExponential(2)}°.`,
        };
      } else if (params.surface === 'klein') {
        const m = tessellate(kleinBottle(), { nu: 2 * n, nv: n, analytic: false });
        const w = weldIndexed(m.positions, m.indices, 1e-4);
        const r = orient(w.indices);
        mesh = m;
        msg = {
          pt: `O código do slide, com diferenças centrais (h = 2⁻¹⁷ do intervalo). Em u = π a derivada dP/du salta (a normal dobra até ~10°, exceto em v = π/2, 3π/2). Orientável? ${r.orientable ? 'sim' : 'não'}: desenhada dos dois lados.`,
          en: `The slide's code, with central differences (h = 2⁻¹⁷ of the range). At u = π dP/du jumps (the normal kinks by up to ~10°, except at v = π/2, 3π/2). Orientable? ${r.orientable ? 'yes' : 'no'}: drawn double-sided.`,
        };
      } else {
        const m = tessellate(supertoroid({ e1: params.e1, e2: params.e2 }), {
          nu: 2 * n,
          nv: 2 * n,
          analytic,
        });
        mesh = m;
        msg = {
          pt: `Expoentes ε1 = ${params.e1}, ε2 = ${params.e2}. As derivadas têm |cos w|^(m−1), infinito em cos w = 0 para m < 1: a normal vem da forma fechada de Barr, calculada em (sinal, log) para nunca dar NaN. Com expoentes pequenos, fileiras inteiras da grade se juntam nos cantos em triângulos finíssimos, cuja orientação se inverte na grade de subpixels do rasterizador: desenhada sem descarte de faces traseiras, a superfície fechada cobre toda a sua silhueta.`,
          en: `Exponents ε1 = ${params.e1}, ε2 = ${params.e2}. The partials hold |cos w|^(m−1), infinite at cos w = 0 for m < 1: the normal comes from Barr's closed form, computed as (sign, log) so it is never NaN. With small exponents whole rows of the grid crowd into the corners as very thin triangles, whose winding flips on the rasteriser's sub-pixel grid: drawn without back-face culling, the closed surface covers its whole silhouette.`,
        };
      }
      if (params.surface !== 'glyphs') fitToSphere(mesh.positions, 1.4);
      shown = mesh;
      normalLines = params.vectors
        ? lines(
            normalSegments(
              mesh.positions,
              /** @type {Float32Array} */ (mesh.normals),
              0.6 * normalLength(mesh.positions),
            ),
          )
        : null;
      ctx.bindText(info, msg);
      ctx.invalidate();
    };
    build();
    return {
      params,
      draw() {
        const opts =
          params.surface === 'klein'
            ? DOUBLE
            : params.surface === 'supertoroid' && Math.max(params.e1, params.e2) <= 2
              ? UNCULLED
              : SINGLE;
        scene.drawFull(/** @type {any} */ (shown), opts);
        if (normalLines) scene.drawLines(normalLines, scene.fullRect(), NORMAL_COLOURS.vertex);
      },
    };
  },
};
