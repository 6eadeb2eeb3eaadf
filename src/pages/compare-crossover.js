/**
 * "Phong costs more": when, measured. Gouraud lights every vertex; Phong lights every covered
 * pixel. So Phong costs more while the covered pixels outnumber the lit vertices, and Gouraud
 * costs more past that. Two sweeps of the compare page's teapot, timed by gl/frameTimer.js in
 * interleaved rounds, single-sided: frame time against the triangle count at a fixed canvas
 * size, and against the canvas size at the current level. Each point's verdict (which one costs
 * more beyond the noise, app/stats.js) gives the crossover, and the current view is marked.
 */
import { createTeapot } from '../geometry/teapot.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { summarize, believedTimes, dearer, crossover } from '../app/measure/stats.js';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';

const SWEEP_LEVELS = Object.freeze([1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64]);
const SWEEP_SIZES = Object.freeze([64, 128, 256, 512, 1024]);
const SWEEP_SIZE = 256;

/**
 * @typedef {{ x: number, level: number, size: number, triangles: number, vertices: number,
 *   gouraud: number, phong: number, verdict: 'a'|'b'|'tie' }} Point
 *   verdict: 'a' Phong costs more, 'b' Gouraud costs more, 'tie' within the noise
 */

/**
 * @param {import('../app/host/page.js').PageContext} ctx
 * @param {{ litScene: ReturnType<typeof import('../app/scene/litScene.js').createLitScene>,
 *   params: any, model: import('gl-matrix').mat4, currentLevel: () => number }} parts
 */
export function createCrossover(ctx, { litScene, params, model, currentLevel }) {
  const frame = ctx.scene;
  // The section's heading and its paragraph are the compare page's text (compare/text.*.md),
  // which places the section after them ({{crossover}}).
  const box = el('section', { class: 'crossover', 'data-testid': 'crossover' });
  const verdictText = el('p', { 'data-testid': 'crossover-verdict' }, box);
  // Until the sweep runs, the section says how to run it (it was a blank gap under its heading).
  ctx.bindText(verdictText, {
    pt: 'Ainda não medido: o botão “medir quando Phong custa mais”, no painel, desenha aqui as duas curvas (alguns segundos).',
    en: 'Not measured yet: the button “measure when Phong costs more”, in the panel, draws the two curves here (a few seconds).',
  });
  const plots = el('div', { class: 'plots' }, box);
  describePlot(ctx, plots, {
    pt: 'Gráficos: ms por quadro de Gouraud e de Phong, contra os triângulos e contra os pixels, em escalas log; os números estão na tabela.',
    en: "Charts: Gouraud's and Phong's ms a frame, against the triangles and against the pixels, on log scales; the numbers are in the table.",
  });
  const table = el('table', { 'data-testid': 'crossover-table' }, box);
  /** @type {{ byLevel: Point[], bySize: Point[], level: number, method: string }|null} */
  let last = null;
  /** @type {any[]} */
  let charts = [];
  let runs = 0;

  /**
   * Gouraud, Phong at one level and size: the harness's per-round times and the verdict.
   * @param {import('../gl/buffers.js').Mesh} mesh @param {number} size @param {number} rounds
   */
  async function point(mesh, size, rounds) {
    const target = frame.target('crossover', size, size);
    const rect = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, size, size]);
    const one = new Uint8Array(4);
    const onePixel = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, 1, 1]);
    const opts = { model, doubleSided: false, target, label: 'teapot (sweep)' };
    const variant = (/** @type {'gouraud'|'phong'} */ mode) => ({
      name: mode,
      draw() {
        frame.clear(target);
        litScene.begin(params.lights, params.surface);
        litScene.draw(mesh, rect, mode, opts);
      },
      finish: () => frame.read(target, onePixel, one),
    });
    const t = await frame.frameTimer().time([variant('gouraud'), variant('phong')], { rounds });
    const { samples: s, resolution, method } = believedTimes(t);
    return {
      gouraud: summarize(s.gouraud).median,
      phong: summarize(s.phong).median,
      verdict: dearer(s.phong, s.gouraud, resolution),
      method,
      stopped: t.stopped,
    };
  }

  /**
   * Both sweeps. Resolves with what the section shows.
   * @param {{ rounds?: number, levels?: readonly number[], sizes?: readonly number[] }} [opts]
   */
  async function measure({ rounds = 6, levels = SWEEP_LEVELS, sizes = SWEEP_SIZES } = {}) {
    const run = ++runs;
    const level = Math.round(currentLevel());
    const allLevels = [...new Set([...levels, level])].sort((a, b) => a - b);
    /** @type {Point[]} */
    const byLevel = [];
    let method = '';
    for (const lv of allLevels) {
      const mesh = createTeapot({ level: lv });
      const p = await point(mesh, SWEEP_SIZE, rounds);
      if (run !== runs || ctx.signal.aborted || p.stopped) return last;
      method = p.method;
      const triangles = /** @type {Uint32Array} */ (mesh.indices).length / 3;
      byLevel.push({
        ...p,
        x: triangles,
        level: lv,
        size: SWEEP_SIZE,
        triangles,
        vertices: mesh.positions.length / 3,
      });
    }
    /** @type {Point[]} */
    const bySize = [];
    const mesh = createTeapot({ level });
    for (const size of sizes) {
      const p = await point(mesh, size, rounds);
      if (run !== runs || ctx.signal.aborted || p.stopped) return last;
      bySize.push({
        ...p,
        x: size * size,
        level,
        size,
        triangles: /** @type {Uint32Array} */ (mesh.indices).length / 3,
        vertices: mesh.positions.length / 3,
      });
    }
    frame.dropTarget('crossover');
    last = { byLevel, bySize, level, method };
    show();
    return last;
  }

  const fmt = (/** @type {number} */ n, /** @type {'pt'|'en'} */ l) =>
    n.toLocaleString(l === 'pt' ? 'pt-BR' : 'en-US');
  const VERDICT = {
    a: { pt: 'Phong custa mais', en: 'Phong costs more' },
    b: { pt: 'Gouraud custa mais', en: 'Gouraud costs more' },
    tie: { pt: 'dentro do ruído', en: 'within the noise' },
  };

  /** The verdict text, the table and the plots, in the page's language. */
  function show() {
    if (!last) return;
    const { byLevel, bySize, level, method } = last;
    const cross = crossover(
      byLevel.map((p) => p.triangles),
      byLevel.map((p) => p.verdict),
    );
    const here = byLevel.find((p) => p.level === level);
    const sizeCross = crossover(
      bySize.map((p) => p.x),
      bySize.map((p) => (p.verdict === 'a' ? 'b' : p.verdict === 'b' ? 'a' : 'tie')),
    );
    const msg = (/** @type {'pt'|'en'} */ l) => {
      const where = cross
        ? l === 'pt'
          ? `A ${SWEEP_SIZE}×${SWEEP_SIZE} px, Phong custa mais até ${fmt(cross.lastA, l)} triângulos; a partir de ${fmt(cross.firstB, l)}, Gouraud custa mais.`
          : `At ${SWEEP_SIZE}×${SWEEP_SIZE} px, Phong costs more up to ${fmt(cross.lastA, l)} triangles; from ${fmt(cross.firstB, l)}, Gouraud costs more.`
        : l === 'pt'
          ? `A ${SWEEP_SIZE}×${SWEEP_SIZE} px, a varredura (${fmt(byLevel[0].triangles, l)} a ${fmt(byLevel[byLevel.length - 1].triangles, l)} triângulos) não mostra a troca.`
          : `At ${SWEEP_SIZE}×${SWEEP_SIZE} px, the sweep (${fmt(byLevel[0].triangles, l)} to ${fmt(byLevel[byLevel.length - 1].triangles, l)} triangles) shows no crossover.`;
      const now = here
        ? l === 'pt'
          ? ` A vista atual (nível ${level}, ${fmt(here.triangles, l)} triângulos): ${VERDICT[here.verdict].pt}.`
          : ` The current view (level ${level}, ${fmt(here.triangles, l)} triangles): ${VERDICT[here.verdict].en.toLowerCase()}.`
        : '';
      const sizes = sizeCross
        ? l === 'pt'
          ? ` No nível ${level}, Gouraud custa mais até ${fmt(sizeCross.lastA, l)} pixels; a partir de ${fmt(sizeCross.firstB, l)}, Phong.`
          : ` At level ${level}, Gouraud costs more up to ${fmt(sizeCross.lastA, l)} pixels; from ${fmt(sizeCross.firstB, l)}, Phong does.`
        : '';
      const clock = l === 'pt' ? ` (Relógio: ${method}.)` : ` (Clock: ${method}.)`;
      return where + now + sizes + clock;
    };
    ctx.bindText(verdictText, { pt: msg('pt'), en: msg('en') });
    tableHead(ctx, table, [
      { pt: 'nível', en: 'level' },
      { pt: 'px', en: 'px' },
      { pt: 'triângulos', en: 'triangles' },
      { pt: 'vértices', en: 'vertices' },
      { pt: 'Gouraud (ms)', en: 'Gouraud (ms)' },
      { pt: 'Phong (ms)', en: 'Phong (ms)' },
      { pt: 'veredito', en: 'verdict' },
    ]);
    for (const p of [...byLevel, ...bySize]) {
      const tr = el(
        'tr',
        {
          'data-verdict': p.verdict,
          class: p.level === level && p.size === SWEEP_SIZE ? 'current' : '',
        },
        table,
      );
      for (const v of [p.level, `${p.size}²`, p.triangles, p.vertices])
        el('td', {}, tr).textContent = String(v);
      numberCell(ctx, tr, p.gouraud.toFixed(3));
      numberCell(ctx, tr, p.phong.toFixed(3));
      ctx.bindText(el('td', {}, tr), VERDICT[p.verdict]);
    }
    draw();
  }

  /** The plots (uPlot, loaded only when there is something to plot), rebuilt on a language switch. */
  function draw() {
    if (!last) return;
    const data = last;
    loadUPlot(ctx).then((UPlot) => {
      if (!UPlot) return;
      for (const c of charts) c.destroy();
      plots.replaceChildren();
      const width = Math.min(520, ctx.text.clientWidth || 520);
      const series = (/** @type {import('../app/ui/i18n.js').Msg} */ xLabel) => [
        { label: ctx.t(xLabel) },
        { label: 'Gouraud', stroke: '#3498db', points: { show: true } },
        { label: 'Phong', stroke: '#e67e22', points: { show: true } },
        {
          label: ctx.t({ pt: 'vista atual', en: 'current view' }),
          stroke: '#ffb347',
          width: 0,
          points: { show: true, size: 12, fill: '#ffb347' },
        },
      ];
      const plot = (
        /** @type {Point[]} */ pts,
        /** @type {import('../app/ui/i18n.js').Msg} */ xLabel,
        /** @type {(p: Point) => boolean} */ isCurrent,
      ) =>
        new UPlot(
          {
            width,
            height: 220,
            scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
            axes: themedAxes(ctx, [{ label: ctx.t(xLabel) }, { label: 'ms', size: 55 }]),
            series: legendValues(ctx, series(xLabel)),
          },
          /** @type {any} */ ([
            pts.map((p) => p.x),
            pts.map((p) => p.gouraud),
            pts.map((p) => p.phong),
            pts.map((p) => (isCurrent(p) ? Math.max(p.gouraud, p.phong) : null)),
          ]),
          el('div', {}, plots),
        );
      charts = [
        plot(
          data.byLevel,
          { pt: `triângulos (${SWEEP_SIZE}² px)`, en: `triangles (${SWEEP_SIZE}² px)` },
          (p) => p.level === data.level,
        ),
        plot(
          data.bySize,
          { pt: `pixels (nível ${data.level})`, en: `pixels (level ${data.level})` },
          (p) => p.size === SWEEP_SIZE,
        ),
      ];
    });
  }
  ctx.onLang(() => draw());
  // The charts hold listeners of their own: they go with the page.
  ctx.signal.addEventListener('abort', () => {
    for (const c of charts) c.destroy();
    charts = [];
  });

  return {
    /** The section: the verdict, the plots and the table (the page places it in its text). */
    box,
    measure,
    get last() {
      return last;
    },
  };
}
