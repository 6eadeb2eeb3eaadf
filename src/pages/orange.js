/**
 * Modelling an orange (slides "Modelagem geométrica", "Modelando uma laranja" (both), "Exemplo",
 * "Mapeamento no pipeline"): the slides' progression side by side, an orange sphere, a textured
 * sphere, textured and bump-mapped, and displaced, all from one seeded 3-D field of dimples
 * (shading/orangeField.js, baked over (u, v)). Measured: how many triangles displacement needs
 * before it matches the bump-mapped orange at this view (error and frame time against
 * triangles, plotted), and how many fragments ran the texture lookup against the vertices and
 * the covered pixels, the orange seen whole and up close (counted by additive blending into a
 * float target). At the default 64 divisions the displaced view is under-sampled (a vertex every
 * 5.6°, a dimple's wave 8°): its highlight's star-shaped streaks are aliasing, and the text says
 * so.
 */
import { mat4 } from 'gl-matrix';
import { createViews } from '../app/scene/viewports.js';
import { orangeField, bakeOrange } from '../shading/orangeField.js';
import { byteError } from '../shading/imageFilters.js';
import { NO_CULL, DEFAULT_STATE, BACKGROUND } from '../gl/renderer.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { measureLater } from '../app/measure/measureLater.js';
import { summarize } from '../app/measure/stats.js';
import { numbersIn } from '../app/ui/i18n.js';
import { staleMark } from '../app/panel/staleMark.js';
import { createBumpSphere, unitSphere } from '../app/scene/bumpSphere.js';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';
// The page's text: Markdown a language, beside this file (orange/text.pt.md, text.en.md).
import TEXT from './orange/text.md';

/** The baked field's size, and the measurements' fixed image size (the text's heading says it). */
const FIELD_SIZE = [512, 256];
const MEASURE_SIZE = 256;
/** The displacement's tessellations tried (divisions in u; v gets half). */
const DIVISIONS = [16, 32, 64, 128, 256, 384];
/** The bump-mapped orange's divisions, which the displaced ones are measured against (the text says 64). */
const BASE_DIVISIONS = 64;
/** The measured frames' camera (made once: a timed frame allocates nothing). */
const WHOLE_EYE = Object.freeze([0, 0.8, 3.2]);
const ORIGIN = Object.freeze([0, 0, 0]);
const UP = Object.freeze([0, 1, 0]);

const STAGES = [
  { way: 'plain', name: { pt: 'esfera laranja', en: 'an orange sphere' } },
  { way: 'textured', name: { pt: 'com textura', en: 'textured' } },
  { way: 'bump', name: { pt: 'textura + rugosidade', en: 'textured + bump' } },
  { way: 'displace', name: { pt: 'deslocada', en: 'displaced' } },
];

/** The clear colour's bytes (the page's background, renderer.js). */
const BG = BACKGROUND.map((c) => Math.round(c * 255));
const isBackground = (/** @type {Uint8Array} */ px, /** @type {number} */ i) =>
  Math.abs(px[i] - BG[0]) + Math.abs(px[i + 1] - BG[1]) + Math.abs(px[i + 2] - BG[2]) < 4;

/**
 * Pixels inside both images' silhouettes, at least 3 pixels from either edge (a mask, one byte a
 * pixel). @param {Uint8Array} a @param {Uint8Array} b
 */
function interior(a, b) {
  const n = MEASURE_SIZE;
  let m = new Uint8Array(n * n);
  for (let i = 0; i < n * n; i++) m[i] = isBackground(a, i * 4) || isBackground(b, i * 4) ? 0 : 1;
  for (let pass = 0; pass < 3; pass++) {
    const e = new Uint8Array(n * n);
    for (let y = 1; y < n - 1; y++)
      for (let x = 1; x < n - 1; x++) {
        const i = y * n + x;
        e[i] = m[i] & m[i - 1] & m[i + 1] & m[i - n] & m[i + n];
      }
    m = e;
  }
  return m;
}
/** The image with the pixels outside `inside` set to 0. @param {Uint8Array} px @param {Uint8Array} inside */
function mask(px, inside) {
  const out = new Uint8Array(px.length);
  for (let i = 0; i < inside.length; i++)
    if (inside[i]) out.set(px.subarray(i * 4, i * 4 + 4), i * 4);
  return out;
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene } = ctx;
    const { values: params } = ctx.declare(
      [
        {
          key: 'amplitude',
          type: 'number',
          value: 0.005,
          min: 0,
          max: 0.05,
          step: 0.001,
          label: { pt: 'altura das covinhas', en: 'dimple height' },
        },
        {
          key: 'divisions',
          type: 'number',
          value: BASE_DIVISIONS,
          min: 8,
          max: 512,
          integer: true,
          rebuild: true,
          label: { pt: 'divisões (u)', en: 'divisions (u)' },
        },
        {
          key: 'measure',
          type: 'action',
          url: false,
          run: () => void later.run(),
          label: { pt: 'medir', en: 'measure' },
        },
      ],
      { rebuild: () => build(), changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const plotBox = el('div', { class: 'plot', 'data-testid': 'orange-plot' });
    describePlot(ctx, plotBox, {
      pt: 'Gráfico: o erro RMS (por dentro) da laranja deslocada e seus ms por quadro contra os triângulos; os números estão na tabela.',
      en: "Chart: the displaced orange's RMS error (inside) and its ms a frame against its triangles; the numbers are in the table.",
    });
    // The table with its stale note after it, in one box: the text's language switch moves the box.
    const curveBox = el('div');
    const curveTable = el('table', { 'data-testid': 'triangles', class: 'numbers' }, curveBox);
    const stale = staleMark(ctx, curveTable, params, ['amplitude'], (m) =>
      numbersIn({
        pt: `A curva foi medida com altura ${m[0]}; a altura mudou desde então: "medir" mede de novo.`,
        en: `The curve was measured at height ${m[0]}; the height has changed since: "measure" measures again.`,
      }),
    );
    const verdict = el('p', { 'data-testid': 'verdict' });
    const pipelineTable = el('table', { 'data-testid': 'fragments', class: 'numbers' });
    ctx.bindLecture(ctx.text, TEXT, {
      plot: plotBox,
      triangles: curveBox,
      verdict: verdict,
      fragments: pipelineTable,
    });

    const views = createViews(
      ctx,
      2,
      2,
      STAGES.map((s) => s.name),
    );
    const field = orangeField();
    const [fw, fh] = FIELD_SIZE;
    const baked = bakeOrange(field, fw, fh);
    const height = scene.floatTexture({ width: fw, height: fh, data: baked.heights }, 'dimples');
    const peel = scene.texture({ width: fw, height: fh, data: baked.peel }, 'peel');

    /** @type {Map<number, import('../gl/buffers.js').Mesh>} */
    const meshes = new Map();
    const sphereOf = (/** @type {number} */ n) => {
      let m = meshes.get(n);
      if (!m) {
        m = unitSphere(n);
        meshes.set(n, m);
      }
      return m;
    };
    let mesh = sphereOf(params.divisions);
    function build() {
      mesh = sphereOf(params.divisions);
      ctx.invalidate();
    }

    const sphere = createBumpSphere({
      heightSize: FIELD_SIZE,
      albedo: [0.98, 0.53, 0.08],
      near: 0.05,
    });
    const { values, view } = sphere;
    /** The orange's features, set in place per draw (the scene finds the program by value). */
    /** @type {import('../shading/features.js').Features} */
    const orange = { shading: 'bump' };
    const features = (/** @type {string} */ way) => {
      orange.colorMap = way !== 'plain';
      orange.tangentFrame = way === 'bump';
      orange.displace = way === 'displace';
      orange.countOut = way === 'count';
      return orange;
    };
    const textures = { height, colorMap: peel };
    /** @type {import('../app/scene/scene.js').Item} */
    const item = {
      mesh,
      features: orange,
      uniforms: values,
      state: DEFAULT_STATE,
      textures,
      viewport: [0, 0, 1, 1],
      label: 'orange',
    };
    const setCamera = (/** @type {number} */ aspect) => sphere.setCamera(aspect);

    /** @type {{ divisions: number, triangles: number, rms: number, over: number, ms: number, iqr: number }[]} */
    let curve = [];
    /** @type {{ view: string, fragments: number, covered: number, vertices: number }[]} */
    let pipeline = [];
    /** @type {any} */
    let plot = null;
    ctx.signal.addEventListener('abort', () => plot?.destroy());

    /** @type {Promise<{ curve: typeof curve, pipeline: typeof pipeline }>|null} */
    let running = null;
    /** A second press while a measurement runs waits for that one (they share the targets). */
    function measure() {
      running ??= measureOnce().finally(() => {
        running = null;
      });
      return running;
    }
    async function measureOnce() {
      const at = stale.snapshot();
      const t = scene.target('orange measure', MEASURE_SIZE, MEASURE_SIZE);
      const rect = /** @type {[number, number, number, number]} */ ([
        0,
        0,
        MEASURE_SIZE,
        MEASURE_SIZE,
      ]);
      // Every frame of the measurement sets the view, the target and the state it needs: the
      // page's own draws run while the timer's queries are read, and set theirs back.
      const render = (
        /** @type {string} */ way,
        /** @type {import('../gl/buffers.js').Mesh} */ m,
      ) => {
        mat4.lookAt(view, WHOLE_EYE, ORIGIN, UP);
        setCamera(1);
        values.amplitude = params.amplitude;
        item.target = t;
        item.viewport = rect;
        item.state = DEFAULT_STATE;
        scene.clear(t);
        item.features = features(way);
        item.mesh = m;
        scene.draw(item);
      };
      // Each picture is read once the GPU has drawn it (scene.gpuIdle), and each tessellation is
      // made and compared in a task of its own: the page answers meanwhile (no task of 200 ms).
      const gone = () => ctx.signal.aborted || scene.lost;
      const image = async () => {
        await scene.gpuIdle();
        const px = new Uint8Array(MEASURE_SIZE * MEASURE_SIZE * 4);
        if (!gone()) scene.read(t, rect, px);
        return px;
      };
      render('bump', sphereOf(BASE_DIVISIONS));
      const ref = await image();
      const one = new Uint8Array(4);
      /** @type {[number, number, number, number]} */
      const pixel = [0, 0, 1, 1];
      /** @type {{ divisions: number, triangles: number, rms: number, over: number, ms: number, mesh: import('../gl/buffers.js').Mesh }[]} */
      const measured = [];
      for (const n of DIVISIONS) {
        if (gone()) return { curve, pipeline };
        const m = sphereOf(n);
        render('displace', m);
        const got = await image();
        // Inside the silhouette only (3 pixels in from both images' edges): displacement moves
        // the silhouette, which bump mapping cannot, so the outline is left out of the
        // comparison of the shading (the page's text says so).
        const inside = interior(ref, got);
        const e = byteError(mask(ref, inside), mask(got, inside));
        let over = 0;
        let count = 0;
        for (let i = 0; i < got.length; i += 4) {
          if (!inside[i >> 2]) continue;
          count++;
          const d = Math.max(
            Math.abs(got[i] - ref[i]),
            Math.abs(got[i + 1] - ref[i + 1]),
            Math.abs(got[i + 2] - ref[i + 2]),
          );
          if (d > 1) over++;
        }
        measured.push({
          divisions: n,
          triangles: /** @type {Uint32Array} */ (m.indices).length / 3,
          // byteError averages over every pixel; the masked-out ones add 0: rescaled to the inside.
          rms: e.rmse * Math.sqrt((MEASURE_SIZE * MEASURE_SIZE) / Math.max(1, count)),
          over: over / Math.max(1, count),
          ms: NaN,
          mesh: m,
        });
      }
      // Fragments that ran: 1 each, added into a float target (no depth test: every fragment).
      const counter = scene.target('fragment count', MEASURE_SIZE, MEASURE_SIZE, {
        color: 'rgba32f',
        depth: 'none',
      });
      const px = new Float32Array(MEASURE_SIZE * MEASURE_SIZE * 4);
      /** @type {typeof pipeline} */
      const counted = [];
      for (const [name, eye] of /** @type {[string, [number, number, number]][]} */ ([
        ['whole', [0, 0.8, 3.2]],
        ['close', [0, 0.35, 1.45]],
      ])) {
        mat4.lookAt(view, eye, [0, 0, 0], [0, 1, 0]);
        setCamera(1);
        scene.clear(counter, [0, 0, 0, 0]);
        item.features = features('count');
        item.mesh = sphereOf(BASE_DIVISIONS);
        item.target = counter;
        item.state = { depth: false, blend: 'add' };
        scene.draw(item);
        await scene.gpuIdle();
        if (gone()) return { curve, pipeline };
        scene.read(counter, rect, px);
        let fragments = 0;
        let covered = 0;
        for (let i = 0; i < px.length; i += 4) {
          fragments += px[i];
          if (px[i] > 0) covered++;
        }
        counted.push({
          view: name,
          fragments,
          covered,
          vertices: sphereOf(BASE_DIVISIONS).positions.length / 3,
        });
      }
      item.state = DEFAULT_STATE;
      item.target = null;
      scene.dropTarget('fragment count');
      // Frame time: the one harness (gl/frameTimer.js), every tessellation once a round.
      const timed = await scene.frameTimer().time(
        measured.map((r) => ({
          name: String(r.divisions),
          draw: () => render('displace', r.mesh),
          finish: () => scene.read(t, pixel, one),
        })),
        { rounds: 7 },
      );
      if (ctx.signal.aborted || scene.lost) return { curve, pipeline };
      scene.dropTarget('orange measure');
      curve = measured.map(({ mesh: _, ...r }) => {
        const s = summarize(timed.wall[String(r.divisions)]);
        return { ...r, ms: s.median, iqr: s.iqr };
      });
      pipeline = counted;
      show();
      stale.measured(at);
      ctx.invalidate();
      return { curve, pipeline };
    }
    // The plot's legend in the page's language.
    ctx.onLang(() => {
      if (curve.length) show();
    });
    function show() {
      tableHead(ctx, curveTable, [
        { pt: 'divisões', en: 'divisions' },
        { pt: 'triângulos', en: 'triangles' },
        { pt: 'erro RMS por dentro (níveis)', en: 'RMS error inside (levels)' },
        { pt: 'pixels por dentro > 1/255', en: 'pixels inside > 1/255' },
        { pt: 'ms por quadro (mediana ± ½ IQR)', en: 'ms a frame (median ± ½ IQR)' },
      ]);
      for (const r of curve) {
        const tr = el('tr', {}, curveTable);
        for (const v of [
          String(r.divisions),
          r.triangles.toLocaleString('en-US'),
          r.rms.toFixed(2),
          `${(100 * r.over).toFixed(1)} %`,
          `${r.ms.toFixed(1)} ± ${(r.iqr / 2).toFixed(1)}`,
        ])
          numberCell(ctx, tr, v);
      }
      const enough = curve.find((r) => r.rms < 1);
      ctx.bindText(
        verdict,
        enough
          ? {
              pt: `O deslocamento precisa de ${enough.triangles.toLocaleString('pt-BR')} triângulos para ficar, em média, a menos de 1/255 da laranja com rugosidade (${(2 * BASE_DIVISIONS * (BASE_DIVISIONS >> 1)).toLocaleString('pt-BR')} triângulos); a silhueta, que a rugosidade não muda, fica diferente.`,
              en: `Displacement needs ${enough.triangles.toLocaleString('en-US')} triangles to come, on average, within 1/255 of the bump-mapped orange (${(2 * BASE_DIVISIONS * (BASE_DIVISIONS >> 1)).toLocaleString('en-US')} triangles); the silhouette, which bump mapping does not change, stays different.`,
            }
          : {
              pt: `Até ${curve.at(-1)?.triangles.toLocaleString('pt-BR')} triângulos o deslocamento não chega a 1/255 (RMS, por dentro) da laranja com rugosidade: a curva se achata em ${curve.at(-1)?.rms.toFixed(1).replace('.', ',')} níveis, o que a rugosidade deixa de fora (a superfície de fato se move: posições e silhueta), não o que mais triângulos acrescentariam; essa diferença cresce com a altura (com altura 0,001 os dois concordam a partir de uns 16 mil triângulos). Com poucos triângulos, o deslocamento perde as covinhas.`,
              en: `Up to ${curve.at(-1)?.triangles.toLocaleString('en-US')} triangles displacement does not come within 1/255 (RMS, inside) of the bump-mapped orange: the curve flattens at ${curve.at(-1)?.rms.toFixed(1)} levels, what bump mapping leaves out (the surface really moves: positions and silhouette), not what more triangles would add; that difference grows with the height (at height 0.001 the two agree from about 16 thousand triangles). With few triangles, displacement loses the dimples.`,
            },
      );
      tableHead(ctx, pipelineTable, [
        { pt: 'vista', en: 'view' },
        { pt: 'fragmentos que leram a textura', en: 'fragments that read the texture' },
        { pt: 'pixels cobertos', en: 'pixels covered' },
        { pt: 'vértices', en: 'vertices' },
      ]);
      for (const r of pipeline) {
        const tr = el('tr', {}, pipelineTable);
        ctx.bindText(
          el('td', {}, tr),
          r.view === 'whole' ? { pt: 'inteira', en: 'whole' } : { pt: 'de perto', en: 'up close' },
        );
        for (const v of [r.fragments, r.covered, r.vertices])
          numberCell(ctx, tr, v.toLocaleString('en-US'));
      }
      const compactNumber = new Intl.NumberFormat(ctx.t({ pt: 'pt-BR', en: 'en-US' }), {
        notation: 'compact',
      });
      loadUPlot(ctx).then((UPlot) => {
        if (!UPlot) return;
        plot?.destroy();
        plot = new UPlot(
          {
            width: Math.min(560, ctx.text.clientWidth || 560),
            height: 240,
            scales: { x: { time: false, distr: 3 }, err: { auto: true }, ms: { auto: true } },
            axes: themedAxes(ctx, [
              {
                label: ctx.t({ pt: 'triângulos', en: 'triangles' }),
                // Compact ("100 mil", "1 mi"; "100K", "1M"): written in full, the ticks of a
                // log axis up to millions ran together on a phone ("100.0001.000.000").
                values: (/** @type {unknown} */ _u, /** @type {(number|null)[]} */ ticks) =>
                  ticks.map((v) => (v === null ? '' : compactNumber.format(v))),
              },
              { scale: 'err', label: ctx.t({ pt: 'RMS (níveis)', en: 'RMS (levels)' }) },
              { scale: 'ms', side: 1, label: 'ms', grid: { show: false } },
            ]),
            series: legendValues(ctx, [
              { label: ctx.t({ pt: 'triângulos', en: 'triangles' }) },
              {
                label: ctx.t({ pt: 'erro RMS', en: 'RMS error' }),
                scale: 'err',
                stroke: '#e67e22',
                points: { show: true },
              },
              {
                label: ctx.t({ pt: 'ms por quadro', en: 'ms a frame' }),
                scale: 'ms',
                stroke: '#3498db',
                points: { show: true },
              },
            ]),
          },
          /** @type {any} */ ([
            curve.map((r) => r.triangles),
            curve.map((r) => r.rms),
            curve.map((r) => r.ms),
          ]),
          plotBox,
        );
      });
    }

    const later = measureLater(ctx, measure, undefined, [curveTable, pipelineTable]);
    return {
      params,
      /** The last measurements (tests read them). */
      get measurements() {
        return { curve, pipeline };
      },
      /** Measure now (the panel's button does the same). */
      measureNow() {
        return measure();
      },
      draw() {
        // After the first frame is shown; a capture measures only when asked.
        later.schedule();
        stale.check();
        const rects = views.layout();
        scene.clear();
        ctx.orbit.viewMatrix(view);
        values.amplitude = params.amplitude;
        item.target = null;
        item.state = NO_CULL;
        for (let i = 0; i < STAGES.length; i++) {
          const r = rects[i];
          setCamera(r[2] / r[3]);
          item.features = features(STAGES[i].way);
          item.mesh = STAGES[i].way === 'displace' ? mesh : sphereOf(BASE_DIVISIONS);
          item.viewport = r;
          scene.draw(item);
        }
        views.place();
      },
    };
  },
};
