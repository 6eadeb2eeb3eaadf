/**
 * Flat, Gouraud and Phong side by side (slides "Gouraud e Phong", "Comparação"): one scene, one
 * camera, three shadings, and |Gouraud - Phong| scaled and colour-mapped, which shows where
 * Gouraud loses the highlight at coarse tessellation and high curvature. "Phong costs more" is
 * measured after the first frame is shown: the frame time of each (gl/frameTimer.js: interleaved
 * rounds, each frame forced to finish by a one-pixel read-back, and the GPU's timer query where
 * it exists), median and interquartile range, the cost above the unlit frame never shown below the
 * noise (app/stats.js), and its error against a reference (Phong on a finely tessellated teapot).
 * The table says when the view has changed since it was measured.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { flatShaded } from '../geometry/normals.js';
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { createLitScene } from '../app/litScene.js';
import { BACKGROUND, FULL_SCREEN } from '../app/scene.js';
import { lightRig, material } from '../shading/materials.js';
import { teapotModelMatrix } from './teapot.js';
import { createViews } from '../app/viewports.js';
import { el, tableHead, numberCell } from '../app/dom.js';
import { measureLater } from '../app/measureLater.js';
import { staleMark } from '../app/staleMark.js';
import { numbersIn } from '../app/i18n.js';
import { createCrossover } from './compare-crossover.js';
import { believedTimes, costAbove, formatTime, formatCost } from '../app/stats.js';

const MEASURE_SIZE = 256;
/** The table's names of the three shadings. */
const MODE_NAMES = Object.freeze({
  flat: { pt: 'plana (flat)', en: 'flat' },
  gouraud: { pt: 'Gouraud', en: 'Gouraud' },
  phong: { pt: 'Phong', en: 'Phong' },
});
/** The background in 8-bit levels (what a read-back of an empty pixel gives). */
const BG = BACKGROUND.map((c) => Math.round(c * 255));

/** @type {import('../app/page.js').PageModule} */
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
    /** @type {import('../app/scene.js').Item} */
    const difference = {
      mesh: FULL_SCREEN_QUAD,
      program: frame.programFiles('fullscreen.vert', 'difference.frag'),
      uniforms: diffValues,
      state: FULL_SCREEN,
      textures: diffTextures,
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    const results = el('table', { 'data-testid': 'measurements' }, ctx.text);

    ctx.bindText(el('p', {}, ctx.text), {
      pt: 'Com poucos polígonos e curvatura alta, Gouraud interpola cores e perde ou deforma o brilho especular; Phong interpola normais e avalia o modelo em cada fragmento. A quarta vista é |Gouraud − Phong|. A tabela mede o custo de cada um e o erro contra Phong num bule bem refinado.',
      en: "With few polygons and high curvature, Gouraud interpolates colours and loses or distorts the highlight; Phong interpolates normals and evaluates the model at every fragment. The fourth view is |Gouraud − Phong|. The table measures each one's cost and its error against Phong on a finely tessellated teapot.",
    });

    const build = () => {
      builtLevel = params.level;
      const t = createTeapot({ level: builtLevel });
      meshes = { smooth: t, flat: flatShaded(t) };
      ctx.invalidate();
    };
    build();

    /** @type {import('../app/viewports.js').Rect} */
    const local = [0, 0, 0, 0];
    /** The difference view's targets' options: the scene's defaults, passed, not made per call. */
    /** @type {import('../gl/framebuffers.js').TargetOptions} */
    const viewTarget = {};
    const ensureTargets = (/** @type {number} */ w, /** @type {number} */ h) => {
      targets[0] = frame.target('gouraud', w, h, viewTarget);
      targets[1] = frame.target('phong', w, h, viewTarget);
    };
    // Per-vertex lighting cannot tell the side a fragment shows, so Gouraud draws front faces
    // only; the per-fragment views light both sides (the inside shows through the lid and spout).
    // `sides` overrides that: the timings draw every view single-sided, the same work as Gouraud's.
    /** The draw options, made once and updated per view (nothing is allocated per frame). */
    const opts = {
      model,
      doubleSided: false,
      /** @type {import('../gl/renderer.js').Target|null} */ target: null,
      label: 'teapot',
    };
    const drawView = (
      /** @type {'flat'|'gouraud'|'phong'} */ mode,
      /** @type {import('../app/viewports.js').Rect} */ rect,
      m = meshes,
      sides = mode !== 'gouraud',
      /** @type {import('../gl/renderer.js').Target|null} */ target = null,
    ) => {
      if (!m) return;
      opts.doubleSided = sides;
      opts.target = target;
      opts.label = mode === 'flat' ? 'teapot (face normals)' : 'teapot';
      scene.draw(
        /** @type {import('../gl/buffers.js').Mesh} */ (mode === 'flat' ? m.flat : m.smooth),
        rect,
        mode === 'gouraud' ? 'gouraud' : 'phong',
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
    async function measure() {
      if (!meshes) build();
      const run = ++runs;
      const at = stale.snapshot();
      const level = builtLevel;
      const size = MEASURE_SIZE;
      const target = frame.target('measure', size, size);
      const rect = /** @type {import('../app/viewports.js').Rect} */ ([0, 0, size, size]);
      const one = new Uint8Array(4);
      const onePixel = /** @type {import('../app/viewports.js').Rect} */ ([0, 0, 1, 1]);
      const read = (/** @type {'flat'|'gouraud'|'phong'} */ mode, /** @type {any} */ m) => {
        frame.clear(target);
        scene.begin(params.lights, params.surface);
        drawView(mode, rect, m, mode !== 'gouraud', target);
        const px = new Uint8Array(size * size * 4);
        frame.read(target, rect, px);
        return px;
      };
      const floorOptions = { model, doubleSided: false, target, label: 'teapot' };
      const modes = /** @type {const} */ (['flat', 'gouraud', 'phong']);
      /** @type {Record<string, { mean: number, max: number }>} */
      const errors = {};
      const ref = read('phong', { smooth: createTeapot({ level: 32 }), flat: null });
      for (const mode of modes) {
        const px = read(mode, meshes);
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
      if (run !== runs || ctx.signal.aborted) return lab.measurements;
      frame.dropTarget('measure');
      // The GPU's own time is believed only where it is consistent with the wall clock.
      const { wall, gpu, useGpu, samples: primary, resolution, method } = believedTimes(t);

      tableHead(ctx, results, [
        { pt: 'vista', en: 'view' },
        { pt: 'quadro (leitura)', en: 'frame (read-back)' },
        { pt: 'GPU (timer query)', en: 'GPU (timer query)' },
        { pt: 'acima do sem luz', en: 'above unlit' },
        { pt: 'erro médio', en: 'mean error' },
        { pt: 'erro máximo', en: 'max error' },
      ]);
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
        ctx.bindText(
          el('td', {}, tr),
          mode === 'unlit'
            ? { pt: 'sem luz (piso)', en: 'unlit (floor)' }
            : MODE_NAMES[/** @type {'flat'} */ (mode)],
        );
        numberCell(ctx, tr, formatTime(wall[mode]));
        numberCell(ctx, tr, gpu ? formatTime(gpu[mode], 3) : '—');
        const above = el('td', { 'data-testid': `above-${mode}` }, tr);
        if (mode === 'unlit') above.textContent = '—';
        else ctx.bindText(above, formatCost(cost, useGpu ? 3 : 2));
        numberCell(ctx, tr, mode === 'unlit' ? '—' : out[mode].mean.toFixed(2));
        numberCell(ctx, tr, mode === 'unlit' ? '—' : out[mode].max.toFixed(0));
      }
      const note = el('tr', {}, results);
      const td = el('td', { colspan: '6' }, note);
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
              pt: `${(p.median / g.median).toFixed(1).replace('.', ',')}× o tempo de tonalização`,
              en: `${(p.median / g.median).toFixed(1)}× the shading time`,
            };
      const clocks = gpu
        ? useGpu
          ? {
              pt: `"acima do sem luz" pelo timer query da GPU (coerente com a leitura em todas as vistas; ${t.disjoint} rodada(s) descartada(s))`,
              en: `"above unlit" from the GPU's timer query (consistent with the read-back in every view; ${t.disjoint} round(s) dropped)`,
            }
          : {
              pt: '"acima do sem luz" pela leitura: o timer query da GPU passou do tempo de parede e não é usado',
              en: '"above unlit" from the read-back: the GPU\'s timer query exceeded the wall clock and is not used',
            }
        : {
            pt: '"acima do sem luz" pela leitura (este navegador não tem timer query)',
            en: '"above unlit" from the read-back (this browser has no timer query)',
          };
      const rounds = t.wall.unlit.length;
      ctx.bindText(td, {
        pt: `${size}×${size} px, nível ${level}, ${rounds} rodadas intercaladas, mediana ± meio intervalo interquartil; tempos só com as faces da frente; ${clocks.pt}; erro em níveis de 8 bits contra Phong no nível 32. Phong/Gouraud: ${whole.replace('.', ',')}× o tempo do quadro, ${shading.pt}. Com mais vértices que pixels (nível alto), Gouraud passa a custar mais: ilumina cada vértice, Phong só os pixels visíveis.`,
        en: `${size}×${size} px, level ${level}, ${rounds} interleaved rounds, median ± half the interquartile range; times with front faces only; ${clocks.en}; error in 8-bit levels against Phong at level 32. Phong/Gouraud: ${whole}× the frame time, ${shading.en}. With more vertices than pixels (high levels) Gouraud costs more: it lights every vertex, Phong only the visible pixels.`,
      });
      out.method = method;
      stale.measured(at);
      lab.measurements = out;
      ctx.invalidate();
      return out;
    }
    const later = measureLater(ctx, measure);
    const crossing = createCrossover(ctx, {
      litScene: scene,
      params,
      model,
      currentLevel: () => params.level,
    });
    const lab = /** @type {any} */ (window).__lab;

    const views = createViews(ctx, 2, 2, [
      { pt: 'flat (normais das faces)', en: 'flat (face normals)' },
      { pt: 'Gouraud (por vértice)', en: 'Gouraud (per vertex)' },
      { pt: 'Phong (por fragmento)', en: 'Phong (per fragment)' },
      { pt: '|Gouraud − Phong|', en: '|Gouraud − Phong|' },
    ]);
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
      },
    };
  },
};
