/**
 * The speed/accuracy lab (issue 13): the lecture's sphere under one studio light, every setting
 * of its knobs (tessellation level; flat, Gouraud or Phong; the normal method: analytic, or
 * averaged from the faces unweighted, by area or by angle; fp16 mediump) rendered at one size and compared
 * with one reference, against what it costs: frame time (gl/frameTimer.js, interleaved rounds),
 * CPU build time and GPU bytes. Error against the reference: per-fragment highp Blinn-Phong on a
 * 512-segment sphere (its silhouette within 0.02 px of the true sphere's at these sizes),
 * rendered 4 × 4 supersampled and box-filtered; reported as RMSE, max, PSNR and share of pixels
 * over 1/255, over the whole image and over the interior (pixels the reference covers fully, away
 * from the silhouette's aliasing). Plotted error against time with the Pareto front and the site's
 * default (the Blinn-Phong page: Phong, 32 segments) marked. The knobs that belong to other
 * scenes (texture filter, bump step, buffer precision, depth format) are measured by their own
 * pages; this page lists them (lab-knobs.js).
 */
import { mat4 } from 'gl-matrix';
import { createSphere } from '../geometry/sphere.js';
import { flatShaded, vertexNormals } from '../geometry/normals.js';
import { weldIndexed } from '../geometry/mesh.js';
import { createLitScene } from '../app/scene/litScene.js';
import { BACKGROUND } from '../app/scene/scene.js';
import { lightRig, material } from '../shading/materials.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { measureLater } from '../app/measure/measureLater.js';
import { TIMING_SLICE_MS, REWARM_FRAMES } from '../gl/frameTimer.js';
import { summarize, paretoFront } from '../app/measure/stats.js';
import { EXTREMES } from './lab-extremes.js';
import { KNOBS } from './lab-knobs.js';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';
import { WITHIN_SHARE, DEFAULT_CLAIMS, defaultNote } from '../app/measure/defaults.js';
// The page's text: Markdown a language, beside this file (lab/text.pt.md, text.en.md).
import TEXT from './lab/text.md';

const LAB_LEVELS = Object.freeze([4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128]);
/**
 * The lab's shadings, each once: its panel label (also the plot's legend), its short name (table
 * and verdict), its colour in the plot, the program mode it draws with, whether a phone's fp16
 * mediump is emulated (EMULATE_MEDIUMP), and, for normals averaged from the faces (the normal
 * method as a knob), their weighting (geometry/normals.js).
 * @type {Readonly<Record<string, { label: import('../app/ui/i18n.js').Msg,
 *   short: import('../app/ui/i18n.js').Msg, color: string, mode: 'phong'|'gouraud', mediump?: boolean,
 *   weighting?: import('../geometry/normals.js').Weighting }>>}
 */
const SHADINGS = Object.freeze({
  // One normal per triangle, the model at its vertices (slide "Vetor normal": their colours are
  // nearly the same): per vertex, as Gouraud, on a mesh whose vertices are not shared.
  flat: {
    label: { pt: 'plana (flat)', en: 'flat' },
    short: { pt: 'plana', en: 'flat' },
    color: '#95a5a6',
    mode: 'gouraud',
  },
  gouraud: {
    label: { pt: 'Gouraud', en: 'Gouraud' },
    short: { pt: 'Gouraud', en: 'Gouraud' },
    color: '#3498db',
    mode: 'gouraud',
  },
  phong: {
    label: { pt: 'Phong', en: 'Phong' },
    short: { pt: 'Phong', en: 'Phong' },
    color: '#e67e22',
    mode: 'phong',
  },
  'phong-averaged': {
    label: { pt: 'Phong, normais médias', en: 'Phong, averaged normals' },
    short: { pt: 'Phong médias', en: 'Phong averaged' },
    color: '#9b59b6',
    mode: 'phong',
    weighting: 'unweighted',
  },
  'phong-area': {
    label: { pt: 'Phong, normais por área', en: 'Phong, area-weighted normals' },
    short: { pt: 'Phong área', en: 'Phong area' },
    color: '#1abc9c',
    mode: 'phong',
    weighting: 'area',
  },
  'phong-angle': {
    label: { pt: 'Phong, normais por ângulo', en: 'Phong, angle-weighted normals' },
    short: { pt: 'Phong ângulo', en: 'Phong angle' },
    color: '#f1c40f',
    mode: 'phong',
    weighting: 'angle',
  },
  'phong-fp16': {
    label: { pt: 'Phong, mediump fp16 (celular)', en: 'Phong, fp16 mediump (phone)' },
    short: { pt: 'Phong fp16', en: 'Phong fp16' },
    color: '#c0392b',
    mode: 'phong',
    mediump: true,
  },
});
export const LAB_SHADINGS = Object.freeze(Object.keys(SHADINGS));
/**
 * The sphere as a setting builds it: flat (face normals, each triangle's three vertices its own),
 * analytic normals n = p (Gouraud, Phong, Phong fp16), or averaged from the faces: the seam and
 * pole copies welded, then the faces' normals averaged at each vertex, unweighted as the slide
 * does ('phong-averaged'), by area or by the angle at the vertex (the normal method as a knob).
 * @param {string} shading @param {number} level
 * @returns {import('../gl/buffers.js').Mesh}
 */
export function labMesh(shading, level) {
  const s = createSphere({ segments: level, rings: Math.max(2, level >> 1) });
  if (shading === 'flat') return flatShaded(s);
  const weighting = SHADINGS[shading]?.weighting;
  if (!weighting) return s;
  const w = weldIndexed(s.positions, s.indices, 1e-6);
  const positions = Float32Array.from(w.positions);
  return {
    positions,
    normals: vertexNormals(positions, w.indices, { weighting }),
    indices: w.indices,
  };
}

/** The Blinn-Phong page's default view: per fragment, 32 segments. */
const SITE_DEFAULT = Object.freeze({ shading: 'phong', level: 32 });
const SS = 4;
// "Within 1/255 of the reference" in the interior (WITHIN_SHARE, app/defaults.js): at most 1 % of
// its pixels over one level (the reference averages 16 samples over each pixel, so a single point
// sample a pixel is off by more than a level somewhere on a steep highlight whatever the
// tessellation). One rule for the lab and for every page's default.
const REFERENCE_SEGMENTS = 512;
const BG = BACKGROUND.map((c) => Math.round(c * 255));

/**
 * @typedef {{ shading: string, level: number, triangles: number, bytes: number, buildMs: number,
 *   ms: number, iqr: number, rmse: number, max: number, psnr: number, over: number,
 *   interiorMax: number, interiorOver: number, front?: boolean, isDefault?: boolean }} Row
 */

/**
 * Error of an RGBA8 read-back against the reference (levels, 0..255, float per channel) and its
 * coverage (0..1 per pixel). Pure.
 * @param {Uint8Array} px @param {Float64Array} ref @param {Float64Array} cover
 */
export function imageError(px, ref, cover) {
  let sum = 0;
  let n = 0;
  let max = 0;
  let over = 0;
  let inner = 0;
  let innerMax = 0;
  let innerOver = 0;
  for (let p = 0; p < cover.length; p++) {
    const i = p * 4;
    const bgHere = px[i] === BG[0] && px[i + 1] === BG[1] && px[i + 2] === BG[2];
    if (cover[p] === 0 && bgHere) continue;
    let d = 0;
    for (let k = 0; k < 3; k++) {
      const e = px[i + k] - ref[p * 3 + k];
      sum += e * e;
      d = Math.max(d, Math.abs(e));
    }
    n++;
    max = Math.max(max, d);
    if (d > 1) over++;
    if (cover[p] === 1 && !bgHere) {
      inner++;
      innerMax = Math.max(innerMax, d);
      if (d > 1) innerOver++;
    }
  }
  const rmse = n ? Math.sqrt(sum / (3 * n)) : 0;
  return {
    rmse,
    max,
    psnr: rmse > 0 ? 20 * Math.log10(255 / rmse) : Infinity,
    over: n ? over / n : 0,
    interiorMax: innerMax,
    interiorOver: inner ? innerOver / inner : 0,
  };
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  // One fixed view: the one measured.
  camera: false,
  mount(ctx) {
    const { values: params } = ctx.declare([
      {
        key: 'size',
        type: 'choice',
        value: 192,
        options: [128, 192, 256].map((n) => ({ value: n, label: { pt: `${n}²`, en: `${n}²` } })),
        label: { pt: 'tamanho medido (px)', en: 'measured size (px)' },
      },
      {
        key: 'shading',
        type: 'choice',
        value: SITE_DEFAULT.shading,
        options: Object.entries(SHADINGS).map(([value, s]) => ({ value, label: s.label })),
        label: { pt: 'tonalização (vista)', en: 'shading (view)' },
      },
      {
        key: 'level',
        type: 'number',
        value: SITE_DEFAULT.level,
        min: 4,
        max: 128,
        integer: true,
        label: { pt: 'divisões (vista)', en: 'divisions (view)' },
      },
      {
        key: 'run',
        type: 'action',
        run: () => void later.run(),
        label: { pt: 'medir o laboratório', en: 'measure the lab' },
      },
    ]);
    const scene = createLitScene(ctx);
    const frame = ctx.scene;
    const lights = lightRig('studio');
    const surface = material('gold');
    const model = mat4.create();
    const opts = { model, doubleSided: false, target: null, label: 'sphere' };
    /** @type {Map<string, import('../gl/buffers.js').Mesh>} */
    const meshCache = new Map();
    /** The last setting asked for, and its mesh: a frame of the same view makes no key. */
    let lastShading = '';
    let lastLevel = NaN;
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let lastMesh = null;
    const meshFor = (/** @type {string} */ shading, /** @type {number} */ level) => {
      if (lastMesh && shading === lastShading && level === lastLevel) return lastMesh;
      const key = `${shading} ${level}`;
      let m = meshCache.get(key);
      if (!m) {
        m = labMesh(shading, level);
        if (meshCache.size > 4) meshCache.clear();
        meshCache.set(key, m);
      }
      lastShading = shading;
      lastLevel = level;
      lastMesh = m;
      return m;
    };
    const modeOf = (/** @type {string} */ s) => SHADINGS[s].mode;
    const halfOpts = { ...opts, mediump: true };
    const optsOf = (/** @type {string} */ s) => (SHADINGS[s].mediump ? halfOpts : opts);

    // The plot first, beside the picture in the first screen (at 1280 × 800 under the panel),
    // its verdict under it; then what is measured, and how.
    const plotBox = el('div', { class: 'plots lab-plot' });
    // While the lab measures, its room says so (style.css shows the attribute in the empty box).
    ctx.onLang((l) =>
      plotBox.setAttribute(
        'data-waiting',
        l === 'pt'
          ? 'Medindo cada ajuste contra a referência: o gráfico aparece aqui ao terminar.'
          : 'Measuring every setting against the reference: the plot appears here when it is done.',
      ),
    );
    const verdict = el('p', { 'data-testid': 'lab-verdict' });
    describePlot(ctx, plotBox, {
      pt: 'Gráfico: RMSE contra ms por quadro, em escalas log, uma série por tonalização, com a fronteira de Pareto e o padrão do site; os números estão na tabela.',
      en: "Chart: RMSE against ms a frame, on log scales, one series a shading, with the Pareto front and the site's default; the numbers are in the table.",
    });
    const table = el('table', { 'data-testid': 'lab-table' });
    // The extremes suite: each family, what holds there, and the test that holds it.
    const extremes = el('table', { 'data-testid': 'lab-extremes' });
    tableHead(ctx, extremes, [
      { pt: 'família', en: 'family' },
      { pt: 'o que vale', en: 'what holds' },
      { pt: 'teste', en: 'test' },
    ]);
    for (const x of EXTREMES) {
      const tr = el('tr', {}, extremes);
      ctx.bindText(el('td', {}, tr), x.family);
      ctx.bindText(el('td', {}, tr), x.holds);
      const code = el('code', {}, el('td', {}, tr));
      code.textContent = `${x.file}: “${x.test}”`;
    }
    // The knobs measured on the scenes that teach them (one hook each, collected by npm run lab).
    // A list, not a table: four columns of sentences do not fit a phone.
    const knobs = el('ul', { 'data-testid': 'lab-knobs', class: 'knobs' });
    for (const k of KNOBS) {
      const li = el('li', { 'data-knob': k.id }, knobs);
      ctx.bindText(el('b', {}, li), k.knob);
      ctx.bindText(el('span', {}, li), {
        pt: `: ${k.scene.pt}. Bytes na GPU: ${k.bytes.pt}. Erro: ${k.error.pt}. Medido em `,
        en: `: ${k.scene.en}. GPU bytes: ${k.bytes.en}. Error: ${k.error.en}. Measured on `,
      });
      const a = el('a', { href: `page.html?p=${encodeURIComponent(k.page)}` }, li);
      ctx.bindText(a, ctx.titleOf(k.page) ?? { pt: k.page, en: k.page });
      li.append('.');
    }
    // Every page's default against the same rule, measured by tests/browser/defaults.test.js.
    const defaults = el('table', { 'data-testid': 'lab-defaults' });
    tableHead(ctx, defaults, [
      { pt: 'página', en: 'page' },
      { pt: 'o padrão', en: 'the default' },
    ]);
    for (const c of DEFAULT_CLAIMS) {
      const tr = el('tr', { 'data-page': c.page }, defaults);
      ctx.bindText(el('td', {}, tr), ctx.titleOf(c.page) ?? { pt: c.page, en: c.page });
      ctx.bindText(el('td', {}, tr), defaultNote(c));
    }
    ctx.bindLecture(ctx.text, TEXT, {
      plot: plotBox,
      verdict: verdict,
      table: table,
      extremes: extremes,
      knobs: knobs,
      defaults: defaults,
    });
    /** @type {Row[]} */
    let rows = [];
    /** @type {any} */
    let chart = null;

    /** @type {Promise<Row[]>|null} */
    let running = null;
    /** A second press while a measurement runs waits for that one (they share targets). */
    function measure(/** @type {Parameters<typeof measureOnce>[0]} */ o = {}) {
      running ??= measureOnce(o).finally(() => {
        running = null;
      });
      return running;
    }
    // Between settings the page gets its turn (a frame, a click): the lab's read-backs take
    // seconds in all, and a page that stops answering for that long looks broken.
    const yieldToPage = () => new Promise((resolve) => setTimeout(resolve, 0));
    const gone = () => ctx.signal.aborted || frame.lost;

    /**
     * @param {{ levels?: readonly number[], shadings?: readonly string[], rounds?: number,
     *   slice?: number, rewarm?: number }} [o]  slice: the timing's yield interval (Infinity:
     *   none; the bench's bias); rewarm: untimed frames after each yield (gl/frameTimer.js)
     * @returns {Promise<Row[]>}
     */
    async function measureOnce({
      levels = LAB_LEVELS,
      shadings = LAB_SHADINGS,
      rounds = 5,
      slice = TIMING_SLICE_MS,
      rewarm = REWARM_FRAMES,
    } = {}) {
      const size = Number(params.size);
      const big = size * SS;
      // The reference, supersampled and box-filtered; its coverage from the background test.
      const refTarget = frame.target('lab-reference', big, big);
      const refMesh = createSphere({
        segments: REFERENCE_SEGMENTS,
        rings: REFERENCE_SEGMENTS >> 1,
      });
      // Long read-backs wait for the GPU between tasks, not in one (no task over 200 ms).
      await yieldToPage();
      if (gone()) return rows;
      frame.clear(refTarget);
      scene.begin(lights, surface);
      // Exact: no depth-recovered position (the dense shortcut) in the reference.
      scene.draw(refMesh, [0, 0, big, big], 'phong', { ...opts, target: refTarget });
      await frame.gpuIdle();
      if (gone()) return rows;
      const hi = new Uint8Array(big * big * 4);
      frame.read(refTarget, [0, 0, big, big], hi);
      frame.dropTarget('lab-reference');
      const ref = new Float64Array(size * size * 3);
      const cover = new Float64Array(size * size);
      for (let y = 0; y < big; y++)
        for (let x = 0; x < big; x++) {
          const i = (y * big + x) * 4;
          const p = ((y / SS) | 0) * size + ((x / SS) | 0);
          for (let k = 0; k < 3; k++) ref[p * 3 + k] += hi[i + k] / (SS * SS);
          const bg = hi[i] === BG[0] && hi[i + 1] === BG[1] && hi[i + 2] === BG[2];
          if (!bg) cover[p] += 1 / (SS * SS);
        }
      for (let p = 0; p < cover.length; p++) if (cover[p] > 1 - 1e-9) cover[p] = 1;

      const target = frame.target('lab', size, size);
      const rect = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, size, size]);
      const corner = /** @type {import('../app/scene/viewports.js').Rect} */ ([0, 0, 1, 1]);
      const px = new Uint8Array(size * size * 4);
      const one = new Uint8Array(4);
      /** @type {Row[]} */
      const out = [];
      /** @type {import('../gl/frameTimer.js').Variant[]} */
      const variants = [];
      for (const shading of shadings)
        for (const level of levels) {
          await yieldToPage();
          if (gone()) return rows;
          const t0 = performance.now();
          const mesh = labMesh(shading, level);
          const buildMs = performance.now() - t0;
          // A timed frame: its options made once, with the setting.
          const mode = modeOf(shading);
          const drawOpts = { ...optsOf(shading), target };
          const draw = () => {
            frame.clear(target);
            scene.begin(lights, surface);
            scene.draw(mesh, rect, mode, drawOpts);
          };
          draw();
          await frame.gpuIdle();
          if (gone()) return rows;
          frame.read(target, rect, px);
          const e = imageError(px, ref, cover);
          const bytes =
            mesh.positions.byteLength +
            /** @type {Float32Array} */ (mesh.normals).byteLength +
            /** @type {Uint16Array} */ (mesh.indices).byteLength;
          out.push({
            shading,
            level,
            triangles: /** @type {Uint16Array} */ (mesh.indices).length / 3,
            bytes,
            buildMs,
            ms: NaN,
            iqr: NaN,
            ...e,
          });
          variants.push({
            name: `${shading} ${level}`,
            draw,
            finish: () => frame.read(target, corner, one),
          });
        }
      // The timing gives the page back every 50 ms (gl/frameTimer.js), and stops with the page.
      const t = await frame.frameTimer().time(variants, { rounds, slice, rewarm, stop: gone });
      if (t.stopped || gone()) return rows;
      frame.dropTarget('lab');
      out.forEach((r, i) => {
        const s = summarize(t.wall[variants[i].name]);
        r.ms = s.median;
        r.iqr = s.iqr;
      });
      for (const i of paretoFront(out.map((r) => ({ x: r.ms, y: r.rmse })))) out[i].front = true;
      for (const r of out)
        r.isDefault = r.shading === SITE_DEFAULT.shading && r.level === SITE_DEFAULT.level;
      rows = out;
      show();
      return out;
    }

    const fmt = (/** @type {number} */ v, /** @type {number} */ d) =>
      Number.isFinite(v) ? v.toFixed(d) : '∞';
    function show() {
      if (!rows.length) return;
      const within = rows.filter((r) => r.interiorOver <= WITHIN_SHARE);
      // The cheapest within: the fastest, or a setting timed within the noise of it (their
      // interquartile ranges) that has fewer triangles or a simpler shading (the panel's order).
      const fastest = within.length ? within.reduce((a, b) => (b.ms < a.ms ? b : a)) : null;
      const cheapest = fastest
        ? within
            .filter((r) => r.ms <= fastest.ms + Math.max(fastest.iqr, r.iqr))
            .sort(
              (a, b) =>
                a.level - b.level ||
                LAB_SHADINGS.indexOf(a.shading) - LAB_SHADINGS.indexOf(b.shading),
            )[0]
        : null;
      const def = rows.find((r) => r.isDefault);
      const name = (/** @type {Row} */ r, /** @type {'pt'|'en'} */ l) =>
        `${SHADINGS[r.shading].short[l]} ${r.level}`;
      const msg = (/** @type {'pt'|'en'} */ l) => {
        const anyWhole = rows.some((r) => r.max <= 1);
        const whole = anyWhole
          ? ''
          : l === 'pt'
            ? 'Nenhum ajuste fica a 1/255 da referência na imagem toda: o serrilhado da silhueta sozinho passa disso. '
            : "No setting is within 1/255 of the reference over the whole image: the silhouette's aliasing alone exceeds it. ";
        const c = cheapest
          ? l === 'pt'
            ? `No interior, o ajuste mais barato a 1/255 (no máximo 1 % dos pixels acima; um empate dentro do ruído da medida vai para menos triângulos, depois para a tonalização mais simples) é ${name(cheapest, l)} (${fmt(cheapest.ms, 2)} ms).`
            : `In the interior, the cheapest setting within 1/255 (at most 1 % of the pixels over; a tie within the timing noise goes to fewer triangles, then the simpler shading) is ${name(cheapest, l)} (${fmt(cheapest.ms, 2)} ms).`
          : l === 'pt'
            ? 'No interior, nenhum ajuste medido fica a 1/255.'
            : 'In the interior, no measured setting is within 1/255.';
        const d = def
          ? l === 'pt'
            ? ` O padrão do site (${name(def, l)}): ${fmt(def.interiorOver * 100, 1)} % do interior acima de 1/255, ${def.front ? 'na fronteira de Pareto' : 'fora da fronteira de Pareto'}${cheapest && cheapest !== def ? (cheapest.ms > def.ms ? `; mais grosso que ${name(cheapest, l)} de propósito: a página de Blinn-Phong ensina a deformação do brilho ao reduzir as divisões, e abre rápida` : `; ${name(cheapest, l)} bastaria aqui`) : ''}.`
            : ` The site's default (${name(def, l)}): ${fmt(def.interiorOver * 100, 1)} % of the interior over 1/255, ${def.front ? 'on the Pareto front' : 'off the Pareto front'}${cheapest && cheapest !== def ? (cheapest.ms > def.ms ? `; coarser than ${name(cheapest, l)} on purpose: the Blinn-Phong page teaches how the highlight distorts as the divisions drop, and opens fast` : `; ${name(cheapest, l)} would do here`) : ''}.`
          : '';
        return whole + c + d;
      };
      // Portuguese decimals take a comma.
      ctx.bindText(verdict, { pt: msg('pt').replace(/(\d)\.(\d)/g, '$1,$2'), en: msg('en') });
      tableHead(ctx, table, [
        { pt: 'ajuste', en: 'setting' },
        { pt: 'triângulos', en: 'triangles' },
        { pt: 'bytes na GPU', en: 'GPU bytes' },
        { pt: 'montagem (ms)', en: 'build (ms)' },
        { pt: 'quadro (ms)', en: 'frame (ms)' },
        { pt: 'RMSE', en: 'RMSE' },
        { pt: 'máx', en: 'max' },
        { pt: 'PSNR (dB)', en: 'PSNR (dB)' },
        { pt: '> 1/255', en: '> 1/255' },
        { pt: 'interior máx', en: 'interior max' },
        { pt: 'Pareto', en: 'Pareto' },
      ]);
      for (const r of rows) {
        const tr = el(
          'tr',
          {
            'data-setting': `${r.shading} ${r.level}`,
            class: r.isDefault ? 'current' : '',
            ...(r.front ? { 'data-front': '' } : {}),
          },
          table,
        );
        ctx.bindText(el('td', {}, tr), { pt: name(r, 'pt'), en: name(r, 'en') });
        for (const v of [
          String(r.triangles),
          String(r.bytes),
          fmt(r.buildMs, 1),
          `${fmt(r.ms, 2)} ± ${fmt(r.iqr / 2, 2)}`,
          fmt(r.rmse, 2),
          fmt(r.max, 0),
          fmt(r.psnr, 1),
          `${fmt(r.over * 100, 1)} %`,
          fmt(r.interiorMax, 1),
          r.front ? '●' : '',
        ])
          numberCell(ctx, tr, v);
      }
      plot();
    }

    /** Error against time, one series a shading, the Pareto front as a line, the default marked. */
    function plot() {
      const data = rows;
      loadUPlot(ctx).then((UPlot) => {
        if (!UPlot || !data.length) return;
        chart?.destroy();
        const xs = [...new Set(data.map((r) => r.ms))].sort((a, b) => a - b);
        const col = (/** @type {(r: Row) => boolean} */ keep) =>
          xs.map((x) => {
            const r = data.find((q) => q.ms === x && keep(q));
            return r ? Math.max(r.rmse, 1e-3) : null;
          });
        const dots = (/** @type {string} */ color) => ({
          stroke: color,
          width: 0,
          points: { show: true, size: 7, fill: color },
        });
        chart = new UPlot(
          {
            width: Math.min(560, ctx.text.clientWidth || 560),
            height: 260,
            scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
            axes: themedAxes(ctx, [
              { label: ctx.t({ pt: 'ms por quadro', en: 'ms a frame' }) },
              { label: 'RMSE', size: 55 },
            ]),
            series: legendValues(ctx, [
              { label: 'ms' },
              ...Object.values(SHADINGS).map((x) => ({
                label: ctx.t(x.label),
                ...dots(x.color),
              })),
              {
                label: ctx.t({ pt: 'fronteira de Pareto', en: 'Pareto front' }),
                // Dashed and pale: no shading's dots share its colour (area weighting's teal did).
                stroke: '#ecf0f1',
                dash: [6, 4],
                spanGaps: true,
                points: { show: false },
              },
              {
                label: ctx.t({ pt: 'padrão do site', en: "site's default" }),
                ...dots('#ffb347'),
                points: { show: true, size: 13, fill: 'transparent', stroke: '#ffb347' },
              },
            ]),
          },
          /** @type {any} */ ([
            xs,
            ...Object.keys(SHADINGS).map((k) => col((r) => r.shading === k)),
            col((r) => !!r.front),
            col((r) => !!r.isDefault),
          ]),
          plotBox,
        );
      });
    }
    ctx.onLang(() => plot());
    // A chart holds listeners of its own: it goes with the page.
    ctx.signal.addEventListener('abort', () => chart?.destroy());
    const later = measureLater(ctx, measure);

    /** The view's square, centred (updated in place). @type {import('../app/scene/viewports.js').Rect} */
    const square = [0, 0, 1, 1];
    return {
      params,
      measure,
      get rows() {
        return rows;
      },
      draw() {
        later.schedule();
        frame.clear();
        const w = frame.width;
        const h = frame.height;
        const s = Math.min(w, h);
        square[0] = (w - s) >> 1;
        square[1] = (h - s) >> 1;
        square[2] = s;
        square[3] = s;
        scene.begin(lights, surface);
        const shading = String(params.shading);
        scene.draw(
          meshFor(shading, Math.round(params.level)),
          square,
          modeOf(shading),
          optsOf(shading),
        );
      },
    };
  },
};
