/**
 * Flat, Gouraud and Phong side by side (slides "Gouraud e Phong", "Comparação"): one scene, one
 * camera, three shadings (flat as the slide "Vetor normal" has it: one normal per triangle, the
 * model at its vertices, VIEWS), and |Gouraud - Phong| scaled and colour-mapped, with its colour
 * scale over the view, which shows where Gouraud loses the highlight at coarse tessellation and
 * high curvature. "Phong costs more" is measured after the first frame is shown: the frame time
 * of each (gl/frameTimer.js: interleaved rounds, each frame forced to finish by a one-pixel
 * read-back, and the GPU's timer query where it exists), median and interquartile range, the cost
 * above the unlit frame never shown below the noise (app/stats.js), and its error against a
 * reference (Phong on a finely tessellated teapot). The table says when the view has changed since
 * it was measured.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { flatShaded } from '../geometry/normals.js';
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { createLitScene } from '../app/scene/litScene.js';
import { BACKGROUND, FULL_SCREEN } from '../app/scene/scene.js';
import { lightRig, material } from '../shading/materials.js';
import { teapotModelMatrix } from './teapot.js';
import { createViews } from '../app/scene/viewports.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { measureLater } from '../app/measure/measureLater.js';
import { staleMark } from '../app/panel/staleMark.js';
import { numbers, numbersIn } from '../app/ui/i18n.js';
import { createCrossover } from './compare-crossover.js';
import { believedTimes, costAbove } from '../app/measure/stats.js';
// The page's text: Markdown a language, beside this file (compare/text.pt.md, text.en.md).
import TEXT from './compare/text.md';

const MEASURE_SIZE = 256;
/**
 * @typedef {'flat'|'gouraud'|'phong'} View
 * What each view draws: the mesh (its face normals, or the teapot's own per-vertex normals) and
 * where the model is evaluated (litScene's mode; the variant itself is the feature table's,
 * shading/features.js). Flat is the slide "Vetor normal"'s: one normal per triangle, the model
 * at its three vertices, whose colours are "quase os mesmos" (identical for a distant viewer and
 * light); Gouraud the slide "Gouraud e Phong"'s, with the averaged normals; Phong per fragment.
 * @type {Readonly<Record<View, { faceNormals: boolean, mode: 'gouraud'|'phong' }>>}
 */
const VIEWS = Object.freeze({
  flat: { faceNormals: true, mode: 'gouraud' },
  gouraud: { faceNormals: false, mode: 'gouraud' },
  phong: { faceNormals: false, mode: 'phong' },
});
/** The table's names of its rows: the three shadings and the unlit floor. */
const ROW_NAMES = Object.freeze({
  flat: { pt: 'plana', en: 'flat' },
  gouraud: { pt: 'Gouraud', en: 'Gouraud' },
  phong: { pt: 'Phong', en: 'Phong' },
  unlit: { pt: 'sem luz', en: 'unlit' },
});

/** The table's headings (trusted text: two lines each, the unit on the second). */
const HEADINGS = Object.freeze([
  { pt: 'vista', en: 'view' },
  { pt: 'quadro<br>(ms)', en: 'frame<br>(ms)' },
  { pt: 'GPU<br>(ms)', en: 'GPU<br>(ms)' },
  { pt: 'acima do sem luz<br>(ms)', en: 'above unlit<br>(ms)' },
  { pt: 'erro<br>médio', en: 'mean<br>error' },
  { pt: 'erro<br>máx.', en: 'max<br>error' },
]);

/** A no-break space: a number stays on one line with its sign. */
const NBSP = '\u00a0';

/**
 * A time as the table shows it, in the heading's unit (ms): the median.
 * @param {{ n: number, median: number }} s @param {number} digits
 */
function median(s, digits) {
  return s.n > 0 ? s.median.toFixed(digits) : '—';
}

/**
 * A cost above the unlit floor (app/stats.js costAbove), in the heading's unit (ms): "+median ±
 * half the interquartile range", or "< noise (noise)" where it is not above the noise (never a
 * negative number); a narrow cell wraps only after the ± or before "(noise)".
 * @param {import('../app/measure/stats.js').Cost} c @param {number} digits
 * @returns {import('../app/ui/i18n.js').Msg}
 */
export function costText(c, digits) {
  if (!(c.n > 0)) return { pt: '—', en: '—' };
  if (c.belowNoise) {
    const n = `<${NBSP}${c.noise.toFixed(digits)}`;
    return numbersIn({ pt: `${n} (ruído)`, en: `${n} (noise)` });
  }
  return numbers(`+${c.median.toFixed(digits)}${NBSP}± ${(c.iqr / 2).toFixed(digits)}`);
}
/** The background in 8-bit levels (what a read-back of an empty pixel gives). */
const BG = BACKGROUND.map((c) => Math.round(c * 255));

/**
 * The colour scale of |Gouraud − Phong| (shaders/difference.frag's ramp, stop for stop: black,
 * purple, orange, pale yellow at t = 0, 0.33, 0.66, 1, linear between; tests/unit/compare.test.js
 * holds the two equal). The shader maps d × scale to t, d the difference's RMS over R, G and B
 * (0 to 1), so a stop t is 255 t / scale levels of 8 bits.
 */
export const DIFFERENCE_RAMP = Object.freeze([
  Object.freeze({ t: 0, rgb: Object.freeze([0, 0, 0]) }),
  Object.freeze({ t: 0.33, rgb: Object.freeze([0.45, 0.1, 0.55]) }),
  Object.freeze({ t: 0.66, rgb: Object.freeze([0.95, 0.45, 0.1]) }),
  Object.freeze({ t: 1, rgb: Object.freeze([1, 0.95, 0.6]) }),
]);

/**
 * The levels of 8 bits at each stop of the ramp for a difference scale, as the legend writes them
 * (English form): whole levels from 10 up, one decimal below; the last stop and beyond saturate.
 * @param {number} scale @returns {string[]}
 */
export function rampLevels(scale) {
  return DIFFERENCE_RAMP.map((s, i) => {
    const v = (255 * s.t) / scale;
    const text = v >= 10 || v === 0 ? v.toFixed(0) : v.toFixed(1);
    return i === DIFFERENCE_RAMP.length - 1 ? `≥${NBSP}${text}` : text;
  });
}

/**
 * The scale as a legend over the bottom of the difference view: the ramp as a bar, its stops'
 * levels under it, the unit beside it. On the picture like the views' labels (style.css .vlabel:
 * light text on a dark backing, readable in either theme, and larger full screen: its sizes are in
 * em), moved only when the view moves and rewritten only when the scale changes.
 * @param {import('../app/host/page.js').PageContext} ctx
 */
function createDifferenceLegend(ctx) {
  const box = el('div', { class: 'vlabel', 'data-testid': 'difference-scale' }, ctx.stage);
  box.style.top = '0';
  box.style.whiteSpace = 'nowrap';
  const row = el('div', {}, box);
  const bar = el('span', {}, row);
  Object.assign(bar.style, {
    display: 'inline-block',
    height: '0.7em',
    verticalAlign: 'middle',
    boxSizing: 'border-box',
    border: '1px solid rgba(232, 230, 227, 0.6)',
    background: `linear-gradient(to right, ${DIFFERENCE_RAMP.map(
      (s) => `rgb(${s.rgb.map((c) => +(c * 255).toFixed(2)).join(', ')}) ${s.t * 100}%`,
    ).join(', ')})`,
  });
  const unit = el('span', {}, row);
  unit.style.marginLeft = '0.4em';
  ctx.bindText(unit, { pt: 'níveis', en: 'levels' });
  const ticks = el('div', {}, box);
  Object.assign(ticks.style, { position: 'relative', height: '1.2em' });
  const stops = DIFFERENCE_RAMP.map((s, i) => {
    const e = el('span', {}, ticks);
    const end = i === DIFFERENCE_RAMP.length - 1;
    Object.assign(e.style, {
      position: 'absolute',
      left: `${s.t * 100}%`,
      fontSize: '0.85em',
      transform: i === 0 ? 'none' : end ? 'translateX(-100%)' : 'translateX(-50%)',
    });
    return e;
  });
  let shown = NaN;
  /** Where it was last placed: it moves only when the view or the canvas does. */
  const last = new Float64Array(6).fill(NaN);
  // Another language, other widths: placed again at the next frame.
  ctx.onLang(() => {
    last[0] = NaN;
    ctx.invalidate();
  });
  return {
    /** The levels for this difference scale (rewritten only when it changes). @param {number} scale */
    update(scale) {
      if (scale === shown) return;
      shown = scale;
      rampLevels(scale).forEach((text, i) => ctx.bindText(stops[i], numbers(text)));
    },
    /**
     * Over the bottom left of the view `r` (GL pixels, from the bottom), as wide as the view
     * allows: the bar up to 12 em; the unit beside it while the bar keeps 7 em, the stops between
     * the ends while it keeps 10 em (a phone's view is narrow).
     * @param {import('../app/scene/viewports.js').Rect} r
     */
    place(r) {
      const canvas = ctx.canvas;
      const sx = canvas.clientWidth / canvas.width;
      const h = canvas.height;
      const ox = canvas.offsetLeft;
      const oy = canvas.offsetTop;
      if (
        last[0] === sx &&
        last[1] === h &&
        last[2] === ox &&
        last[3] === oy &&
        last[4] === r[0] &&
        last[5] === r[2]
      )
        return;
      last[0] = sx;
      last[1] = h;
      last[2] = ox;
      last[3] = oy;
      last[4] = r[0];
      last[5] = r[2];
      const style = getComputedStyle(box);
      const em = parseFloat(style.fontSize) || 13;
      // The view's width less the margins (4 px each side) and the label's padding.
      const room =
        r[2] * sx -
        8 -
        (parseFloat(style.paddingLeft) || 0) -
        (parseFloat(style.paddingRight) || 0);
      unit.hidden = false;
      const beside = room - unit.offsetWidth - 0.4 * em;
      unit.hidden = beside < 7 * em;
      const width = Math.max(2 * em, Math.min(12 * em, unit.hidden ? room : beside));
      bar.style.width = ticks.style.width = `${Math.round(width)}px`;
      for (let i = 1; i < stops.length - 1; i++) stops[i].hidden = width < 10 * em;
      box.style.left = `${ox + r[0] * sx + 4}px`;
      box.style.top = `${oy + (h - r[1]) * sx - box.offsetHeight - 4}px`;
    },
  };
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { values } = ctx.declare(
      [
        {
          key: 'level',
          type: 'number',
          value: 3,
          min: 1,
          max: 32,
          integer: true,
          rebuild: true,
          label: { pt: 'nível de tesselação', en: 'tessellation level' },
        },
        {
          key: 'shininess',
          type: 'number',
          value: 80,
          min: 1,
          max: 500,
          step: 1,
          url: false,
          label: { pt: 'brilho (β)', en: 'shininess (β)' },
          change: (v) => (params.surface.shininess = v),
        },
        {
          key: 'differenceScale',
          type: 'number',
          value: 4,
          min: 1,
          max: 20,
          step: 0.5,
          url: false,
          label: { pt: 'escala da diferença', en: 'difference scale' },
        },
        {
          key: 'measure',
          type: 'action',
          run: () => measure(),
          label: { pt: 'medir tempo e erro', en: 'measure time and error' },
        },
        {
          key: 'sweep',
          type: 'action',
          run: () => void crossing.measure(),
          label: { pt: 'medir quando Phong custa mais', en: 'measure when Phong costs more' },
        },
      ],
      { rebuild: () => build() },
    );
    const params = Object.assign(values, {
      lights: lightRig('studio'),
      surface: material('chrome'),
    });
    params.surface.shininess = params.shininess;
    const scene = createLitScene(ctx);
    const model = teapotModelMatrix(mat4.create());
    const { scene: frame } = ctx;
    /** @type {{ smooth: import('../gl/buffers.js').Mesh, flat: import('../gl/buffers.js').Mesh|null }|null} */
    let meshes = null;
    let builtLevel = -1;
    /** Gouraud and Phong of the fourth view, rendered into textures of the view's size. */
    /** @type {import('../gl/renderer.js').Target[]} */
    const targets = [];
    const diffValues = { scale: 1 };
    /** The two images the difference reads (the targets, set per frame). */
    /** @type {Record<string, import('../gl/renderer.js').TextureLike>} */
    const diffTextures = {};
    /** @type {import('../app/scene/scene.js').Item} */
    const difference = {
      mesh: FULL_SCREEN_QUAD,
      program: frame.programFiles('fullscreen.vert', 'difference.frag'),
      uniforms: diffValues,
      state: FULL_SCREEN,
      textures: diffTextures,
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    // The table as wide as the text column (its columns spread, not packed), in a box that would
    // scroll rather than widen the page should its numbers ever be wider than a phone.
    const tableBox = el('div');
    tableBox.style.overflowX = 'auto';
    const results = el('table', { 'data-testid': 'measurements', class: 'numbers' }, tableBox);
    results.style.display = 'table';
    results.style.width = '100%';

    const build = () => {
      builtLevel = params.level;
      const t = createTeapot({ level: builtLevel });
      meshes = { smooth: t, flat: flatShaded(t) };
      ctx.invalidate();
    };
    build();

    /** @type {import('../app/scene/viewports.js').Rect} */
    const local = [0, 0, 0, 0];
    /** The difference view's targets' options: the scene's defaults, passed, not made per call. */
    /** @type {import('../gl/framebuffers.js').TargetOptions} */
    const viewTarget = {};
    const ensureTargets = (/** @type {number} */ w, /** @type {number} */ h) => {
      targets[0] = frame.target('gouraud', w, h, viewTarget);
      targets[1] = frame.target('phong', w, h, viewTarget);
    };
    // Per-vertex lighting cannot tell the side a fragment shows, so the per-vertex views (flat and
    // Gouraud) draw front faces only; Phong lights both sides (the inside shows through the lid and
    // spout). `sides` overrides that: the timings draw every view single-sided, the same work.
    /** The draw options, made once and updated per view (nothing is allocated per frame). */
    const opts = {
      model,
      doubleSided: false,
      /** @type {import('../gl/renderer.js').Target|null} */ target: null,
      label: 'teapot',
    };
    const drawView = (
      /** @type {View} */ mode,
      /** @type {import('../app/scene/viewports.js').Rect} */ rect,
      m = meshes,
      sides = mode === 'phong',
      /** @type {import('../gl/renderer.js').Target|null} */ target = null,
    ) => {
      if (!m) return;
      const v = VIEWS[mode];
      opts.doubleSided = sides;
      opts.target = target;
      opts.label = v.faceNormals ? 'teapot (face normals)' : 'teapot';
      scene.draw(
        /** @type {import('../gl/buffers.js').Mesh} */ (v.faceNormals ? m.flat : m.smooth),
        rect,
        v.mode,
        opts,
      );
    };

    // The settings a measurement depends on: the table is stale once they change.
    const stale = staleMark(ctx, results, params, ['level', 'shininess'], (m) =>
      numbersIn({
        pt: `A tabela foi medida no nível ${m[0]}, brilho ${m[1]}; a vista mudou desde então: "medir tempo e erro" mede de novo.`,
        en: `The table was measured at level ${m[0]}, shininess ${m[1]}; the view has changed since: "measure time and error" measures again.`,
      }),
    );
    /** Run count, so that an older run finishing late does not overwrite a newer one. */
    let runs = 0;

    /**
     * Error against the reference (read-backs, now) and frame time (gl/frameTimer.js: interleaved
     * rounds of every view and the unlit floor, each forced to finish, timer queries where the
     * browser has them), then the table. Resolves with what it shows.
     */
    /** @type {Promise<typeof lab.measurements>|null} */
    let latest = null;
    /**
     * A new run supersedes one in progress (the view changed); whoever asked for the older one
     * gets the newest's result, not the older's early return (a test's call and the page's own
     * deferred one may cross).
     */
    function measure() {
      const p = measureRun();
      latest = p;
      /** @param {Promise<typeof lab.measurements>} q @returns {Promise<typeof lab.measurements>} */
      const follow = (q) => q.then((r) => (latest && latest !== q ? follow(latest) : r));
      return follow(p);
    }
    async function measureRun() {
      if (!meshes) build();
      const run = ++runs;
      const at = stale.snapshot();
      const level = builtLevel;
      const size = MEASURE_SIZE;
      const target = frame.target('measure', size, size);
      const rect = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, size, size]);
      const one = new Uint8Array(4);
      const onePixel = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, 1, 1]);
      // Each picture is read once the GPU has drawn it (frame.gpuIdle), a task apart from the
      // next: the page answers meanwhile (no task of 200 ms after its first frame).
      const gone = () => run !== runs || ctx.signal.aborted || frame.lost;
      const read = async (/** @type {View} */ mode, /** @type {any} */ m) => {
        frame.clear(target);
        scene.begin(params.lights, params.surface);
        drawView(mode, rect, m, mode === 'phong', target);
        await frame.gpuIdle();
        const px = new Uint8Array(size * size * 4);
        if (!gone()) frame.read(target, rect, px);
        return px;
      };
      const floorOptions = { model, doubleSided: false, target, label: 'teapot' };
      const modes = /** @type {const} */ (['flat', 'gouraud', 'phong']);
      /** @type {Record<string, { mean: number, max: number }>} */
      const errors = {};
      const ref = await read('phong', { smooth: createTeapot({ level: 32 }), flat: null });
      for (const mode of modes) {
        const px = await read(mode, meshes);
        if (gone()) return lab.measurements;
        let sum = 0;
        let max = 0;
        let n = 0;
        for (let i = 0; i < px.length; i += 4) {
          const bg = (/** @type {Uint8Array} */ p) =>
            p[i] === BG[0] && p[i + 1] === BG[1] && p[i + 2] === BG[2];
          if (bg(px) && bg(ref)) continue;
          const d =
            (Math.abs(px[i] - ref[i]) +
              Math.abs(px[i + 1] - ref[i + 1]) +
              Math.abs(px[i + 2] - ref[i + 2])) /
            3;
          sum += d;
          if (d > max) max = d;
          n++;
        }
        errors[mode] = { mean: n ? sum / n : 0, max };
      }
      // Every view drawn single-sided for timing: they differ only in where they light.
      const frameOf = (/** @type {() => void} */ draw) => () => {
        frame.clear(target);
        scene.begin(params.lights, params.surface);
        draw();
      };
      const finish = () => frame.read(target, onePixel, one);
      const m = meshes;
      const timer = frame.frameTimer();
      const t = await timer.time([
        ...modes.map((mode) => ({
          name: mode,
          draw: frameOf(() => drawView(mode, rect, m, false, target)),
          finish,
        })),
        {
          name: 'unlit',
          draw: frameOf(() => m && scene.drawUnlit(m.smooth, rect, floorOptions)),
          finish,
        },
      ]);
      if (run !== runs || ctx.signal.aborted || t.stopped) return lab.measurements;
      frame.dropTarget('measure');
      // The GPU's own time is believed only where it is consistent with the wall clock.
      const { wall, gpu, useGpu, samples: primary, resolution, method } = believedTimes(t);

      // Headings in two short lines with the units, so that the widest line of each column is a
      // number: beside the picture (26rem) every number keeps one line; on a phone a cost may
      // wrap after its ± or before "(noise)", and the table still fits the screen. The clocks and
      // the error's unit are said in the note under it.
      const head = tableHead(ctx, results, []);
      for (const h of HEADINGS) ctx.bindText(el('th', {}, head), h, { html: true });
      const costDigits = useGpu ? 3 : 2;
      /** @type {Record<string, any>} */
      const out = {};
      for (const mode of [...modes, 'unlit']) {
        const cost = costAbove(primary[mode], primary.unlit, resolution);
        out[mode] = {
          ms: wall[mode].median,
          iqr: wall[mode].iqr,
          gpu: gpu ? gpu[mode].median : NaN,
          above: mode === 'unlit' ? null : cost,
          mean: errors[mode]?.mean ?? NaN,
          max: errors[mode]?.max ?? NaN,
        };
        const tr = el('tr', { 'data-mode': mode }, results);
        ctx.bindText(el('td', {}, tr), ROW_NAMES[/** @type {View|'unlit'} */ (mode)]);
        numberCell(ctx, tr, median(wall[mode], 2));
        numberCell(ctx, tr, gpu ? median(gpu[mode], 3) : '—');
        const above = el('td', { 'data-testid': `above-${mode}` }, tr);
        if (mode === 'unlit') above.textContent = '—';
        else ctx.bindText(above, costText(cost, costDigits));
        numberCell(ctx, tr, mode === 'unlit' ? '—' : out[mode].mean.toFixed(2));
        numberCell(ctx, tr, mode === 'unlit' ? '—' : out[mode].max.toFixed(0));
      }
      const note = el('tr', {}, results);
      // The note takes the table's width and does not set it (no width of its own: a long
      // paragraph spanning the columns would otherwise widen every column and wrap the numbers).
      const td = el('div', {}, el('td', { colspan: String(HEADINGS.length) }, note));
      td.style.width = '0';
      td.style.minWidth = '100%';
      const whole = (out.phong.ms / out.gouraud.ms).toFixed(2);
      const g = out.gouraud.above;
      const p = out.phong.above;
      const shading =
        g.belowNoise || p.belowNoise
          ? {
              pt: 'um dos tempos de tonalização está abaixo do ruído: a razão não é mostrada',
              en: 'one of the shading times is below noise: no ratio is shown',
            }
          : {
              pt: `${(p.median / g.median).toFixed(1)}× o tempo de tonalização`,
              en: `${(p.median / g.median).toFixed(1)}× the shading time`,
            };
      const clocks = gpu
        ? useGpu
          ? {
              pt: `pelo timer query da GPU (coerente com a leitura em todas as vistas; ${t.disjoint} rodada(s) descartada(s))`,
              en: `from the GPU's timer query (consistent with the read-back in every view; ${t.disjoint} round(s) dropped)`,
            }
          : {
              pt: 'pela leitura: o timer query da GPU passou do tempo de parede e não é usado',
              en: "from the read-back: the GPU's timer query exceeded the wall clock and is not used",
            }
        : {
            pt: 'pela leitura (este navegador não tem timer query)',
            en: 'from the read-back (this browser has no timer query)',
          };
      const rounds = t.wall.unlit.length;
      const vertices = (/** @type {import('../gl/buffers.js').Mesh} */ mesh) =>
        (mesh.positions.length / 3).toLocaleString('en-US');
      const drawn = /** @type {NonNullable<typeof meshes>} */ (m);
      const lit = {
        flat: vertices(/** @type {import('../gl/buffers.js').Mesh} */ (drawn.flat)),
        gouraud: vertices(drawn.smooth),
      };
      ctx.bindText(
        td,
        numbersIn({
          pt: `${size}×${size} px, nível ${level}, ${rounds} rodadas intercaladas, só as faces da frente. Quadro: a mediana do tempo de um quadro forçado a terminar por uma leitura de um pixel; GPU: a mediana do timer query; sem luz: a malha numa cor só, o piso; acima do sem luz: o custo da tonalização, mediana ± meio intervalo interquartil, ${clocks.pt}; “< x (ruído)”: não passa do ruído x. Erro em níveis de 8 bits contra Phong no nível 32. Phong/Gouraud: ${whole}× o tempo do quadro, ${shading.pt}. A plana avalia o modelo nos vértices, como Gouraud, mas não compartilha nenhum: ${lit.flat} vértices iluminados contra ${lit.gouraud}. Com mais vértices que pixels (nível alto), as duas passam a custar mais que Phong, que ilumina só os pixels visíveis; a plana, que não compartilha nenhum, antes.`,
          en: `${size}×${size} px, level ${level}, ${rounds} interleaved rounds, front faces only. Frame: the median time of a frame forced to finish by a one-pixel read-back; GPU: the timer query's median; unlit: the mesh in one colour, the floor; above unlit: the shading's own cost, median ± half the interquartile range, ${clocks.en}; “< x (noise)”: not above the noise x. Error in 8-bit levels against Phong at level 32. Phong/Gouraud: ${whole}× the frame time, ${shading.en}. Flat evaluates the model at the vertices as Gouraud does, but shares none of them: ${lit.flat} vertices lit against ${lit.gouraud}. With more vertices than pixels (high levels) both cost more than Phong, which lights only the visible pixels; flat, sharing none, sooner.`,
        }),
      );
      out.method = method;
      stale.measured(at);
      lab.measurements = out;
      ctx.invalidate();
      return out;
    }
    const later = measureLater(ctx, measure, undefined, [results]);
    const crossing = createCrossover(ctx, {
      litScene: scene,
      params,
      model,
      currentLevel: () => params.level,
    });
    ctx.bindLecture(ctx.text, TEXT, {
      measurements: tableBox,
      crossover: crossing.box,
    });
    const lab = /** @type {any} */ (window).__lab;

    const views = createViews(ctx, 2, 2, [
      { pt: 'plana (normais das faces)', en: 'flat (face normals)' },
      { pt: 'Gouraud (por vértice)', en: 'Gouraud (per vertex)' },
      { pt: 'Phong (por fragmento)', en: 'Phong (per fragment)' },
      { pt: '|Gouraud − Phong|', en: '|Gouraud − Phong|' },
    ]);
    const legend = createDifferenceLegend(ctx);
    return {
      params,
      measure,
      /** The "Phong costs more: when" sweeps (tests call its measure with fewer rounds). */
      crossover: crossing,
      draw() {
        later.schedule();
        stale.check();
        frame.clear();
        const vps = views.layout();
        scene.begin(params.lights, params.surface);
        drawView('flat', vps[0]);
        drawView('gouraud', vps[1]);
        drawView('phong', vps[2]);
        // The difference view: Gouraud and Phong again, into textures of the view's size.
        // (Indexed, not destructured: destructuring an array makes an iterator every frame.)
        const w = vps[3][2];
        const h = vps[3][3];
        ensureTargets(w, h);
        local[2] = w;
        local[3] = h;
        for (let i = 0; i < 2; i++) {
          frame.clear(targets[i]);
          drawView(i === 0 ? 'gouraud' : 'phong', local, meshes, i !== 0, targets[i]);
        }
        diffTextures.imageA = targets[0];
        diffTextures.imageB = targets[1];
        diffValues.scale = params.differenceScale;
        difference.viewport = vps[3];
        frame.draw(difference);
        views.place();
        legend.update(params.differenceScale);
        legend.place(vps[3]);
      },
    };
  },
};
