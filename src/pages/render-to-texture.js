/**
 * Render to texture (slide "Renderizar em textura": FBOs, image processing, GPGPU). A scene is
 * drawn into a framebuffer object (a colour texture and a depth attachment), then processed live
 * by full-screen passes (a separable Gaussian blur by ping-pong, Sobel edges), and the result is
 * used as the texture of a plane in a second scene. Each filter is checked against a float64 JS
 * reference on the read-back (shading/imageFilters.js; within 1/255 in RGBA8, 1e-3 in half
 * float). GPGPU: the lecture's Blinn-Phong equation for 65 536 inputs in a fragment shader,
 * read back from a float target and compared with the JS model (shading/gpgpu.js). The GPGPU
 * view is a chart: its axes (in each block, N·V across and the normal's azimuth up) and each
 * block's shininess are written on it, the legend in the text. The plane of the second scene has
 * the texture's aspect (the first view's), so the picture is not squeezed.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { createPlane, FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { createLitScene } from '../app/scene/litScene.js';
import { createViews } from '../app/scene/viewports.js';
import { createFrameUniforms, updateMatrices } from '../shading/frame.js';
import { material, lightRig } from '../shading/materials.js';
import {
  gaussianWeights,
  gaussianBlur,
  sobel,
  store8,
  storeHalf,
  maxDifference,
  MAX_RADIUS,
} from '../shading/imageFilters.js';
import { gpgpuReference } from '../shading/gpgpu.js';
import { createGpgpuPass } from '../app/scene/gpgpuPass.js';
import { FULL_SCREEN } from '../gl/renderer.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { createShowPass } from '../app/scene/showPass.js';
import { teapotModelMatrix } from './teapot.js';
// The page's text: Markdown a language, beside this file (render-to-texture/text.pt.md, text.en.md).
import TEXT from './render-to-texture/text.md';

/**
 * The checks' fixed size (the numbers do not follow the window; the text's heading names it), and
 * the GPGPU grid's.
 */
const CHECK_WIDTH = 96;
const CHECK_HEIGHT = 72;
const GPGPU_SIZE = 256;
/** The bounds the read-backs are held to. */
const BOUNDS = Object.freeze({ rgba8: 1 / 255, rgba16f: 1e-3 });
/** The second scene's plane fits this box (world units), at the texture's aspect. */
const PLANE_BOX = Object.freeze([2, 1.5]);
/** Each GPGPU block's shininess, as shaders/rtt/gpgpu.frag has it (2^(10 b / 15), 1 to 1024). */
const BLOCK_BETAS = Object.freeze(
  Array.from({ length: 16 }, (_, b) => {
    const beta = 2 ** ((10 * b) / 15);
    return beta < 10 ? beta.toFixed(1).replace(/\.0$/, '') : beta.toFixed(0);
  }),
);
/**
 * The GPGPU chart's layout (CSS pixels): room above the square for the tile's name, below and
 * left for the axes' names, the gap and the legend's width beside it; the smallest block that
 * shows its β, and the square under which the axes' names are short.
 */
const CHART = Object.freeze({
  top: 24,
  bottom: 18,
  left: 18,
  gap: 6,
  legend: 130,
  block: 30,
  small: 100,
});

/** @typedef {import('../gl/renderer.js').Target} Target */

/** The first scene's background: lighter than the page's, so the plane shows in the second. */
const SCENE_BACKGROUND = Object.freeze([0.2, 0.23, 0.3, 1]);

/**
 * The GPGPU view as a chart: the square of the grid placed in its tile with room for the axes'
 * names (left and below), each block's β in its corner and a short legend beside it when the
 * tile is wide enough (the text has the whole legend). DOM labels over the canvas, moved only
 * when the tile moves: a frame with the same layout touches nothing.
 * @param {import('../app/host/page.js').PageContext} ctx
 */
function createChart(ctx) {
  const label = (/** @type {import('../app/ui/i18n.js').Msg} */ m, /** @type {string} */ size) => {
    const e = el('span', { class: 'vlabel' }, ctx.stage);
    e.style.fontSize = size;
    e.style.top = '0';
    e.style.whiteSpace = 'nowrap';
    ctx.bindText(e, m);
    return e;
  };
  // The axes' names, in full, and short for a small square (a phone's tile).
  const names = {
    across: [numbers('N·V: 1 → −1'), numbers('N·V →')],
    up: [numbers('φ: 0° → 360°'), numbers('φ →')],
  };
  const across = label(names.across[0], '0.7rem');
  const up = label(names.up[0], '0.7rem');
  up.style.transformOrigin = '0 0';
  up.style.transform = 'rotate(-90deg)';
  const betas = BLOCK_BETAS.map((b) => label(numbers(`β ${b}`), '0.6rem'));
  const legend = label(
    {
      pt: 'cor: Blinn-Phong RGB (0 a 1); em cada bloco N·V na horizontal e o azimute φ de N na vertical; β no canto; a legenda completa está no texto',
      en: "colour: Blinn-Phong RGB (0 to 1); in each block N·V across and N's azimuth φ up; β in the corner; the whole legend is in the text",
    },
    '0.65rem',
  );
  legend.style.whiteSpace = 'normal';
  legend.setAttribute('data-testid', 'gpgpu-legend');
  /** @type {import('../app/scene/viewports.js').Rect} */
  const square = [0, 0, 1, 1];
  // What the labels were last placed for (NaN: not yet).
  const last = new Float64Array(8).fill(NaN);
  /**
   * The square and the labels for `rect` (device pixels), the canvas's CSS scale `sx` and
   * place (ox, oy) and its height `h`. A function of its own: its closures' scope is made only
   * when the layout changes, not every frame.
   * @param {import('../app/scene/viewports.js').Rect} rect @param {number} sx @param {number} ox
   * @param {number} oy @param {number} h
   */
  function layout(rect, sx, ox, oy, h) {
    // Margins in device pixels.
    const m = (/** @type {number} */ css) => css / sx;
    const wide = rect[2] * sx >= CHART.left + CHART.gap + CHART.legend + 80;
    const side = Math.max(
      1,
      Math.floor(
        Math.min(
          rect[3] - m(CHART.top + CHART.bottom),
          rect[2] - m(CHART.left + (wide ? CHART.gap * 2 + CHART.legend : CHART.gap)),
        ),
      ),
    );
    const free = rect[2] - side - m(CHART.left) - (wide ? m(CHART.legend + CHART.gap * 2) : 0);
    square[0] = Math.round(rect[0] + m(CHART.left) + Math.max(0, free / 2));
    square[1] = Math.round(rect[1] + m(CHART.bottom));
    square[2] = side;
    square[3] = side;
    // CSS position of a point given in device pixels (GL's y from the bottom).
    const left = (/** @type {number} */ x) => `${ox + x * sx}px`;
    const top = (/** @type {number} */ y) => `${oy + (h - y) * sx}px`;
    across.style.left = left(square[0]);
    across.style.top = top(square[1] - m(2));
    up.style.left = left(square[0] - m(CHART.left));
    up.style.top = top(square[1]);
    const small = side * sx < CHART.small ? 1 : 0;
    ctx.bindText(across, names.across[small]);
    ctx.bindText(up, names.up[small]);
    const block = side / 4;
    const showBetas = block * sx >= CHART.block;
    betas.forEach((e, b) => {
      e.hidden = !showBetas;
      e.style.left = left(square[0] + (b % 4) * block + m(1));
      e.style.top = top(square[1] + (Math.floor(b / 4) + 1) * block - m(1));
    });
    legend.hidden = !wide;
    legend.style.left = left(square[0] + side + m(CHART.gap));
    legend.style.top = top(square[1] + side);
    legend.style.width = `${CHART.legend}px`;
  }
  return {
    /**
     * The square the grid is drawn in, inside `rect` (device pixels, GL's origin), with the
     * labels placed around it. @param {import('../app/scene/viewports.js').Rect} rect
     */
    place(rect) {
      const canvas = ctx.canvas;
      const sx = canvas.clientWidth / canvas.width || 1;
      const ox = canvas.offsetLeft;
      const oy = canvas.offsetTop;
      const h = canvas.height;
      if (
        last[0] === rect[0] &&
        last[1] === rect[1] &&
        last[2] === rect[2] &&
        last[3] === rect[3] &&
        last[4] === sx &&
        last[5] === ox &&
        last[6] === oy &&
        last[7] === h
      )
        return square;
      last.set([rect[0], rect[1], rect[2], rect[3], sx, ox, oy, h]);
      layout(rect, sx, ox, oy, h);
      return square;
    },
  };
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene } = ctx;
    const { values: params } = ctx.declare(
      [
        {
          key: 'filter',
          type: 'choice',
          value: 'blur',
          options: [
            { value: 'none', label: { pt: 'nenhum', en: 'none' } },
            { value: 'blur', label: { pt: 'desfoque gaussiano', en: 'Gaussian blur' } },
            { value: 'sobel', label: { pt: 'bordas (Sobel)', en: 'edges (Sobel)' } },
          ],
          label: { pt: 'filtro', en: 'filter' },
        },
        {
          key: 'sigma',
          type: 'number',
          value: 3,
          min: 0.5,
          max: 8,
          step: 0.5,
          applies: (v) => v.filter === 'blur',
          label: { pt: 'σ (pixels)', en: 'σ (pixels)' },
        },
        {
          key: 'format',
          type: 'choice',
          value: 'rgba8',
          options: [
            { value: 'rgba8', label: { pt: 'RGBA8', en: 'RGBA8' } },
            { value: 'rgba16f', label: { pt: 'RGBA16F', en: 'RGBA16F' } },
          ],
          label: { pt: 'formato dos alvos', en: 'target format' },
        },
      ],
      { changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const checkTable = el('table', { 'data-testid': 'filter-checks', class: 'numbers' });
    const gpgpuLine = el('p', { 'data-testid': 'gpgpu' });
    ctx.bindLecture(ctx.text, TEXT, {
      checks: checkTable,
      gpgpu: gpgpuLine,
    });

    const lit = createLitScene(ctx);
    const lights = lightRig('studio');
    const surface = material('jade');
    const teapot = createTeapot({ level: 8 });
    const model = teapotModelMatrix(mat4.create());
    const plane = createPlane(1, 1);
    const views = createViews(ctx, 2, 2, [
      { pt: 'cena, desenhada numa textura', en: 'the scene, drawn into a texture' },
      { pt: 'a textura processada', en: 'the processed texture' },
      { pt: 'a textura num plano (2ª cena)', en: 'the texture on a plane (2nd scene)' },
      { pt: 'GPGPU: Blinn-Phong, 65 536 entradas', en: 'GPGPU: Blinn-Phong, 65 536 inputs' },
    ]);

    /** @type {import('../app/scene/viewports.js').Rect} */
    const whole = [0, 0, 1, 1];
    const image = {
      image: /** @type {import('../gl/renderer.js').TextureLike} */ (
        /** @type {unknown} */ ({ texture: null })
      ),
    };
    const weights = new Float32Array(MAX_RADIUS + 1);
    const blurValues = { weights, radius: 0, direction: new Int32Array(2) };
    const pass = (/** @type {string} */ frag, /** @type {Record<string, any>} */ uniforms) =>
      /** @type {import('../app/scene/scene.js').Item} */ ({
        mesh: FULL_SCREEN_QUAD,
        program: scene.programFiles('fullscreen3.vert', frag),
        uniforms,
        state: FULL_SCREEN,
        textures: image,
        viewport: [0, 0, 1, 1],
        label: 'full-screen quad',
      });
    const blurItem = pass('rtt/blur.frag', blurValues);
    const sobelItem = pass('rtt/sobel.frag', {});
    const gpgpuPass = createGpgpuPass(scene, GPGPU_SIZE);
    const show = createShowPass(scene);
    const second = createFrameUniforms(1);
    mat4.lookAt(second.view, [0, 0.3, 2.6], [0, 0, 0], [0, 1, 0]);
    /** The plane's size, the texture's aspect inside PLANE_BOX (set per frame, in place). */
    const planeSize = new Float32Array([1, 1, 1]);
    /** @type {import('../app/scene/scene.js').Item} */
    const planeItem = {
      mesh: plane,
      program: scene.programFiles('rtt/textured.vert', 'rtt/textured.frag'),
      uniforms: {
        modelViewMatrix: second.modelViewMatrix,
        projectionMatrix: second.projectionMatrix,
      },
      state: { cull: false },
      textures: image,
      viewport: [0, 0, 1, 1],
      label: 'plane',
    };

    // What a frame hands on, made once and updated in place (drawing allocates nothing).
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const teapotOptions = { model, doubleSided: true, target: null, label: 'teapot' };
    /** Each format's targets: the scene's (with depth), a pass's (none), made once. */
    /** @type {Record<'rgba8'|'rgba16f', Record<'scene'|'pass', import('../gl/framebuffers.js').TargetOptions>>} */
    const targetOptions = {
      rgba8: { scene: { color: 'rgba8' }, pass: { color: 'rgba8', depth: 'none' } },
      rgba16f: { scene: { color: 'rgba16f' }, pass: { color: 'rgba16f', depth: 'none' } },
    };
    /** The passes' target names by prefix (a name is a key: not made per frame). */
    /** @type {Record<string, [string, string]>} */
    const passNames = {
      view: ['view pass a', 'view pass b'],
      check: ['check pass a', 'check pass b'],
    };
    /** The blur's weights are for this σ (they change only with it). */
    let weightsFor = NaN;

    /** Draw the teapot into `t` (cleared). @param {Target} t */
    function drawScene(t) {
      scene.clear(t, SCENE_BACKGROUND);
      whole[2] = t.width;
      whole[3] = t.height;
      lit.begin(lights, surface);
      teapotOptions.target = t;
      lit.draw(teapot, whole, 'phong', teapotOptions);
    }
    /** Run one full-screen pass from `from` into `to`. */
    function run(
      /** @type {import('../app/scene/scene.js').Item} */ item,
      /** @type {Target} */ from,
      /** @type {Target} */ to,
    ) {
      image.image = from;
      item.target = to;
      item.viewport[2] = to.width;
      item.viewport[3] = to.height;
      scene.draw(item);
    }
    /**
     * The filter applied to `src`: the target holding the result (src itself for none).
     * @param {Target} src @param {string} filter @param {number} sigma @param {string} prefix
     */
    function process(src, filter, sigma, prefix) {
      const opts = targetOptions[/** @type {'rgba8'|'rgba16f'} */ (src.color)].pass;
      if (filter === 'none') return src;
      const names = passNames[prefix];
      const a = scene.target(names[0], src.width, src.height, opts);
      if (filter === 'sobel') {
        run(sobelItem, src, a);
        return a;
      }
      const b = scene.target(names[1], src.width, src.height, opts);
      if (sigma !== weightsFor) {
        const w = gaussianWeights(sigma);
        weights.fill(0);
        weights.set(w);
        blurValues.radius = w.length - 1;
        weightsFor = sigma;
      }
      blurValues.direction[0] = 1;
      blurValues.direction[1] = 0;
      run(blurItem, src, a);
      blurValues.direction[0] = 0;
      blurValues.direction[1] = 1;
      run(blurItem, a, b);
      return b;
    }

    /** @type {{ filter: string, format: string, max: number, bound: number, range: number }[]} */
    let checks = [];
    /** @type {{ max: number, nonFinite: number, at: number }|null} */
    let gpgpu = null;
    function check() {
      checks = [];
      for (const format of /** @type {const} */ (['rgba8', 'rgba16f'])) {
        const store = format === 'rgba8' ? store8 : storeHalf;
        const input = scene.target(`check ${format}`, CHECK_WIDTH, CHECK_HEIGHT, { color: format });
        drawScene(input);
        const src = scene.readUnit(input);
        // The input's contrast: a check on a flat image would prove nothing.
        let lo = Infinity;
        let hi = -Infinity;
        for (let i = 0; i < src.length; i++) {
          if ((i & 3) === 3) continue;
          lo = Math.min(lo, src[i]);
          hi = Math.max(hi, src[i]);
        }
        for (const filter of ['blur', 'sobel']) {
          const out = scene.readUnit(process(input, filter, 3, 'check'));
          const ref =
            filter === 'blur'
              ? gaussianBlur(src, CHECK_WIDTH, CHECK_HEIGHT, 3, store)
              : sobel(src, CHECK_WIDTH, CHECK_HEIGHT, store);
          checks.push({
            filter,
            format,
            max: maxDifference(out, ref),
            bound: BOUNDS[format],
            range: hi - lo,
          });
        }
        scene.dropTarget(`check ${format}`);
        scene.dropTarget('check pass a');
        scene.dropTarget('check pass b');
      }
      // GPGPU: the grid into a float target, read back against the JS model.
      const got = gpgpuPass.run();
      const ref = gpgpuReference(GPGPU_SIZE, GPGPU_SIZE);
      let max = 0;
      let at = 0;
      let nonFinite = 0;
      for (let i = 0; i < ref.length; i++) {
        if (!Number.isFinite(got[i])) nonFinite++;
        const d = Math.abs(got[i] - ref[i]);
        if (d > max) {
          max = d;
          at = i;
        }
      }
      gpgpu = { max, nonFinite, at };
      showChecks();
    }
    function showChecks() {
      tableHead(ctx, checkTable, [
        { pt: 'filtro', en: 'filter' },
        { pt: 'formato', en: 'format' },
        { pt: 'máx |GPU − JS|', en: 'max |GPU − JS|' },
        { pt: 'limite', en: 'bound' },
        { pt: 'dentro', en: 'within' },
      ]);
      for (const c of checks) {
        const tr = el('tr', {}, checkTable);
        ctx.bindText(
          el('td', {}, tr),
          c.filter === 'blur' ? { pt: 'desfoque', en: 'blur' } : { pt: 'Sobel', en: 'Sobel' },
        );
        for (const v of [
          c.format.toUpperCase(),
          c.max.toExponential(2),
          c.bound.toExponential(2),
          c.max <= c.bound ? '✓' : '✗',
        ])
          numberCell(ctx, tr, v);
      }
      if (!gpgpu) return;
      const p = Math.floor(gpgpu.at / 4);
      const block =
        Math.floor((p % GPGPU_SIZE) / (GPGPU_SIZE / 4)) +
        4 * Math.floor(p / GPGPU_SIZE / (GPGPU_SIZE / 4));
      const beta = (2 ** ((10 * block) / 15)).toFixed(0);
      const { max, nonFinite } = gpgpu;
      ctx.bindText(gpgpuLine, {
        pt: numbers(
          `GPGPU: ${GPGPU_SIZE * GPGPU_SIZE} avaliações; máx |GPU − JS| = ${max.toExponential(2)} (no bloco de β = ${beta}: o erro de float32 cresce com β); ${nonFinite} valores não finitos.`,
        ).pt,
        en: `GPGPU: ${GPGPU_SIZE * GPGPU_SIZE} evaluations; max |GPU − JS| = ${max.toExponential(2)} (in the block with β = ${beta}: float32 error grows with β); ${nonFinite} non-finite values.`,
      });
    }

    let checked = false;
    const chart = createChart(ctx);
    return {
      params,
      /** The second scene's plane against the texture it shows, width / height (tests). */
      get plane() {
        return {
          aspect: planeSize[0] / planeSize[1],
          texture: views.rects[0][2] / views.rects[0][3],
        };
      },
      /** The read-back checks (tests read them). */
      get checks() {
        return { filters: checks, gpgpu };
      },
      draw() {
        if (!checked) {
          checked = true;
          check();
        }
        const rects = views.layout();
        scene.clear();
        const r0 = rects[0];
        const format = /** @type {'rgba8'|'rgba16f'} */ (params.format);
        const src = scene.target('scene', r0[2], r0[3], targetOptions[format].scene);
        drawScene(src);
        const out = process(src, params.filter, params.sigma, 'view');
        if (params.filter === 'none') {
          scene.dropTarget('view pass a');
          scene.dropTarget('view pass b');
        } else if (params.filter === 'sobel') scene.dropTarget('view pass b');
        show.draw(src, r0);
        show.draw(out, rects[1]);
        // The second scene: the processed texture on a plane.
        const r2 = rects[2];
        const aspect = r0[2] / r0[3];
        const s = Math.min(PLANE_BOX[0] / aspect, PLANE_BOX[1]);
        planeSize[0] = s * aspect;
        planeSize[1] = s;
        mat4.fromYRotation(second.model, -0.45);
        mat4.scale(second.model, second.model, planeSize);
        updateMatrices(second, r2[2] / r2[3]);
        image.image = out;
        planeItem.viewport = r2;
        scene.draw(planeItem);
        show.draw(gpgpuPass.target(), chart.place(rects[3]));
        views.place();
      },
    };
  },
};
