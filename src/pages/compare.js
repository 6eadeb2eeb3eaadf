/**
 * Flat, Gouraud and Phong side by side (slides "Gouraud e Phong", "Comparação"): one scene, one
 * camera, three shadings, and |Gouraud - Phong| scaled and colour-mapped, which shows where
 * Gouraud loses the highlight at coarse tessellation and high curvature. "Phong costs more" is
 * measured: the frame time of each (median of several frames, each forced to completion with a
 * one-pixel read-back, since finish() returns at once on SwiftShader) and its error against a
 * reference (Phong on a finely tessellated teapot).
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
import { el, tableHead } from '../app/dom.js';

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
    let targets = [];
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
    const ensureTargets = (/** @type {number} */ w, /** @type {number} */ h) => {
      targets = [frame.target('gouraud', w, h), frame.target('phong', w, h)];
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

    function measure() {
      if (!meshes) build();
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
      /** The mesh unlit (the floor): what every view costs before shading. */
      const drawFloor = () => {
        if (meshes) scene.drawUnlit(meshes.smooth, rect, floorOptions);
      };
      /**
       * Frame times, in rounds of one frame of each view then the floor (so that drift hits all
       * alike), each forced to completion and drawn single-sided (the views differ only in where
       * they light); the medians, and each view's median time above the floor of its own round.
       */
      const time = () => {
        const modes = /** @type {const} */ (['flat', 'gouraud', 'phong']);
        /** @type {Record<string, number[]>} */
        const t = { flat: [], gouraud: [], phong: [], floor: [] };
        const timed = (/** @type {() => void} */ draw) => {
          const t0 = performance.now();
          frame.clear(target);
          scene.begin(params.lights, params.surface);
          draw();
          frame.read(target, onePixel, one); // forces completion
          return performance.now() - t0;
        };
        for (let r = 0; r < 10; r++) {
          for (const mode of modes)
            t[mode].push(timed(() => drawView(mode, rect, meshes, false, target)));
          t.floor.push(timed(drawFloor));
        }
        const median = (/** @type {number[]} */ x) =>
          [...x.slice(1)].sort((a, b) => a - b)[(x.length - 1) >> 1]; // round 0 warms up
        /** @type {Record<string, { ms: number, shading: number }>} */
        const out = {};
        for (const mode of [...modes, 'floor'])
          out[mode] = {
            ms: median(t[mode]),
            shading: median(t[mode].map((v, i) => v - t.floor[i])),
          };
        return out;
      };
      const t = createTeapot({ level: 32 });
      const ref = read('phong', { smooth: t, flat: null });
      tableHead(ctx, results, [
        { pt: 'vista', en: 'view' },
        { pt: 'tempo (mediana)', en: 'time (median)' },
        { pt: 'acima do sem luz', en: 'above unlit' },
        { pt: 'erro médio', en: 'mean error' },
        { pt: 'erro máximo', en: 'max error' },
      ]);
      /** @type {Record<string, { ms: number, shading: number, mean: number, max: number }>} */
      const out = {};
      const times = time();
      for (const mode of /** @type {const} */ (['flat', 'gouraud', 'phong'])) {
        const { ms, shading } = times[mode];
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
        out[mode] = { ms, shading, mean: n ? sum / n : 0, max };
        const tr = el('tr', { 'data-mode': mode }, results);
        ctx.bindText(el('td', {}, tr), MODE_NAMES[mode]);
        el('td', {}, tr).textContent = `${ms.toFixed(2)} ms`;
        el('td', {}, tr).textContent = `${shading.toFixed(2)} ms`;
        el('td', {}, tr).textContent = out[mode].mean.toFixed(2);
        el('td', {}, tr).textContent = max.toFixed(0);
      }
      const floorRow = el('tr', { 'data-mode': 'unlit' }, results);
      ctx.bindText(el('td', {}, floorRow), { pt: 'sem luz (piso)', en: 'unlit (floor)' });
      el('td', {}, floorRow).textContent = `${times.floor.ms.toFixed(2)} ms`;
      for (let i = 0; i < 3; i++) el('td', {}, floorRow).textContent = '—';
      out.unlit = { ms: times.floor.ms, shading: 0, mean: NaN, max: NaN };
      frame.dropTarget('measure');
      const note = el('tr', {}, results);
      const td = el('td', { colspan: '5' }, note);
      const whole = (out.phong.ms / out.gouraud.ms).toFixed(2);
      // performance.now() is coarse (0.1 ms in most browsers): a shading time below a few of its
      // steps is not a ratio worth printing.
      const resolvable = out.gouraud.shading >= 0.3 && out.phong.shading >= 0.3;
      const ratio = (out.phong.shading / out.gouraud.shading).toFixed(1);
      const shading = resolvable
        ? { pt: `${ratio}× o tempo de tonalização`, en: `${ratio}× the shading time` }
        : {
            pt: 'tempos de tonalização abaixo do que o relógio resolve',
            en: 'shading times below what the clock resolves',
          };
      ctx.bindText(td, {
        pt: `${size}×${size} px, nível ${builtLevel}, tempos só com as faces da frente; erro em níveis de 8 bits contra Phong no nível 32. Phong/Gouraud: ${whole}× o tempo do quadro, ${shading.pt} (acima do quadro sem luz). Com mais vértices que pixels (nível alto), Gouraud passa a custar mais: ilumina cada vértice, Phong só os pixels visíveis.`,
        en: `${size}×${size} px, level ${builtLevel}, times with front faces only; error in 8-bit levels against Phong at level 32. Phong/Gouraud: ${whole}× the frame time, ${shading.en} (above the unlit frame). With more vertices than pixels (high levels) Gouraud costs more: it lights every vertex, Phong only the visible pixels.`,
      });
      lab.measurements = out;
      ctx.invalidate();
      return out;
    }
    const lab = /** @type {any} */ (window).__lab;

    const views = createViews(ctx, 2, 2, [
      { pt: 'flat (normais das faces)', en: 'flat (face normals)' },
      { pt: 'Gouraud (por vértice)', en: 'Gouraud (per vertex)' },
      { pt: 'Phong (por fragmento)', en: 'Phong (per fragment)' },
      { pt: '|Gouraud − Phong|', en: '|Gouraud − Phong|' },
    ]);
    if (!ctx.capture) setTimeout(measure, 0);
    return {
      params,
      measure,
      draw() {
        frame.clear();
        const vps = views.layout();
        scene.begin(params.lights, params.surface);
        drawView('flat', vps[0]);
        drawView('gouraud', vps[1]);
        drawView('phong', vps[2]);
        // The difference view: Gouraud and Phong again, into textures of the view's size.
        const [, , w, h] = vps[3];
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
