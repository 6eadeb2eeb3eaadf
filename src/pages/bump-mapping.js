/**
 * Bump and displacement mapping (slide "Mapeamento de rugosidade"): a height field (the dimples
 * of shading/dimples.js, baked into a float texture over (u, v)) on the unit sphere, three ways
 * side by side: (1) bump mapping in the tangent frame of the analytic dP/du, dP/dv (the
 * tessellator's tangents), (2) bump mapping from screen-space derivatives with no stored
 * tangents (Mikkelsen 2010), and displacement mapping in the vertex shader, whose silhouette
 * changes, and (3) a tangent-space normal map decoded with MikkTSpace tangents (the mikktspace
 * package, WebAssembly: geometry/mikk.js). Each bump way is measured by read-back against the analytic perturbed normal (angular
 * error, RMS and maximum, the poles apart), with the finite-difference step stated and its
 * effect shown. Where each maximum lies is measured too (the angle between the view ray and the
 * sphere's normal at that pixel): way (2)'s is on the silhouette, where one pixel spans more of
 * the surface than a dimple and the differences between neighbouring pixels are not the slope.
 */
import { mat4, vec3, vec4 } from 'gl-matrix';
import { createViews } from '../app/scene/viewports.js';
import { bakeDimples, bakeNormalMap } from '../shading/dimples.js';
import { mikkTangents } from '../geometry/mikk.js';
import { NO_CULL } from '../gl/renderer.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { measureLater } from '../app/measure/measureLater.js';
import { summarize } from '../app/measure/stats.js';
import { numbers, numbersIn } from '../app/ui/i18n.js';
import { staleMark } from '../app/panel/staleMark.js';
import { createBumpSphere, unitSphere } from '../app/scene/bumpSphere.js';
// The page's text: Markdown a language, beside this file (bump-mapping/text.pt.md, text.en.md).
import TEXT from './bump-mapping/text.md';

/** The height texture's size (texels over u and v). */
const HEIGHT_SIZE = [1024, 512];
/** The measurement's fixed size and the polar caps reported apart (within 20° of a pole). */
const MEASURE_SIZE = 256;
const POLE = Math.sin((20 * Math.PI) / 180);
/** "Facing the camera": the view ray within this angle of the sphere's normal (its cosine). */
const FACING_DEGREES = 60;
const FACING = Math.cos((FACING_DEGREES * Math.PI) / 180);
/** The measurement's camera (a fixed view that sees the north pole). */
const MEASURE_EYE = Object.freeze([0, 1.7, 2.6]);
/** The finite-difference steps (texels) the bump step knob is measured at. */
const KNOB_STEPS = Object.freeze([0.25, 0.5, 1, 2, 4, 8]);
const WAYS = /** @type {const} */ (['tangent', 'screen', 'normalmap', 'displace']);
/** The timed frames' camera (made once: a timed frame allocates nothing). */
const TIMED_EYE = Object.freeze([0, 1.7, 2.6]);
const ORIGIN = Object.freeze([0, 0, 0]);
const UP = Object.freeze([0, 1, 0]);
/** The normal map's size (baked again when the height changes). */
const NORMAL_MAP_SIZE = [512, 256];

const WAY_NAMES = {
  tangent: { pt: '(1) referencial tangente', en: '(1) tangent frame' },
  screen: { pt: '(2) derivadas em tela', en: '(2) screen-space derivatives' },
  normalmap: { pt: '(3) mapa de normais, MikkTSpace', en: '(3) normal map, MikkTSpace' },
};

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const { scene } = ctx;
    const { values: params } = ctx.declare(
      [
        {
          key: 'amplitude',
          type: 'number',
          value: 0.02,
          min: 0,
          max: 0.2,
          step: 0.005,
          label: { pt: 'altura', en: 'height' },
        },
        {
          key: 'fdStep',
          type: 'number',
          value: 1,
          min: 0.25,
          max: 8,
          step: 0.25,
          label: { pt: 'passo das diferenças (texels)', en: 'difference step (texels)' },
        },
        {
          key: 'divisions',
          type: 'number',
          value: 128,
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
          run: () => measure(),
          label: { pt: 'medir o erro', en: 'measure the error' },
        },
      ],
      { rebuild: () => build(), changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const title = el('h3');
    // The table with its stale note after it, in one box: the text's language switch moves the box.
    const tableBox = el('div');
    const table = el('table', { 'data-testid': 'bump-errors', class: 'numbers' }, tableBox);
    const worstLine = el('p', { 'data-testid': 'bump-worst' });
    const stale = staleMark(ctx, table, params, ['amplitude', 'fdStep', 'divisions'], (m) =>
      numbersIn({
        pt: `A tabela foi medida com altura ${m[0]}, passo ${m[1]} texel e ${m[2]} divisões; os ajustes mudaram desde então: "medir o erro" mede de novo.`,
        en: `The table was measured at height ${m[0]}, step ${m[1]} texel and ${m[2]} divisions; the settings have changed since: "measure the error" measures again.`,
      }),
    );
    ctx.bindLecture(ctx.text, TEXT, {
      title: title,
      errors: tableBox,
      worst: worstLine,
    });

    const views = createViews(ctx, 2, 2, [
      { pt: '(1) referencial tangente', en: '(1) tangent frame' },
      { pt: '(2) derivadas em tela', en: '(2) screen-space derivatives' },
      { pt: '(3) mapa de normais, MikkTSpace', en: '(3) normal map, MikkTSpace' },
      { pt: 'deslocamento (vértices)', en: 'displacement (vertices)' },
    ]);
    const [hw, hh] = HEIGHT_SIZE;
    const height = scene.floatTexture(
      { width: hw, height: hh, data: bakeDimples(hw, hh) },
      'height field',
    );

    /** @type {import('../gl/buffers.js').Mesh} */
    let mesh = { positions: new Float32Array(0) };
    /** The same sphere unwelded, with MikkTSpace tangents (when the WebAssembly has loaded). */
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let mikkMesh = null;
    /** @type {((p: Float32Array, n: Float32Array, t: Float32Array) => Float32Array)|null} */
    let generate = null;
    function build() {
      const n = params.divisions;
      mesh = unitSphere(n);
      buildMikk();
    }
    function buildMikk() {
      mikkMesh = generate ? mikkTangents(/** @type {any} */ (mesh), generate) : null;
      ctx.invalidate();
    }
    build();
    // The tangent-space normal map, baked for the current height.
    const [nw, nh] = NORMAL_MAP_SIZE;
    let normalMap = scene.floatTexture(
      { width: nw, height: nh, data: bakeNormalMap(nw, nh, params.amplitude) },
      'normal map',
    );
    let bakedFor = params.amplitude;
    const normalTextures = { height, normalMap };
    /** Bake the normal map again if the height changed. */
    function normalMapFor(/** @type {number} */ a) {
      if (a === bakedFor) return;
      scene.release(normalMap);
      normalMap = scene.floatTexture(
        { width: nw, height: nh, data: bakeNormalMap(nw, nh, a) },
        'normal map',
      );
      normalTextures.normalMap = normalMap;
      bakedFor = a;
    }
    const mikkLoaded = import('mikktspace')
      .then(async (m) => {
        generate = m.generateTangents;
        // The tangents (~100 ms of WebAssembly) in a task of their own, not the one that
        // instantiated the module: the sphere is the one already built.
        await new Promise((resolve) => setTimeout(resolve, 0));
        if (!ctx.signal.aborted) buildMikk();
      })
      .catch((e) =>
        ctx.status(
          {
            pt: `MikkTSpace não carregou (${e.message}): a vista (3) fica vazia.`,
            en: `MikkTSpace did not load (${e.message}): view (3) stays empty.`,
          },
          'warn',
        ),
      );

    const sphere = createBumpSphere({ heightSize: HEIGHT_SIZE, albedo: [0.95, 0.55, 0.12] });
    const { values, view } = sphere;
    /** The sphere's features, set in place per draw (the scene finds the program by value). */
    /** @type {import('../shading/features.js').Features} */
    const bump = { shading: 'bump' };
    const features = (/** @type {string} */ way, /** @type {boolean} */ normalOut) => {
      bump.normalOut = normalOut;
      bump.tangentFrame = way === 'tangent';
      bump.screenSpace = way === 'screen';
      bump.displace = way === 'displace';
      bump.bumpReference = way === 'reference';
      bump.normalMap = way === 'normalmap';
      return bump;
    };
    /** @type {import('../app/scene/scene.js').Item} */
    const item = {
      mesh,
      features: bump,
      uniforms: values,
      state: NO_CULL,
      textures: { height },
      viewport: [0, 0, 1, 1],
      label: 'sphere',
    };
    const heightTextures = { height };
    /** The mesh and textures a way draws with. @param {string} way */
    const prepare = (way) => {
      const mikk = way === 'normalmap';
      item.mesh = mikk && mikkMesh ? mikkMesh : mesh;
      item.label = mikk ? 'sphere (MikkTSpace)' : 'sphere';
      item.textures = mikk ? normalTextures : heightTextures;
    };
    const setCamera = (/** @type {number} */ aspect) => sphere.setCamera(aspect);

    /**
     * @typedef {{ way: string, step: number, rms: number, max: number, polesRms: number,
     *   pixels: number, polePixels: number, maxView: number, maxFacing: number }} WayError
     * maxView: the angle (°) between the view ray and the sphere's normal at the pixel of the
     * maximum (90 on the silhouette); maxFacing: the maximum over the pixels facing the camera
     * (view ray within FACING_DEGREES of the normal).
     */
    /** @type {WayError[]} */
    let results = [];
    const inverse = mat4.create();
    const clip = vec4.create();
    const ray = vec3.create();
    /**
     * Each pixel's cosine between the view ray and the unit sphere's normal where the ray meets
     * it (the sphere the mesh approximates; 0 where it misses), for the measurement's camera.
     * Made once (the camera and the size are fixed). @type {Float32Array|null}
     */
    let facing = null;
    function facingOf() {
      if (facing) return facing;
      const out = new Float32Array(MEASURE_SIZE * MEASURE_SIZE);
      mat4.multiply(inverse, values.projectionMatrix, view);
      mat4.invert(inverse, inverse);
      const [ex, ey, ez] = MEASURE_EYE;
      for (let y = 0; y < MEASURE_SIZE; y++)
        for (let x = 0; x < MEASURE_SIZE; x++) {
          vec4.set(
            clip,
            ((x + 0.5) / MEASURE_SIZE) * 2 - 1,
            ((y + 0.5) / MEASURE_SIZE) * 2 - 1,
            1,
            1,
          );
          vec4.transformMat4(clip, clip, inverse);
          vec3.set(ray, clip[0] / clip[3] - ex, clip[1] / clip[3] - ey, clip[2] / clip[3] - ez);
          vec3.normalize(ray, ray);
          // |e + t d| = 1: t² + 2 (e·d) t + |e|² − 1 = 0, the nearer root.
          const b = ex * ray[0] + ey * ray[1] + ez * ray[2];
          const disc = b * b - (ex * ex + ey * ey + ez * ez - 1);
          if (disc < 0) continue;
          const t = -b - Math.sqrt(disc);
          const nx = ex + t * ray[0];
          const ny = ey + t * ray[1];
          const nz = ez + t * ray[2];
          out[y * MEASURE_SIZE + x] = -(nx * ray[0] + ny * ray[1] + nz * ray[2]);
        }
      facing = out;
      return out;
    }
    /**
     * Each way's angular error against the analytic perturbed normal at each finite-difference
     * step (texels), read back from a float target: RMS and maximum away from the poles, the
     * polar caps apart. A fixed camera that sees the north pole: it does not follow the orbit.
     * Each picture is read once the GPU has drawn it (scene.gpuIdle), a task apart from the
     * next: the page answers meanwhile, and its own frames may draw in between (so each render
     * sets the camera, the target and the values it needs). Resolves with [] when the page went.
     * @param {readonly number[]} steps @param {readonly string[]} ways
     * @returns {Promise<WayError[]>}
     */
    async function angularErrors(steps, ways) {
      const t = scene.target('normals', MEASURE_SIZE, MEASURE_SIZE, { color: 'rgba32f' });
      const rect = /** @type {[number, number, number, number]} */ ([
        0,
        0,
        MEASURE_SIZE,
        MEASURE_SIZE,
      ]);
      const gone = () => ctx.signal.aborted || scene.lost;
      mat4.lookAt(view, MEASURE_EYE, ORIGIN, UP);
      setCamera(1);
      const cosView = facingOf();
      const render = async (/** @type {string} */ way, /** @type {number} */ step) => {
        mat4.lookAt(view, MEASURE_EYE, ORIGIN, UP);
        setCamera(1);
        values.amplitude = params.amplitude;
        values.fdStep = step;
        normalMapFor(params.amplitude);
        item.target = t;
        item.viewport = rect;
        scene.clear(t, [0, 0, 0, 0]);
        item.features = features(way, true);
        prepare(way);
        scene.draw(item);
        item.target = null;
        values.fdStep = params.fdStep;
        await scene.gpuIdle();
        return gone()
          ? null
          : scene.read(t, rect, new Float32Array(MEASURE_SIZE * MEASURE_SIZE * 4));
      };
      const ref = await render('reference', params.fdStep);
      if (!ref) return [];
      /** @type {WayError[]} */
      const out = [];
      for (const step of steps) {
        for (const way of ways) {
          if (way === 'normalmap' && !mikkMesh) continue;
          const got = await render(way, step);
          if (!got) return [];
          let sum = 0;
          let n = 0;
          let max = 0;
          let maxCos = 1;
          let maxFacing = 0;
          let poleSum = 0;
          let poles = 0;
          for (let i = 0; i < ref.length; i += 4) {
            if (ref[i] === 0 && ref[i + 1] === 0 && ref[i + 2] === 0) continue; // background
            const d = Math.min(
              1,
              Math.max(-1, ref[i] * got[i] + ref[i + 1] * got[i + 1] + ref[i + 2] * got[i + 2]),
            );
            const a = (Math.acos(d) * 180) / Math.PI;
            if (Math.sin(Math.PI * ref[i + 3]) < POLE) {
              poleSum += a * a;
              poles++;
            } else {
              sum += a * a;
              n++;
              const c = cosView[i >> 2];
              if (a > max) {
                max = a;
                maxCos = c;
              }
              if (c >= FACING) maxFacing = Math.max(maxFacing, a);
            }
          }
          out.push({
            way,
            step,
            rms: Math.sqrt(sum / Math.max(1, n)),
            max,
            polesRms: Math.sqrt(poleSum / Math.max(1, poles)),
            pixels: n,
            polePixels: poles,
            maxView: (Math.acos(Math.min(1, Math.max(-1, maxCos))) * 180) / Math.PI,
            maxFacing,
          });
        }
      }
      scene.dropTarget('normals');
      return out;
    }
    async function measure() {
      const measured = await angularErrors([params.fdStep], ['tangent', 'screen', 'normalmap']);
      if (!measured.length) return;
      results = measured;
      showTable();
      stale.measured();
      ctx.invalidate();
    }
    /**
     * The bump step as a knob (the lab's table, `npm run lab`): the error of way (1) at each step
     * of KNOB_STEPS and of way (2), which has no step, and what a frame of each way costs
     * (gl/frameTimer.js, interleaved rounds into an 8-bit target: the step changes where the
     * texture is read, not how often).
     * @returns {Promise<import('./lab-knobs.js').KnobRow[]>}
     */
    async function knobRows() {
      // Way (2) takes its differences from the screen's pixels, not the step: measured once.
      const errors = [
        ...(await angularErrors(KNOB_STEPS, ['tangent'])),
        ...(await angularErrors([params.fdStep], ['screen'])),
      ];
      const t = scene.target('bump time', MEASURE_SIZE, MEASURE_SIZE);
      /** @type {[number, number, number, number]} */
      const rect = [0, 0, MEASURE_SIZE, MEASURE_SIZE];
      const one = new Uint8Array(4);
      /** @type {[number, number, number, number]} */
      const corner = [0, 0, 1, 1];
      const timed = await scene.frameTimer().time(
        ['tangent', 'screen'].map((way) => ({
          name: way,
          // Every frame sets what it needs: the page's own draws run while queries are read.
          draw: () => {
            mat4.lookAt(view, TIMED_EYE, ORIGIN, UP);
            setCamera(1);
            values.amplitude = params.amplitude;
            values.fdStep = params.fdStep;
            item.target = t;
            item.viewport = rect;
            item.features = features(way, false);
            prepare(way);
            scene.clear(t);
            scene.draw(item);
          },
          finish: () => scene.read(t, corner, one),
        })),
        { rounds: 7 },
      );
      item.target = null;
      if (ctx.signal.aborted || scene.lost) return [];
      scene.dropTarget('bump time');
      ctx.invalidate();
      return errors.map((e) => {
        const s = summarize(timed.wall[e.way]);
        const name = WAY_NAMES[/** @type {'tangent'} */ (e.way)];
        return {
          setting: e.way === 'screen' ? 'screen' : `${e.way} ${e.step}`,
          label:
            e.way === 'screen'
              ? { pt: `${name.pt} (sem passo)`, en: `${name.en} (no step)` }
              : {
                  pt: numbers(`${name.pt}, passo ${e.step}`).pt,
                  en: `${name.en}, step ${e.step}`,
                },
          ms: s.median,
          iqr: s.iqr,
          // What the way reads: the height texture (float, one channel used of four).
          bytes: hw * hh * 16,
          error: e.rms,
        };
      });
    }
    function showTable() {
      ctx.bindText(title, {
        pt: numbers(
          `Erro angular contra a normal perturbada analítica (${MEASURE_SIZE} × ${MEASURE_SIZE}, altura ${params.amplitude}, passo ${params.fdStep} texel; textura ${hw} × ${hh})`,
        ).pt,
        en: `Angular error against the analytic perturbed normal (${MEASURE_SIZE} × ${MEASURE_SIZE}, height ${params.amplitude}, step ${params.fdStep} texel; texture ${hw} × ${hh})`,
      });
      tableHead(ctx, table, [
        { pt: 'maneira', en: 'way' },
        { pt: 'RMS (°)', en: 'RMS (°)' },
        { pt: 'máx (°)', en: 'max (°)' },
        { pt: 'polos, RMS (°)', en: 'poles, RMS (°)' },
      ]);
      for (const r of results) {
        const tr = el('tr', {}, table);
        ctx.bindText(el('td', {}, tr), WAY_NAMES[/** @type {'tangent'} */ (r.way)]);
        for (const v of [r.rms.toFixed(3), r.max.toFixed(2), r.polesRms.toFixed(3)])
          numberCell(ctx, tr, v);
      }
      const screen = results.find((r) => r.way === 'screen');
      if (!screen) return;
      const max = screen.max.toFixed(2);
      const at = screen.maxView.toFixed(0);
      const facingMax = screen.maxFacing.toFixed(2);
      ctx.bindText(worstLine, {
        pt: numbers(
          `O maior erro de (2), ${max}°, está num pixel cujo raio de visão faz ${at}° com a normal da esfera (90°: a silhueta); onde a esfera está de frente para a câmera (raio de visão a menos de ${FACING_DEGREES}° da normal), o seu maior é ${facingMax}°.`,
        ).pt,
        en: `(2)'s largest error, ${max}°, is at a pixel whose view ray is ${at}° from the sphere's normal (90°: the silhouette); where the sphere faces the camera (view ray within ${FACING_DEGREES}° of the normal), its largest is ${facingMax}°.`,
      });
    }

    const later = measureLater(ctx, measure, mikkLoaded, [table]);
    return {
      params,
      settled: mikkLoaded,
      /** The last measurement (tests read it). */
      get errors() {
        return results;
      },
      /** Measure now (the panel's button does the same). */
      async measureErrors() {
        await later.run();
        return results;
      },
      knobRows,
      draw() {
        // After the first frame is shown, and once MikkTSpace is there (way 3 needs its tangents); a capture measures only when asked.
        later.schedule();
        stale.check();
        const rects = views.layout();
        scene.clear();
        ctx.orbit.viewMatrix(view);
        values.amplitude = params.amplitude;
        values.fdStep = params.fdStep;
        normalMapFor(params.amplitude);
        item.target = null;
        for (let i = 0; i < WAYS.length; i++) {
          if (WAYS[i] === 'normalmap' && !mikkMesh) continue;
          const r = rects[i];
          setCamera(r[2] / r[3]);
          item.features = features(WAYS[i], false);
          prepare(WAYS[i]);
          item.viewport = r;
          scene.draw(item);
        }
        views.place();
      },
    };
  },
};
