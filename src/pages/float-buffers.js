/**
 * 8-bit and float buffers, and the accumulation buffer rebuilt with render targets (slide "Outros
 * Buffers", and "A maioria dos buffers RGBA possui 8 bits por componente; os mais recentes são do
 * tipo float"). One smooth, dim lighting (a sphere computed per pixel, shaders/float/sphere.frag)
 * stored in RGBA8, RGBA16F and RGBA32F and shown amplified: 8 bits band, float does not; each
 * read back and measured against the float64 reference (shading/analyticSphere.js). Below, the
 * running mean of N jittered frames (antialiasing) in each format, and its error against N: in
 * RGBA8 the increment (sample − mean)/n falls under half a level after a few dozen frames and
 * the mean stops moving; in float it keeps converging. Which formats this browser renders,
 * filters and blends is read from it (gl/caps.js).
 */
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { FULL_SCREEN } from '../gl/renderer.js';
import { createViews, fitRect } from '../app/scene/viewports.js';
import { sayMeasuring } from '../app/measure/measureLater.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { createShowPass, SHOW } from '../app/scene/showPass.js';
import {
  DIM_SPHERE,
  JITTERS,
  jitter,
  lightDirection,
  renderSphere,
  imageError,
} from '../shading/analyticSphere.js';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';
import { summarize } from '../app/measure/stats.js';
// The page's text: Markdown a language, beside this file (float-buffers/text.pt.md, text.en.md).
import TEXT from './float-buffers/text.md';

/** The three colour formats, in the order of the views. */
const FORMATS = /** @type {const} */ (['rgba8', 'rgba16f', 'rgba32f']);
/**
 * The banding measurement's size, and the accumulation's (fixed: the numbers do not follow the
 * window; the text's headings name them).
 */
const BANDING_SIZE = 128;
/** The canvas's clear colour here: the spheres' own black. */
const LETTERBOX = Object.freeze([0, 0, 0, 1]);
const ACCUMULATION_SIZE = 48;
/** Where the accumulation curve is read. */
const CURVE_FRAMES = [1, 2, 4, 8, 16, 32, 64, 128, 256];
/** The accumulated scene: the same sphere at full brightness (no channel passes 1: max 0.95). */
const BRIGHT_SPHERE = Object.freeze({ ...DIM_SPHERE, intensity: 0.7 });

/** @type {import('../app/host/page.js').PageModule} */
export default {
  camera: false,
  mount(ctx) {
    const { scene } = ctx;
    let accumulated = -1;
    const { values: params } = ctx.declare(
      [
        {
          key: 'gain',
          type: 'number',
          value: 12,
          min: 1,
          max: 64,
          step: 1,
          label: { pt: 'ganho (em cima)', en: 'gain (top)' },
        },
        {
          key: 'frames',
          type: 'number',
          value: 256,
          min: 1,
          max: JITTERS,
          integer: true,
          label: { pt: 'quadros acumulados N', en: 'accumulated frames N' },
        },
      ],
      { changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const bandingTable = el('table', { 'data-testid': 'banding', class: 'numbers' });
    const plotBox = el('div', { class: 'plot', 'data-testid': 'accumulation-plot' });
    describePlot(ctx, plotBox, {
      pt: 'Gráfico: o erro RMS da média de N quadros contra N, em escalas log, em alvos RGBA8, RGBA16F e RGBA32F; os números estão na tabela.',
      en: 'Chart: the RMS error of the mean of N frames against N, on log scales, in RGBA8, RGBA16F and RGBA32F targets; the numbers are in the table.',
    });
    const curveTable = el('table', { 'data-testid': 'accumulation', class: 'numbers' });
    const formatsTable = el('table', { 'data-testid': 'formats' });
    ctx.bindLecture(ctx.text, TEXT, {
      banding: bandingTable,
      plot: plotBox,
      accumulation: curveTable,
      formats: formatsTable,
    });

    const views = createViews(ctx, 3, 2, [
      ...FORMATS.map((f) => ({ pt: f.toUpperCase(), en: f.toUpperCase() })),
      ...FORMATS.map((f) => ({
        pt: `${f.toUpperCase()}: média de N`,
        en: `${f.toUpperCase()}: mean of N`,
      })),
    ]);
    const light = lightDirection(DIM_SPHERE);
    const sphereValues = {
      resolution: new Float32Array(2),
      jitter: new Float32Array([0.5, 0.5]),
      radius: DIM_SPHERE.radius,
      lightDirection: new Float32Array(light),
      color: new Float32Array(DIM_SPHERE.color),
      terms: new Float32Array([
        DIM_SPHERE.ambient,
        DIM_SPHERE.diffuse,
        DIM_SPHERE.specular,
        DIM_SPHERE.intensity,
      ]),
      shininess: DIM_SPHERE.shininess,
      count: 0,
    };
    const previous = {
      previous: /** @type {import('../gl/renderer.js').TextureLike} */ (
        /** @type {unknown} */ ({ texture: null })
      ),
    };
    /** @type {import('../app/scene/scene.js').Item} */
    const sphereItem = {
      mesh: FULL_SCREEN_QUAD,
      program: scene.programFiles('fullscreen3.vert', 'float/sphere.frag'),
      uniforms: sphereValues,
      state: FULL_SCREEN,
      textures: null,
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    const show = createShowPass(scene);

    /** Formats this browser cannot render to, with why (said on the page, views left empty). */
    /** @type {Map<string, string>} */
    const missing = new Map();
    /** Each format's target options and the names of its targets, made once (not per frame). */
    const perFormat = Object.fromEntries(
      FORMATS.map((color) => [
        color,
        {
          /** @type {import('../gl/framebuffers.js').TargetOptions} */ options: { color },
          view: `${color} view`,
          meanA: `${color} mean a`,
          meanB: `${color} mean b`,
        },
      ]),
    );
    /**
     * The named target of this format, or null (and a message) where the format is missing.
     * @param {string} name @param {number} w @param {number} h @param {typeof FORMATS[number]} color
     */
    function target(name, w, h, color) {
      if (missing.has(color)) return null;
      try {
        return scene.target(name, w, h, perFormat[color].options);
      } catch (e) {
        missing.set(color, /** @type {Error} */ (e).message);
        ctx.status(
          {
            pt: `${color.toUpperCase()}: ${/** @type {Error} */ (e).message}`,
            en: `${color.toUpperCase()}: ${/** @type {Error} */ (e).message}`,
          },
          'warn',
        );
        return null;
      }
    }

    /** Draw the sphere (a frame, or one accumulation step) into `t`. */
    function drawSphere(
      /** @type {import('../gl/renderer.js').Target} */ t,
      /** @type {number} */ count,
      /** @type {import('../gl/renderer.js').Target|null} */ from,
    ) {
      sphereValues.resolution[0] = t.width;
      sphereValues.resolution[1] = t.height;
      sphereValues.count = count;
      // No previous frame: no texture given (a unit still holding the target drawn into is
      // the renderer's to empty: gl/renderer.js, a feedback loop WebGL would refuse).
      sphereItem.textures = from ? previous : null;
      if (from) previous.previous = from;
      sphereItem.target = t;
      sphereItem.viewport[2] = t.width;
      sphereItem.viewport[3] = t.height;
      scene.draw(sphereItem);
    }

    /**
     * The running mean of the first `n` jittered frames in `color`, in one of its two targets
     * (ping-pong: each step reads the other). `onStep(k, target)` after step k.
     * @param {typeof FORMATS[number]} color @param {number} n
     * @param {(k: number, t: import('../gl/renderer.js').Target) => void} [onStep]
     * @param {{ meanA: string, meanB: string }} [names]  the two targets (the measurement's own)
     */
    function accumulate(color, n, onStep, names = perFormat[color]) {
      const a = target(names.meanA, ACCUMULATION_SIZE, ACCUMULATION_SIZE, color);
      const b = target(names.meanB, ACCUMULATION_SIZE, ACCUMULATION_SIZE, color);
      if (!a || !b) return null;
      sphereValues.terms[3] = BRIGHT_SPHERE.intensity;
      let from = b;
      let to = a;
      for (let k = 1; k <= n; k++) {
        const j = jitter(k - 1);
        sphereValues.jitter[0] = j[0];
        sphereValues.jitter[1] = j[1];
        // The first step is the sample alone (a mean of one: no previous frame read).
        drawSphere(to, k > 1 ? k : 0, k > 1 ? from : null);
        onStep?.(k, to);
        const written = to;
        to = from;
        from = written;
      }
      sphereValues.jitter[0] = sphereValues.jitter[1] = 0.5;
      sphereValues.terms[3] = DIM_SPHERE.intensity;
      return from; // the last one written
    }

    /** @type {{ format: string, rmse: number, max: number, over: number }[]} */
    let banding = [];
    /** @type {{ format: string, errors: (number|null)[] }[]} */
    let curve = [];
    /** @type {any} */
    let plot = null;
    ctx.signal.addEventListener('abort', () => plot?.destroy());

    /** @type {Promise<void>|null} */
    let measuring = null;
    /** A second call while a measurement runs waits for that one (they share the targets). */
    function measure() {
      if (measuring) return measuring;
      const done = sayMeasuring(ctx, [bandingTable, curveTable]);
      measuring = measureSteps().finally(() => {
        done();
        measuring = null;
        measuredOnce();
      });
      return measuring;
    }
    /** The first measurement's end (it starts after the first frame; tests wait for it). */
    /** @type {() => void} */
    let measuredOnce = () => {};
    const firstMeasured = new Promise((/** @type {(v?: void) => void} */ res) => {
      measuredOnce = res;
    });
    /** The curve's own ping-pong targets (the views' running means are the page's). */
    const curveNames = Object.fromEntries(
      FORMATS.map((f) => [f, { meanA: `${f} curve a`, meanB: `${f} curve b` }]),
    );
    /**
     * Each picture is read once the GPU has drawn it (scene.gpuIdle), a task apart from the
     * next: the page answers meanwhile (no task of 200 ms after its first frame). The curve's
     * mean of N is accumulated anew for each N it reads (the same draws as one run of 256, in
     * targets of its own, so the page's frames may draw meanwhile).
     */
    async function measureSteps() {
      const gone = () => ctx.signal.aborted || scene.lost;
      const reference = renderSphere(DIM_SPHERE, BANDING_SIZE, BANDING_SIZE, 1);
      /** @type {typeof banding} */
      const measuredBanding = [];
      for (const f of FORMATS) {
        const t = target(`${f} measured`, BANDING_SIZE, BANDING_SIZE, f);
        if (!t) continue;
        scene.clear(t);
        drawSphere(t, 0, null);
        await scene.gpuIdle();
        if (gone()) return;
        measuredBanding.push({
          format: f.toUpperCase(),
          ...imageError(scene.readUnit(t), reference),
        });
        scene.dropTarget(`${f} measured`);
      }
      await scene.gpuIdle();
      if (gone()) return;
      const mean = renderSphere(BRIGHT_SPHERE, ACCUMULATION_SIZE, ACCUMULATION_SIZE, JITTERS);
      /** @type {typeof curve} */
      const measuredCurve = [];
      for (const f of FORMATS) {
        /** @type {(number|null)[]} */
        const errors = CURVE_FRAMES.map(() => null);
        for (let i = 0; i < CURVE_FRAMES.length; i++) {
          const t = accumulate(f, CURVE_FRAMES[i], undefined, curveNames[f]);
          if (!t) break;
          await scene.gpuIdle();
          if (gone()) return;
          errors[i] = imageError(scene.readUnit(t), mean).rmse;
        }
        scene.dropTarget(curveNames[f].meanA);
        scene.dropTarget(curveNames[f].meanB);
        measuredCurve.push({ format: f.toUpperCase(), errors });
      }
      banding = measuredBanding;
      curve = measuredCurve;
      showTables();
    }
    showFormats();

    const e = (/** @type {number|null} */ v) => (v === null ? '—' : v.toExponential(1));
    function showTables() {
      tableHead(ctx, bandingTable, [
        { pt: 'formato', en: 'format' },
        { pt: 'erro RMS', en: 'RMS error' },
        { pt: 'erro máximo', en: 'max error' },
        { pt: '> ½ nível de 8 bits', en: '> ½ 8-bit level' },
      ]);
      for (const b of banding) {
        const tr = el('tr', {}, bandingTable);
        for (const v of [b.format, e(b.rmse), e(b.max), `${(b.over * 100).toFixed(1)} %`])
          numberCell(ctx, tr, v);
      }
      tableHead(ctx, curveTable, [
        { pt: 'N', en: 'N' },
        ...curve.map((c) => ({ pt: c.format, en: c.format })),
      ]);
      CURVE_FRAMES.forEach((n, i) => {
        const tr = el('tr', {}, curveTable);
        el('td', {}, tr).textContent = String(n);
        for (const c of curve) numberCell(ctx, tr, e(c.errors[i]));
      });
      drawPlot();
    }
    /** What this context renders to, filters and blends: known at once, shown at once. */
    function showFormats() {
      tableHead(ctx, formatsTable, [
        { pt: 'formato', en: 'format' },
        { pt: 'renderiza', en: 'renders' },
        { pt: 'filtra (bilinear)', en: 'filters (bilinear)' },
        { pt: 'mistura (blend)', en: 'blends' },
      ]);
      /** @param {boolean} ok @param {{ name: string|null, present: boolean }} need */
      const cell = (ok, need) =>
        `${ok ? '✓' : '✗'}${need.name ? ` (${need.name}${need.present ? '' : ': absent'})` : ''}`;
      for (const r of scene.formatSupport()) {
        const tr = el('tr', {}, formatsTable);
        const cells = [
          r.format,
          cell(r.renderable, r.needs.render),
          cell(r.filterable, r.needs.filter),
          cell(r.blendable, r.needs.blend),
        ];
        for (const v of cells) el('td', {}, tr).textContent = v;
      }
    }
    function drawPlot() {
      loadUPlot(ctx).then((UPlot) => {
        if (!UPlot) return;
        const colors = ['#e67e22', '#3498db', '#2ecc71'];
        plot?.destroy();
        plot = new UPlot(
          {
            width: Math.min(560, ctx.text.clientWidth || 560),
            height: 240,
            scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
            axes: themedAxes(ctx, [
              { label: 'N' },
              {
                label: 'RMS',
                size: 60,
                values: (/** @type {any} */ _u, /** @type {number[]} */ ticks) =>
                  ticks.map((v) => (Number.isFinite(v) ? v.toExponential(0) : '')),
              },
            ]),
            series: legendValues(ctx, [
              { label: 'N' },
              ...curve.map((c, i) => ({
                label: c.format,
                stroke: colors[i],
                points: { show: true },
              })),
            ]),
          },
          /** @type {any} */ ([CURVE_FRAMES, ...curve.map((c) => c.errors)]),
          plotBox,
        );
      });
    }

    /** The targets holding each format's mean of N (kept while N stays). */
    /** @type {(import('../gl/renderer.js').Target|null)[]} */
    const means = [null, null, null];
    /** @type {import('../app/scene/viewports.js').Rect} */
    const square = [0, 0, 1, 1];
    let measured = false;
    return {
      params,
      // A capture is taken once the tables are there (its page is the measured one, and the
      // scene checks of a capture see no measurement's draws between two frames).
      settled: ctx.capture ? firstMeasured : undefined,
      /** The last measurements (tests read them). */
      get measurements() {
        return { banding, curve, formats: scene.formatSupport() };
      },
      /**
       * Buffer precision as a knob (the lab's table, `npm run lab`): the dim sphere drawn into
       * each format this browser renders to, its frame time (gl/frameTimer.js, interleaved
       * rounds), the target's colour bytes and its RMS error against the float64 reference, in
       * 8-bit levels.
       * @returns {Promise<import('./lab-knobs.js').KnobRow[]>}
       */
      async knobRows() {
        await measure();
        const bpp = { rgba8: 4, rgba16f: 8, rgba32f: 16 };
        const kept = FORMATS.filter((f) => banding.some((b) => b.format === f.toUpperCase()));
        const one8 = new Uint8Array(4);
        const one32 = new Float32Array(4);
        /** @type {[number, number, number, number]} */
        const pixel = [0, 0, 1, 1];
        const timed = await scene.frameTimer().time(
          kept.map((f) => {
            const name = `${f} timed`;
            return {
              name: f,
              draw: () => {
                const t = /** @type {import('../gl/renderer.js').Target} */ (
                  target(name, BANDING_SIZE, BANDING_SIZE, f)
                );
                scene.clear(t);
                drawSphere(t, 0, null);
              },
              finish: () =>
                scene.read(
                  /** @type {import('../gl/renderer.js').Target} */ (
                    target(name, BANDING_SIZE, BANDING_SIZE, f)
                  ),
                  pixel,
                  f === 'rgba8' ? one8 : one32,
                ),
            };
          }),
          { rounds: 7 },
        );
        if (ctx.signal.aborted || scene.lost) return [];
        for (const f of kept) scene.dropTarget(`${f} timed`);
        ctx.invalidate();
        return kept.map((f) => {
          const b = /** @type {(typeof banding)[number]} */ (
            banding.find((x) => x.format === f.toUpperCase())
          );
          const s = summarize(timed.wall[f]);
          return {
            setting: f,
            label: { pt: f.toUpperCase(), en: f.toUpperCase() },
            ms: s.median,
            iqr: s.iqr,
            bytes: BANDING_SIZE * BANDING_SIZE * bpp[f],
            error: b.rmse * 255,
          };
        });
      },
      /** Resolves when the measurement running (or the last) is done (tests wait for it). */
      get measuring() {
        return measuring ?? firstMeasured;
      },
      draw() {
        // After the first frame is shown, in a capture too (its tables are part of the page).
        if (!measured) {
          measured = true;
          setTimeout(() => {
            if (!ctx.signal.aborted && !scene.lost) measure();
          }, 0);
        }
        const rects = views.layout();
        // Black, as the pictures' own background: the magnified squares' letterbox does not show
        // as strips of another colour beside them.
        scene.clear(null, LETTERBOX);
        for (let i = 0; i < 3; i++) {
          const r = rects[i];
          const t = target(perFormat[FORMATS[i]].view, r[2], r[3], FORMATS[i]);
          if (!t) continue;
          drawSphere(t, 0, null);
          show.draw(t, r, SHOW.COLOR, params.gain);
        }
        if (accumulated !== params.frames) {
          accumulated = params.frames;
          for (let i = 0; i < 3; i++) means[i] = accumulate(FORMATS[i], params.frames);
        }
        for (let i = 0; i < 3; i++) {
          const t = means[i];
          if (!t) continue;
          // A square, magnified (nearest): the pixels the jitter antialiases show.
          const r = rects[3 + i];
          fitRect(r, 1, 1, square);
          show.draw(t, square);
        }
        views.place();
      },
    };
  },
};
