/**
 * The frame buffer as n × m × k bits (slides "Buffer", "WebGL Frame Buffer", "Onde estão estes
 * buffers?"): this browser's canvas buffers read from the context, the depth buffer shown raw and
 * linearised with live near and far planes, its precision measured by a z-fighting probe against
 * the textbook formula, and the stencil buffer used twice (a mask, an outline) with its contents
 * shown.
 *
 * Four views of one teapot: colour and depth of a target with a sampleable depth texture (16,
 * 24 or 32-bit float); the stencil's use, and what the stencil holds (one colour per value).
 * Raw depth is shown stretched by default: the window depths w of the teapot's distances spread
 * from black to white, linearly in w (so the nonlinearity in distance stays), with the two w
 * written under the text; as stored, w ∈ [0, 1] is almost white, unreadable on a projector.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { createDisc, FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { createLitScene } from '../app/scene/litScene.js';
import { createViews } from '../app/scene/viewports.js';
import { material, lightRig } from '../shading/materials.js';
import { depthResolution } from '../shading/depth.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbers, numbersIn } from '../app/ui/i18n.js';
import { measureLater } from '../app/measure/measureLater.js';
import { createShowPass, SHOW } from '../app/scene/showPass.js';
import { teapotModelMatrix } from './teapot.js';
import { createPreserveDemo } from '../gl/preserveDemo.js';
// The page's text: Markdown a language, beside this file (buffers/text.pt.md, text.en.md).
import TEXT from './buffers/text.md';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';

/** @typedef {import('../gl/renderer.js').DrawState} DrawState */

/** The probe's planes: near in {0.01, 0.1, 1}, far 100, at these eye distances. */
const PROBE_NEARS = [0.01, 0.1, 1];
const PROBE_FAR = 100;
const PROBE_DISTANCES = [2, 5, 10, 50];
/** The grey the farthest vertex is shown in by the stretched raw view (black: the nearest). */
const STRETCHED_FARTHEST = 0.8;
/** The depth views, as the panel's "depth shown" names them. */
const DEPTH_VIEWS = Object.freeze(['raw', 'stored', 'linear']);
/** The view the depth format knob is measured at (the lab's table). */
const KNOB_DEPTH = Object.freeze({ near: 0.1, z: 10 });
/** The formats probed: fixed point 16 and 24 bits, float 32, and float 32 reversed. */
const PROBE_FORMATS = /** @type {const} */ ([
  { depth: 'd16', reversed: false, label: '16' },
  { depth: 'd24', reversed: false, label: '24' },
  { depth: 'd32f', reversed: false, label: '32F' },
  { depth: 'd32f', reversed: true, label: '32F reversed' },
]);

/**
 * The window depth w ∈ [0, 1] that a perspective projection with planes `near` and `far` stores
 * at eye distance `d` (GL's depth range): w = f (1 − n/d) / (f − n), the inverse of show.frag's
 * linearisation. @param {number} d @param {number} near @param {number} far
 */
function windowDepth(d, near, far) {
  return (far * (1 - near / d)) / (far - near);
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene } = ctx;
    const changed = () => ctx.invalidate();
    const { values: params } = ctx.declare(
      [
        {
          key: 'near',
          type: 'number',
          value: 0.5,
          min: 0.01,
          max: 3,
          step: 0.01,
          label: { pt: 'plano near', en: 'near plane' },
        },
        {
          key: 'far',
          type: 'number',
          value: 20,
          min: 5,
          max: 1000,
          step: 1,
          label: { pt: 'plano far', en: 'far plane' },
        },
        {
          key: 'depth',
          type: 'choice',
          value: 'd24',
          options: [
            { value: 'd16', label: { pt: '16 bits', en: '16 bits' } },
            { value: 'd24', label: { pt: '24 bits', en: '24 bits' } },
            { value: 'd32f', label: { pt: 'float de 32 bits', en: '32-bit float' } },
          ],
          label: { pt: 'buffer de profundidade', en: 'depth buffer' },
        },
        {
          key: 'view',
          type: 'choice',
          value: 'raw',
          options: [
            { value: 'raw', label: { pt: 'crua, esticada', en: 'raw, stretched' } },
            { value: 'stored', label: { pt: 'crua, de 0 a 1', en: 'raw, 0 to 1' } },
            { value: 'linear', label: { pt: 'linearizada', en: 'linearised' } },
          ],
          label: { pt: 'profundidade', en: 'depth shown' },
        },
        {
          key: 'stencil',
          type: 'choice',
          value: 'mask',
          options: [
            { value: 'mask', label: { pt: 'máscara', en: 'mask' } },
            { value: 'outline', label: { pt: 'contorno', en: 'outline' } },
          ],
          label: { pt: 'estêncil', en: 'stencil' },
        },
        {
          key: 'preserve',
          type: 'boolean',
          value: false,
          change: (/** @type {boolean} */ v) => runPreserve(v),
          // Two lines (lil-gui keeps a name's line breaks and never wraps it): on one line the
          // name is wider than a phone's panel and pushes the checkbox out of it.
          label: {
            pt: 'preserveDrawingBuffer\n(canvas pequeno)',
            en: 'preserveDrawingBuffer\n(small canvas)',
          },
        },
        {
          key: 'plotNear',
          type: 'choice',
          value: 0.1,
          options: PROBE_NEARS.map((n) => ({ value: n, label: numbers(String(n)) })),
          change: () => drawPlot(),
          label: { pt: 'gráfico: near', en: 'plot: near' },
        },
        {
          key: 'measure',
          type: 'action',
          url: false,
          run: () => measure(),
          label: { pt: 'medir a precisão de novo', en: 'measure the precision again' },
        },
      ],
      { changed },
    );

    ctx.text.className = 'text';
    const depthShown = el('p', { 'data-testid': 'depth-shown' });
    const factsTable = el('table', { 'data-testid': 'canvas-buffers' });
    const swatch = el('div', { class: 'swatches' });
    const preserveLine = el('p', { 'data-testid': 'preserve' });
    const preserveDemo = createPreserveDemo(swatch);
    ctx.signal.addEventListener('abort', () => preserveDemo.dispose());
    /** @type {import('../gl/preserveDemo.js').PreserveResult|null} */
    let preserveResult = null;
    /** @param {boolean} preserve */
    async function runPreserve(preserve) {
      const rgb = (/** @type {number[]} */ p) => `(${p.slice(0, 3).join(', ')})`;
      try {
        const r = await preserveDemo.run(preserve);
        if (!r || ctx.signal.aborted) return;
        preserveResult = r;
        ctx.bindText(
          preserveLine,
          r.kept
            ? {
                pt: `preserveDrawingBuffer = ${r.preserve}: o canvas pequeno foi limpo uma vez para ${rgb(r.first)}; lido de novo depois que o navegador mostrou um quadro: ${rgb(r.second)}, o conteúdo foi copiado e mantido.`,
                en: `preserveDrawingBuffer = ${r.preserve}: the small canvas was cleared once to ${rgb(r.first)}; read again after the browser showed a frame: ${rgb(r.second)}, the content was copied and kept.`,
              }
            : {
                pt: `preserveDrawingBuffer = ${r.preserve}: o canvas pequeno foi limpo uma vez para ${rgb(r.first)}; lido de novo depois que o navegador mostrou um quadro: ${rgb(r.second)}. O buffer back foi para o compositor (virou o front) e o novo back começa limpo.`,
                en: `preserveDrawingBuffer = ${r.preserve}: the small canvas was cleared once to ${rgb(r.first)}; read again after the browser showed a frame: ${rgb(r.second)}. The back buffer went to the compositor (it became the front) and the new back buffer starts cleared.`,
              },
        );
      } catch (e) {
        ctx.status(String(/** @type {Error} */ (e).message), 'warn');
      }
    }
    const preserveDone = runPreserve(params.preserve);
    const plotBox = el('div', { class: 'plot', 'data-testid': 'depth-plot' });
    describePlot(ctx, plotBox, {
      pt: 'Gráfico: o passo do buffer de profundidade (a menor separação que ele distingue) contra z, em escalas log: a fórmula de 24 bits e cada formato medido; os números estão na tabela.',
      en: "Chart: the depth buffer's step (the smallest separation it tells apart) against z, on log scales: the 24-bit formula and each format measured; the numbers are in the table.",
    });
    const probeTable = el('table', { 'data-testid': 'depth-probe', class: 'numbers' });
    const probeNote = el('p', {});
    ctx.bindLecture(ctx.text, TEXT, {
      shown: depthShown,
      facts: factsTable,
      swatches: swatch,
      preserve: preserveLine,
      plot: plotBox,
      probe: probeTable,
      note: probeNote,
    });

    const lit = createLitScene(ctx);
    const lights = lightRig('studio');
    const surface = material('gold');
    const teapot = createTeapot({ level: 8 });
    const model = teapotModelMatrix(mat4.create());
    const eyeView = mat4.create();
    const modelView = mat4.create();
    /** The camera the distances were found for (yaw, pitch, distance; NaN: not yet). */
    const spanFor = new Float64Array(3).fill(NaN);
    /**
     * The teapot's nearest and farthest eye distance over its vertices, into `out`: found again
     * only when the camera moved (a loop over 2,000-odd vertices, nothing made).
     */
    const teapotDistances = (/** @type {number[]} */ out) => {
      const { yaw, pitch, distance } = ctx.orbit.state;
      if (spanFor[0] === yaw && spanFor[1] === pitch && spanFor[2] === distance) return out;
      spanFor[0] = yaw;
      spanFor[1] = pitch;
      spanFor[2] = distance;
      ctx.orbit.viewMatrix(eyeView);
      mat4.multiply(modelView, eyeView, model);
      const p = teapot.positions;
      out[0] = Infinity;
      out[1] = -Infinity;
      for (let i = 0; i < p.length; i += 3) {
        const d = -(
          modelView[2] * p[i] +
          modelView[6] * p[i + 1] +
          modelView[10] * p[i + 2] +
          modelView[14]
        );
        if (d < out[0]) out[0] = d;
        if (d > out[1]) out[1] = d;
      }
      return out;
    };
    const span = [0, 0];
    const outlineModel = mat4.scale(mat4.create(), model, [1.05, 1.05, 1.05]);
    const disc = createDisc(0.55, 96);
    const views = createViews(ctx, 2, 2, [
      { pt: 'cor', en: 'colour' },
      { pt: 'profundidade', en: 'depth' },
      { pt: 'estêncil em uso', en: 'stencil in use' },
      { pt: 'conteúdo do estêncil', en: 'stencil contents' },
    ]);

    /** @type {import('../app/scene/viewports.js').Rect} */
    const whole = [0, 0, 1, 1];
    const show = createShowPass(scene);
    const identity = mat4.create();
    const discValues = {
      modelViewMatrix: mat4.create(),
      projectionMatrix: identity,
      color: new Float32Array([1, 1, 1, 1]),
    };
    /** @type {import('../app/scene/scene.js').Item} */
    const maskItem = {
      mesh: disc,
      features: { shading: 'unlit' },
      uniforms: discValues,
      state: {},
      viewport: whole,
      label: 'stencil disc',
    };
    // The stencil passes (made once: the renderer compares them by value).
    /** @type {DrawState} */
    const WRITE_ONE = {
      depth: false,
      cull: false,
      colorWrite: false,
      stencil: { func: 'always', ref: 1, pass: 'replace' },
    };
    /** @type {DrawState} */
    const WHERE_ONE = { cull: false, stencil: { func: 'equal', ref: 1 } };
    /** @type {DrawState} */
    const TEAPOT_WRITES_ONE = {
      cull: false,
      stencil: { func: 'always', ref: 1, pass: 'replace' },
    };
    /** @type {DrawState} */
    const TEAPOT_MARKS_ONE = {
      cull: false,
      colorWrite: false,
      stencil: { func: 'always', ref: 1, pass: 'replace' },
    };
    /** @type {DrawState} */
    const OUTSIDE_ONE = {
      depth: false,
      cull: false,
      stencil: { func: 'notequal', ref: 1 },
    };
    /** @type {DrawState} */
    const SHOW_ONE = {
      depth: false,
      cull: false,
      stencil: { func: 'equal', ref: 1 },
    };
    const OUTLINE = new Float32Array([1, 0.45, 0.1, 1]);
    const BLACK = [0, 0, 0, 1];
    // What the frame hands on, made once and updated in place (drawing allocates nothing).
    /** The colour and depth target's options (the knob's depth format). */
    /** @type {import('../gl/framebuffers.js').TargetOptions} */
    const depthTarget = { depth: params.depth };
    /** The stencil targets': the scene's defaults (depth and stencil), passed, not made per call. */
    /** @type {import('../gl/framebuffers.js').TargetOptions} */
    const stencilTarget = {};
    /** The disc's scale, round in a view of this aspect. */
    const discScale = [1, 1, 1];
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const colourPass = {
      model,
      doubleSided: true,
      target: null,
      near: 0,
      far: 0,
      label: 'teapot',
    };
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const maskPass = { model, target: null, state: WHERE_ONE, near: 0, far: 0, label: 'teapot' };
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const outlineTeapotPass = {
      model,
      target: null,
      state: TEAPOT_WRITES_ONE,
      near: 0,
      far: 0,
      label: 'teapot',
    };
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const outlinePass = {
      model: outlineModel,
      target: null,
      state: OUTSIDE_ONE,
      near: 0,
      far: 0,
      color: OUTLINE,
      label: 'teapot',
    };
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const marksPass = {
      model,
      target: null,
      state: TEAPOT_MARKS_ONE,
      near: 0,
      far: 0,
      label: 'teapot',
    };
    const teapotPasses = [colourPass, maskPass, outlineTeapotPass, outlinePass, marksPass];

    /** Draw the full-screen quad in the stencil's colour where the stencil is 1. */
    const showStencilOne = (/** @type {import('../gl/renderer.js').Target} */ t) => {
      maskItem.mesh = FULL_SCREEN_QUAD;
      maskItem.state = SHOW_ONE;
      maskItem.target = t;
      discValues.color[0] = discValues.color[1] = discValues.color[2] = 1;
      mat4.identity(discValues.modelViewMatrix);
      scene.draw(maskItem);
    };
    /** The disc, round in a view of this aspect, into the stencil only. */
    const writeDisc = (/** @type {import('../gl/renderer.js').Target} */ t) => {
      discScale[0] = t.height / t.width;
      mat4.fromScaling(discValues.modelViewMatrix, discScale);
      maskItem.mesh = disc;
      maskItem.state = WRITE_ONE;
      maskItem.target = t;
      scene.draw(maskItem);
    };

    /** The size and pixel ratio the table was read for (NaN: not yet). */
    const factsFor = [NaN, NaN, NaN];
    function showFacts() {
      const dpr = window.devicePixelRatio || 1;
      if (factsFor[0] === scene.width && factsFor[1] === scene.height && factsFor[2] === dpr)
        return;
      factsFor[0] = scene.width;
      factsFor[1] = scene.height;
      factsFor[2] = dpr;
      // Read from the context only when the size changed (it is an instrument: the renderer's
      // record is forgotten after it).
      const b = scene.canvasBuffers();
      const kb = (/** @type {number} */ n) => `${(n / 1024).toFixed(0)} KiB`;
      tableHead(ctx, factsTable, [
        { pt: 'buffer do canvas', en: 'canvas buffer' },
        { pt: 'lido deste navegador', en: 'read from this browser' },
      ]);
      /** @type {[import('../app/ui/i18n.js').Msg, string][]} */
      const rows = [
        [
          { pt: 'n × m (pixels do buffer)', en: 'n × m (buffer pixels)' },
          `${b.width} × ${b.height} = ${ctx.canvas.clientWidth} × ${ctx.canvas.clientHeight} CSS px × ${dpr} (devicePixelRatio)`,
        ],
        [
          { pt: 'cor: bits por canal (R G B A)', en: 'colour: bits per channel (R G B A)' },
          `${b.bits.red} ${b.bits.green} ${b.bits.blue} ${b.bits.alpha}`,
        ],
        [
          {
            pt: 'cor: bytes de um buffer (front e back: dois)',
            en: 'colour: bytes of one buffer (front and back: two)',
          },
          kb(b.colorBytes),
        ],
        [
          { pt: 'profundidade e estêncil: bits', en: 'depth and stencil: bits' },
          `${b.bits.depth} + ${b.bits.stencil}`,
        ],
        [
          { pt: 'profundidade e estêncil: bytes', en: 'depth and stencil: bytes' },
          kb(b.depthStencilBytes),
        ],
        [
          { pt: 'preserveDrawingBuffer', en: 'preserveDrawingBuffer' },
          String(b.preserveDrawingBuffer),
        ],
        [
          { pt: 'maior renderbuffer', en: 'largest renderbuffer' },
          `${b.maxRenderbufferSize} × ${b.maxRenderbufferSize}`,
        ],
        [{ pt: 'renderizador', en: 'renderer' }, b.renderer],
      ];
      for (const [name, value] of rows) {
        const tr = el('tr', {}, factsTable);
        ctx.bindText(el('td', {}, tr), name);
        // The renderer's string is a name, not a number ("Vulkan 1.3.0"): kept as it reads.
        if (value === b.renderer) el('code', {}, el('td', {}, tr)).textContent = value;
        else numberCell(ctx, tr, value);
      }
    }

    /** @type {{ near: number, z: number, formula: number,
     *   measured: ({ step: number, everywhere: number, bracketed: boolean }|null)[] }[]} */
    let results = [];
    /** @type {any} */
    let plot = null;
    /** @type {Promise<void>|null} */
    let measuring = null;
    /** A second press while the probe runs waits for that run. */
    function measure() {
      measuring ??= measureOnce().finally(() => {
        measuring = null;
      });
      return measuring;
    }
    // 48 probes of three read-backs each: the page gets its turn between probes (no task of the
    // run over 200 ms), and the run stops with the page.
    const yieldToPage = () => new Promise((resolve) => setTimeout(resolve, 0));
    async function measureOnce() {
      /** @type {typeof results} */
      const out = [];
      const reversed = scene.reversedZ;
      for (const near of PROBE_NEARS) {
        for (const z of PROBE_DISTANCES) {
          /** @type {(typeof results)[number]['measured']} */
          const measured = [];
          for (const f of PROBE_FORMATS) {
            await yieldToPage();
            if (ctx.signal.aborted || scene.lost) return;
            if (f.reversed && !reversed) {
              measured.push(null);
              continue;
            }
            const guess = depthResolution(z, near, PROBE_FAR, f.depth, f.reversed);
            const m = scene.measureDepth({
              z,
              near,
              far: PROBE_FAR,
              depth: f.depth,
              reversed: f.reversed,
              guess,
            });
            measured.push({ step: m.step, everywhere: m.delta, bracketed: m.bracketed });
          }
          out.push({ near, z, formula: depthResolution(z, near, PROBE_FAR, 'd24'), measured });
        }
      }
      results = out;
      showResults(reversed);
    }
    const fmt = (/** @type {number} */ v) => v.toExponential(1);
    const pair = (/** @type {{ step: number, everywhere: number }|null} */ m) =>
      m ? `${fmt(m.step)} (${fmt(m.everywhere)})` : '—';
    function showResults(/** @type {boolean} */ reversed) {
      tableHead(ctx, probeTable, [
        { pt: 'near', en: 'near' },
        { pt: 'z', en: 'z' },
        { pt: 'fórmula, 24 bits', en: 'formula, 24 bits' },
        ...PROBE_FORMATS.map((f) => ({
          pt: `medido, ${f.label.replace('reversed', 'invertido')}`,
          en: `measured, ${f.label}`,
        })),
        { pt: 'degrau/fórmula (24)', en: 'step/formula (24)' },
      ]);
      for (const r of results) {
        const tr = el('tr', {}, probeTable);
        for (const v of [String(r.near), String(r.z), fmt(r.formula), ...r.measured.map(pair)])
          numberCell(ctx, tr, v);
        const m24 = r.measured[1];
        numberCell(ctx, tr, m24 ? (m24.step / r.formula).toFixed(2) : '—');
      }
      ctx.bindText(
        probeNote,
        reversed
          ? {
              pt: 'Invertido: float de 32 bits com EXT_clip_control (zero a um), near em 1 e far em 0, teste GREATER. A distância do float é fina perto de 0, isto é, longe: a precisão quase não cai com z.',
              en: 'Reversed: 32-bit float with EXT_clip_control (zero to one), near at 1 and far at 0, test GREATER. Float spacing is fine near 0, that is far away: precision hardly drops with z.',
            }
          : {
              pt: 'Este navegador não tem EXT_clip_control: sem Z invertido aqui (a coluna fica vazia).',
              en: 'This browser has no EXT_clip_control: no reversed Z here (the column stays empty).',
            },
      );
      drawPlot();
    }
    // The plot's legend in the page's language.
    ctx.onLang(() => {
      if (results.length) drawPlot();
    });
    function drawPlot() {
      loadUPlot(ctx).then((UPlot) => {
        if (!UPlot) return;
        const near = Number(params.plotNear);
        const rows = results.filter((r) => r.near === near);
        const xs = rows.map((r) => r.z);
        /** @type {any[]} */
        const data = [
          xs,
          rows.map((r) => r.formula),
          ...PROBE_FORMATS.map((_, i) => rows.map((r) => r.measured[i]?.step ?? null)),
        ];
        const colors = ['#888', '#e67e22', '#3498db', '#2ecc71', '#e84393'];
        const series = [
          { label: 'z' },
          {
            label: ctx.t({ pt: 'Δz 24 bits (fórmula)', en: 'Δz 24 bits (formula)' }),
            stroke: colors[0],
            dash: [6, 4],
          },
          ...PROBE_FORMATS.map((f, i) => ({
            label: ctx.t({ pt: f.label.replace('reversed', 'invertido'), en: f.label }),
            stroke: colors[i + 1],
            points: { show: true },
          })),
        ];
        plot?.destroy();
        plot = new UPlot(
          {
            width: Math.min(560, ctx.text.clientWidth || 560),
            height: 260,
            title: ctx.t(numbers(`near = ${near}`)),
            scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
            axes: themedAxes(ctx, [
              { label: 'z' },
              {
                label: 'δ',
                size: 60,
                values: (/** @type {any} */ _u, /** @type {number[]} */ ticks) =>
                  ticks.map((v) => (Number.isFinite(v) ? v.toExponential(0) : '')),
              },
            ]),
            series: legendValues(ctx, series),
          },
          data,
          plotBox,
        );
      });
    }

    /** What the depth line was written for (NaN: not yet): it changes with the view only. */
    const rangeFor = new Float64Array(5).fill(NaN);
    /** The line under the text: the two w the raw view is stretched between (or stored). */
    function showRange(
      /** @type {number} */ closest,
      /** @type {number} */ farthest,
      /** @type {number} */ near,
      /** @type {number} */ far,
    ) {
      const v = DEPTH_VIEWS.indexOf(String(params.view));
      if (
        rangeFor[0] === closest &&
        rangeFor[1] === farthest &&
        rangeFor[2] === near &&
        rangeFor[3] === far &&
        rangeFor[4] === v
      )
        return;
      rangeFor.set([closest, farthest, near, far, v]);
      const w0 = windowDepth(closest, near, far).toFixed(4);
      const w1 = windowDepth(farthest, near, far).toFixed(4);
      const d0 = closest.toFixed(2);
      const d1 = farthest.toFixed(2);
      const line =
        DEPTH_VIEWS[v] === 'linear'
          ? {
              pt: `Profundidade linearizada: preto na distância ${d0}, branco em ${d1} (o w cru ali: ${w0} e ${w1}).`,
              en: `Depth shown linearised: black at distance ${d0}, white at ${d1} (the raw w there: ${w0} and ${w1}).`,
            }
          : DEPTH_VIEWS[v] === 'stored'
            ? {
                pt: `Profundidade crua como guardada, preto em w = 0 e branco em w = 1: as distâncias do bule, de ${d0} a ${d1}, são w = ${w0} a ${w1}.`,
                en: `Raw depth shown as stored, black at w = 0 and white at w = 1: the teapot's distances ${d0} to ${d1} are w = ${w0} to ${w1}.`,
              }
            : {
                pt: `Profundidade crua esticada: preto em w = ${w0} (o vértice mais perto, distância ${d0}), cinza claro em w = ${w1} (o mais longe, distância ${d1}); onde nada foi desenhado w = 1, branco.`,
                en: `Raw depth shown stretched: black at w = ${w0} (the nearest vertex, distance ${d0}), light grey at w = ${w1} (the farthest, distance ${d1}); where nothing was drawn w = 1, white.`,
              };
      ctx.bindText(depthShown, numbersIn(line));
    }

    const later = measureLater(ctx, measure, undefined, [probeTable]);
    ctx.signal.addEventListener('abort', () => plot?.destroy());

    return {
      params,
      settled: preserveDone,
      /** The front/back demonstration's last result (tests read it). */
      get preserve() {
        return preserveResult;
      },
      /** The probe's last results (tests read them). */
      get depthProbe() {
        return results;
      },
      /** Run the probe now (the panel's button does the same), and give its results. */
      async measureDepth() {
        await later.run();
        return results;
      },
      /**
       * The depth format as a knob (the lab's table, `npm run lab`): each format's bytes a pixel
       * on the GPU (24 bits are stored in 32, beside the stencil's 8) against the smallest depth
       * difference it resolves at z = KNOB_DEPTH.z with near = KNOB_DEPTH.near (the probe's
       * measured step, in world units). Not timed: the probe draws two planes, not a scene.
       * @returns {Promise<import('./lab-knobs.js').KnobRow[]>}
       */
      async knobRows() {
        await measure();
        const row = results.find((r) => r.near === KNOB_DEPTH.near && r.z === KNOB_DEPTH.z);
        /** @type {import('./lab-knobs.js').KnobRow[]} */
        const out = [];
        PROBE_FORMATS.forEach((f, i) => {
          const m = row?.measured[i];
          if (!m) return;
          out.push({
            setting: f.label,
            label: { pt: f.label.replace('reversed', 'invertido'), en: f.label },
            ms: null,
            iqr: null,
            bytes: f.depth === 'd16' ? 2 : 4,
            error: m.step,
          });
        });
        return out;
      },
      draw() {
        // After the first frame is shown (a capture measures only when asked).
        later.schedule();
        showFacts();
        const rects = views.layout();
        const near = params.near;
        const far = Math.max(params.far, near * 2);
        for (let i = 0; i < teapotPasses.length; i++) {
          teapotPasses[i].near = near;
          teapotPasses[i].far = far;
        }
        lit.begin(lights, surface);
        scene.clear();
        // Colour and depth: one target with a sampleable depth texture of the chosen format.
        const r0 = rects[0];
        depthTarget.depth = params.depth;
        const a = scene.target('colour + depth', r0[2], r0[3], depthTarget);
        scene.clear(a);
        whole[2] = a.width;
        whole[3] = a.height;
        colourPass.target = a;
        lit.draw(teapot, whole, 'phong', colourPass);
        show.draw(a, r0);
        show.values.clipPlanes[0] = near;
        show.values.clipPlanes[1] = far;
        const distance = ctx.orbit.state.distance;
        // Raw depth in [range.x, range.y] from black to white: stretched to the w of the
        // teapot's nearest and farthest distances, or as stored; linearised: the distances
        // themselves, the camera's distance ± 2.
        const linear = params.view === 'linear';
        teapotDistances(span);
        const closest = Math.max(near, linear ? distance - 2 : span[0]);
        const farthest = Math.max(closest, linear ? distance + 2 : span[1]);
        if (linear) {
          show.values.range[0] = closest;
          show.values.range[1] = farthest;
        } else if (params.view === 'stored') {
          show.values.range[0] = 0;
          show.values.range[1] = 1;
        } else {
          // The farthest vertex light grey, not white: the background (w = 1) stays apart.
          const w0 = windowDepth(closest, near, far);
          const w1 = windowDepth(farthest, near, far);
          show.values.range[0] = w0;
          show.values.range[1] = w0 + Math.max(w1 - w0, 1e-7) / STRETCHED_FARTHEST;
        }
        showRange(closest, farthest, near, far);
        show.draw(
          /** @type {any} */ (a.depthView),
          rects[1],
          params.view === 'linear' ? SHOW.LINEAR_DEPTH : SHOW.RAW_DEPTH,
        );

        // The stencil in use, and what it holds (depth and stencil renderbuffer targets).
        const r2 = rects[2];
        const s = scene.target('stencil in use', r2[2], r2[3], stencilTarget);
        const c = scene.target('stencil contents', r2[2], r2[3], stencilTarget);
        whole[2] = s.width;
        whole[3] = s.height;
        scene.clear(s);
        scene.clear(c, BLACK);
        if (params.stencil === 'mask') {
          writeDisc(s);
          maskPass.target = s;
          lit.draw(teapot, whole, 'phong', maskPass);
          writeDisc(c);
        } else {
          outlineTeapotPass.target = s;
          lit.draw(teapot, whole, 'phong', outlineTeapotPass);
          outlinePass.target = s;
          lit.drawUnlit(teapot, whole, outlinePass);
          marksPass.target = c;
          lit.draw(teapot, whole, 'phong', marksPass);
        }
        showStencilOne(c);
        show.draw(s, r2);
        show.draw(c, rects[3]);
        views.place();
      },
    };
  },
};
