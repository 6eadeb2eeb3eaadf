/**
 * Texture mapping (slides "Três tipos de mapeamento", "Mapeamento de textura"): uv-mapped
 * textures on a sphere, an ellipsoid, the teapot (its patch parameters) and a cube, lit per
 * fragment (the feature table's USE_MAP); and on a fixed oblique ground plane, the filter and the
 * wrapping chosen live, a mip-level overlay, and each filter's error against a 16 × 16
 * supersampled reference (PSNR, SSIM by ssim.js) and its frame time (gl/frameTimer.js: the
 * filters in interleaved rounds of read-back-forced frames, median and interquartile range).
 */
import { mat4 } from 'gl-matrix';
import { ssim } from 'ssim.js';
import { createSphere } from '../geometry/sphere.js';
import { createCube } from '../geometry/cube.js';
import { createPlane } from '../geometry/quad.js';
import { createTeapot } from '../geometry/teapot.js';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid } from '../geometry/surfaces.js';
import { createLitScene } from '../app/scene/litScene.js';
import { createViews } from '../app/scene/viewports.js';
import { createFrameUniforms, updateMatrices } from '../shading/frame.js';
import { lightRig } from '../shading/materials.js';
import { checker, uvGridNumbers, noiseTexture, orangePeel } from '../shading/patterns.js';
import { byteError } from '../shading/imageFilters.js';
import { textureBitmap } from '../app/measure/imageCodec.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { measureLater } from '../app/measure/measureLater.js';
import { summarize } from '../app/measure/stats.js';
import { teapotModelMatrix } from './teapot.js';
// The page's text: Markdown a language, beside this file (texture-mapping/text.pt.md, text.en.md).
import TEXT from './texture-mapping/text.md';

/** The filters, in the order the table lists them. */
const FILTERS = /** @type {const} */ ([
  'nearest',
  'bilinear',
  'trilinear',
  'aniso2',
  'aniso4',
  'aniso8',
  'aniso16',
]);
/** The measurement's fixed size and its frames per filter (the table's heading in the text says it). */
const MEASURE_SIZE = 256;
/** Interleaved timing rounds (gl/frameTimer.js): every filter once a round. */
const TIMED_ROUNDS = 9;
const TEXTURE_SIZE = 256;
/** A white material: the texture gives the colour. @type {import('../shading/blinnPhong.js').Material} */
const WHITE = {
  ambient: [0.35, 0.35, 0.35, 1],
  diffuse: [0.85, 0.85, 0.85, 1],
  specular: [0.35, 0.35, 0.35, 1],
  shininess: 40,
};

/**
 * An RGBA8 square texture's bytes, with its mip chain (down to 1 × 1) or without.
 * @param {number} size @param {boolean} mips
 */
function textureBytes(size, mips) {
  let bytes = 0;
  for (let s = size; s >= 1; s >>= 1) {
    bytes += s * s * 4;
    if (!mips) break;
  }
  return bytes;
}

const FILTER_LABELS = {
  nearest: { pt: 'mais próximo', en: 'nearest' },
  bilinear: { pt: 'bilinear (sem mipmaps)', en: 'bilinear (no mipmaps)' },
  trilinear: { pt: 'trilinear (mipmaps)', en: 'trilinear (mipmaps)' },
  aniso2: { pt: 'anisotrópico 2×', en: 'anisotropic 2×' },
  aniso4: { pt: 'anisotrópico 4×', en: 'anisotropic 4×' },
  aniso8: { pt: 'anisotrópico 8×', en: 'anisotropic 8×' },
  aniso16: { pt: 'anisotrópico 16×', en: 'anisotropic 16×' },
};

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene } = ctx;
    const { values: params } = ctx.declare(
      [
        {
          key: 'object',
          type: 'choice',
          value: 'sphere',
          options: [
            { value: 'sphere', label: { pt: 'esfera', en: 'sphere' } },
            { value: 'ellipsoid', label: { pt: 'elipsoide', en: 'ellipsoid' } },
            { value: 'teapot', label: { pt: 'bule', en: 'teapot' } },
            { value: 'cube', label: { pt: 'cubo', en: 'cube' } },
          ],
          label: { pt: 'objeto', en: 'object' },
        },
        {
          key: 'texture',
          type: 'choice',
          value: 'grid',
          options: [
            { value: 'grid', label: { pt: 'grade uv numerada', en: 'numbered uv grid' } },
            { value: 'checker', label: { pt: 'xadrez', en: 'checkerboard' } },
            { value: 'noise', label: { pt: 'ruído', en: 'noise' } },
            { value: 'orange', label: { pt: 'casca de laranja', en: 'orange peel' } },
            { value: 'file', label: { pt: 'arquivo uv-grid.png', en: 'file uv-grid.png' } },
          ],
          label: { pt: 'textura', en: 'texture' },
        },
        {
          key: 'filter',
          type: 'choice',
          value: 'trilinear',
          options: FILTERS.map((f) => ({ value: f, label: FILTER_LABELS[f] })),
          label: { pt: 'filtro (plano)', en: 'filter (plane)' },
        },
        {
          key: 'wrap',
          type: 'choice',
          value: 'repeat',
          options: [
            { value: 'repeat', label: { pt: 'repetir', en: 'repeat' } },
            { value: 'mirror', label: { pt: 'espelhado', en: 'mirrored' } },
            { value: 'clamp', label: { pt: 'preso à borda', en: 'clamp to edge' } },
          ],
          label: { pt: 'envoltório (plano)', en: 'wrapping (plane)' },
        },
        {
          key: 'overlay',
          type: 'boolean',
          value: false,
          label: { pt: 'níveis de mipmap', en: 'mip levels' },
        },
        {
          key: 'measure',
          type: 'action',
          url: false,
          run: () => void later.run(),
          label: { pt: 'medir os filtros', en: 'measure the filters' },
        },
      ],
      { changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const table = el('table', { 'data-testid': 'filters', class: 'numbers' }, ctx.text);
    ctx.bindLecture(ctx.text, TEXT, { filters: table });

    const views = createViews(ctx, 2, 1, [
      { pt: 'objeto com textura', en: 'textured object' },
      { pt: 'plano oblíquo', en: 'oblique plane' },
    ]);
    const lit = createLitScene(ctx);
    const lights = lightRig('studio');

    // The objects, made when first chosen (uvs: the sphere's and ellipsoid's (u, v), the
    // teapot's patch parameters, each cube face the whole texture).
    /** @type {Record<string, { mesh: import('../gl/buffers.js').Mesh, model: mat4, repeat: number }>} */
    const objects = {};
    const objectOf = (/** @type {string} */ name) => {
      if (!objects[name]) {
        const model = mat4.create();
        let mesh;
        let repeat = 1;
        if (name === 'sphere' || name === 'ellipsoid') {
          mesh =
            name === 'sphere'
              ? createSphere({ radius: 1, segments: 48, rings: 24 })
              : tessellate(ellipsoid(1.3, 0.8, 0.8), { nu: 64, nv: 32 });
          mat4.fromXRotation(model, -Math.PI / 2); // poles up
        } else if (name === 'teapot') {
          mesh = createTeapot({ level: 10 });
          teapotModelMatrix(model);
          repeat = 2;
        } else {
          mesh = createCube(1.6);
          mat4.fromYRotation(model, 0.5);
        }
        objects[name] = { mesh, model, repeat };
      }
      return objects[name];
    };

    // Textures made by code, on first use; the file loads once (a message if it cannot).
    /** @type {Record<string, ReturnType<typeof scene.texture>>} */
    const textures = {};
    const make = {
      grid: () => uvGridNumbers(TEXTURE_SIZE),
      checker: () => checker(TEXTURE_SIZE, 8),
      noise: () => noiseTexture(TEXTURE_SIZE),
      orange: () => orangePeel(TEXTURE_SIZE),
      file: () => uvGridNumbers(TEXTURE_SIZE), // stands in until the file arrives
    };
    const textureOf = (/** @type {keyof typeof make} */ name) => {
      if (!textures[name]) {
        textures[name] = scene.texture(
          { width: TEXTURE_SIZE, height: TEXTURE_SIZE, data: make[name]() },
          name,
        );
        if (name === 'file') loadFile(textures[name]);
      }
      return textures[name];
    };
    async function loadFile(/** @type {ReturnType<typeof scene.texture>} */ tex) {
      try {
        const res = await fetch('textures/uv-grid.png');
        if (!res.ok) throw new Error(`HTTP ${res.status}`);
        const bitmap = await textureBitmap(await res.blob());
        if (ctx.signal.aborted) return;
        scene.setTextureImage(tex, bitmap);
        bitmap.close();
        ctx.invalidate();
      } catch (e) {
        ctx.status(
          {
            pt: `Não foi possível carregar textures/uv-grid.png (${/** @type {Error} */ (e).message}): a grade feita por código fica no lugar.`,
            en: `Could not load textures/uv-grid.png (${/** @type {Error} */ (e).message}): the grid made by code stands in.`,
          },
          'warn',
        );
      }
    }

    // The oblique plane: a 24 × 90 ground (inside the far plane), the checkerboard texture
    // repeated once a unit (8 squares), seen from just above it towards the horizon (a fixed
    // camera, so the measurement does not follow the orbit).
    const planeTexture = scene.texture(
      { width: TEXTURE_SIZE, height: TEXTURE_SIZE, data: checker(TEXTURE_SIZE, 8) },
      'plane checkerboard',
    );
    const plane = createPlane(24, 90);
    const pu = createFrameUniforms(1);
    mat4.lookAt(pu.view, [0, 1, 3], [0, 0, -2], [0, 1, 0]);
    mat4.fromXRotation(pu.model, -Math.PI / 2);
    mat4.translate(pu.model, pu.model, [0, 43, 0]); // world z from 2 to −88
    const planeValues = {
      modelViewMatrix: pu.modelViewMatrix,
      projectionMatrix: pu.projectionMatrix,
      mapRepeat: new Float32Array([24, 90]),
    };
    const planeProgram = (/** @type {Record<string, boolean>} */ defines) =>
      scene.programFiles('mapping/plane.vert', 'mapping/plane.frag', defines);
    /** @type {import('../app/scene/scene.js').Item} */
    const planeItem = {
      mesh: plane,
      program: planeProgram({}),
      uniforms: planeValues,
      state: { cull: false },
      textures: { map: planeTexture },
      viewport: [0, 0, 1, 1],
      label: 'plane',
    };
    /** The sampling the plane texture has (null: not set yet). */
    /** @type {string|null} */
    let sampledFilter = null;
    /** @type {string|null} */
    let sampledWrap = null;
    /** Set the plane texture's sampling (only when it changes: it is a GL call). */
    function sample(
      /** @type {import('../gl/textures.js').Filter} */ filter,
      /** @type {any} */ wrap,
    ) {
      if (filter === sampledFilter && wrap === sampledWrap) return true;
      try {
        scene.setSampling(planeTexture, { filter, wrap });
        sampledFilter = filter;
        sampledWrap = wrap;
        return true;
      } catch (e) {
        ctx.status(String(/** @type {Error} */ (e).message), 'warn');
        return false;
      }
    }

    /** @type {{ filter: string, rmse: number, psnr: number, ssim: number, ms: number, iqr: number }[]} */
    let results = [];
    /** @type {Promise<typeof results>|null} */
    let running = null;
    /** performance.now()'s step in the last measurement (ms). */
    let clockStep = 0.1;
    /** A second press while a measurement runs waits for that one (they share the target). */
    function measure() {
      running ??= measureOnce().finally(() => {
        running = null;
      });
      return running;
    }
    async function measureOnce() {
      const t = scene.target('filter measure', MEASURE_SIZE, MEASURE_SIZE, { depth: 'none' });
      const rect = /** @type {[number, number, number, number]} */ ([
        0,
        0,
        MEASURE_SIZE,
        MEASURE_SIZE,
      ]);
      // The measurement's own item: the page's draws may run while the timer's queries are read.
      /** @type {import('../app/scene/scene.js').Item} */
      const item = { ...planeItem, target: t, viewport: rect, program: planeProgram({}) };
      const draw = () => {
        updateMatrices(pu, 1);
        scene.clear(t);
        scene.draw(item);
      };
      // The reference: level 0, bilinear, 16 × 16 samples over each pixel's footprint.
      // The reference (256 samples a pixel: the long frame) is read once the GPU has drawn it
      // (scene.gpuIdle), and each filter's error is a task of its own: the page answers a click
      // meanwhile (no task of 200 ms).
      const gone = () => ctx.signal.aborted || scene.lost;
      sample('trilinear', 'repeat');
      item.program = planeProgram({ REFERENCE: true });
      draw();
      await scene.gpuIdle();
      if (gone()) return results;
      const ref = new Uint8Array(MEASURE_SIZE * MEASURE_SIZE * 4);
      scene.read(t, rect, ref);
      item.program = planeProgram({});
      const img = (/** @type {Uint8Array} */ d) => ({
        data: new Uint8ClampedArray(d.buffer, d.byteOffset, d.byteLength),
        width: MEASURE_SIZE,
        height: MEASURE_SIZE,
      });
      const one = new Uint8Array(4);
      /** @type {[number, number, number, number]} */
      const pixel = [0, 0, 1, 1];
      /** @type {{ filter: string, rmse: number, psnr: number, ssim: number }[]} */
      const errors = [];
      const maxAniso = scene.maxAnisotropy;
      for (const f of FILTERS) {
        if (f.startsWith('aniso') && Number(f.slice(5)) > maxAniso) continue;
        if (!sample(f, 'repeat')) continue;
        // A filter's frame is small (one plane, 256 × 256): read at once, after the page's turn
        // (a fence's answer can take longer than the frame).
        await new Promise((resolve) => setTimeout(resolve, 0));
        if (gone()) return results;
        sample(f, 'repeat');
        draw();
        const got = new Uint8Array(MEASURE_SIZE * MEASURE_SIZE * 4);
        scene.read(t, rect, got);
        const e = byteError(ref, got);
        errors.push({
          filter: f,
          rmse: e.rmse,
          psnr: e.psnr,
          ssim: ssim(img(ref), img(got)).mssim,
        });
      }
      // Frame time: the one harness (gl/frameTimer.js), every filter once a round, interleaved;
      // each frame sets its filter (the page's sampling is restored by its next draw).
      const timed = await scene.frameTimer().time(
        errors.map(({ filter }) => ({
          name: filter,
          draw: () => {
            sample(/** @type {import('../gl/textures.js').Filter} */ (filter), 'repeat');
            draw();
          },
          finish: () => scene.read(t, pixel, one),
        })),
        { rounds: TIMED_ROUNDS },
      );
      if (gone()) return results;
      scene.dropTarget('filter measure');
      clockStep = Number(timed.resolution.toPrecision(1));
      results = errors.map((e) => {
        const s = summarize(timed.wall[e.filter]);
        return { ...e, ms: s.median, iqr: s.iqr };
      });
      showTable();
      ctx.invalidate();
      return results;
    }
    function showTable() {
      tableHead(ctx, table, [
        { pt: 'filtro', en: 'filter' },
        { pt: 'PSNR', en: 'PSNR' },
        { pt: 'SSIM', en: 'SSIM' },
        // The clock's step beside the times: a browser without cross-origin isolation gives
        // performance.now() in steps of 0.1 ms, so times come in those steps and a spread
        // under one step reads ± 0.00 (helper-22 took them for made up).
        {
          pt: numbers(`ms por quadro (mediana ± ½ IQR; relógio em passos de ${clockStep} ms)`).pt,
          en: `ms a frame (median ± ½ IQR; clock in steps of ${clockStep} ms)`,
        },
      ]);
      for (const r of results) {
        const tr = el('tr', {}, table);
        ctx.bindText(
          el('td', {}, tr),
          FILTER_LABELS[/** @type {keyof typeof FILTER_LABELS} */ (r.filter)],
        );
        for (const v of [
          `${r.psnr.toFixed(1)} dB`,
          r.ssim.toFixed(3),
          `${r.ms.toFixed(2)} ± ${(r.iqr / 2).toFixed(2)}`,
        ])
          numberCell(ctx, tr, v);
      }
    }

    const later = measureLater(ctx, measure, undefined, [table]);
    // What a frame hands on, made once and updated in place (drawing allocates nothing).
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const objectOptions = {
      model: undefined,
      doubleSided: false,
      map: undefined,
      mapRepeat: 1,
      label: '',
    };
    /** The plane's programs: plain (made above), and with the mip overlay (made when first shown). */
    const plainPlane = planeItem.program;
    /** @type {import('../gl/program.js').ProgramInfo|null} */
    let overlayPlane = null;
    return {
      params,
      /** The filters' measurements (tests read them). */
      get filters() {
        return results;
      },
      /** Measure now (the panel's button does the same). */
      measureFilters() {
        return measure();
      },
      /**
       * The texture filter as a knob (the lab's table, `npm run lab`): each filter's frame time,
       * the plane texture's bytes on the GPU (its mip chain where the filter reads one) and its
       * RMSE in 8-bit levels against the supersampled reference.
       * @returns {Promise<import('./lab-knobs.js').KnobRow[]>}
       */
      async knobRows() {
        const rows = await measure();
        return rows.map((r) => ({
          setting: r.filter,
          label: FILTER_LABELS[/** @type {keyof typeof FILTER_LABELS} */ (r.filter)],
          ms: r.ms,
          iqr: r.iqr,
          bytes: textureBytes(TEXTURE_SIZE, r.filter !== 'nearest' && r.filter !== 'bilinear'),
          error: r.rmse,
        }));
      },
      draw() {
        // After the first frame is shown (a capture measures only when asked).
        later.schedule();
        const rects = views.layout();
        scene.clear();
        const o = objectOf(params.object);
        lit.begin(lights, WHITE);
        objectOptions.model = o.model;
        objectOptions.doubleSided = params.object === 'teapot';
        objectOptions.map = textureOf(params.texture);
        objectOptions.mapRepeat = o.repeat;
        objectOptions.label = params.object;
        lit.draw(o.mesh, rects[0], 'phong', objectOptions);
        const r = rects[1];
        updateMatrices(pu, r[2] / r[3]);
        sample(params.filter, params.wrap);
        planeItem.program = params.overlay
          ? (overlayPlane ??= planeProgram({ MIP_OVERLAY: true }))
          : plainPlane;
        planeItem.viewport = r;
        scene.draw(planeItem);
        views.place();
      },
    };
  },
};
