/**
 * Environment mapping (slide "Mapeamento de ambiente"): a cube map reflected (and refracted) by
 * the teapot or a sphere, computed in world space, per fragment and per vertex side by side (the
 * lecture's Gouraud/Phong lesson again). The textbook's eye-space version is an option, named:
 * its reflection turns with the camera. Refraction with the index as a control; Fresnel by
 * Schlick's approximation or the exact equations, plotted against each other; seen from inside
 * glass (an air bubble), total internal reflection. The environment is a static cube map made by
 * code (sky, ground, a 15° grid) or a dynamic one rendered from the object's position in six
 * render-to-texture passes, with other objects in it, re-rendered only when they move.
 *
 * It opens on the sphere at 6 divisions (12 × 6 quads): there the vectors interpolated across a
 * triangle bend visibly away from the ones computed per fragment (the horizon and the grid break
 * at the triangles' edges), which the teapot at 6 divisions, with its small triangles, hardly
 * shows. Each view sees at least 45° across its narrower side, so a tall view does not cut the
 * teapot's spout and handle off.
 */
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import { createSphere } from '../geometry/sphere.js';
import { createTeapot } from '../geometry/teapot.js';
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { createViews } from '../app/scene/viewports.js';
import { skyCubeFaces } from '../shading/envmap.js';
import { fresnelCurves } from '../shading/fresnel.js';
import { FULL_SCREEN, DEFAULT_STATE, NO_CULL } from '../gl/renderer.js';
import { el } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { teapotModelMatrix } from './teapot.js';
import { loadUPlot, themedAxes, legendValues, describePlot } from '../app/measure/plot.js';
// The page's text: Markdown a language, beside this file (environment-mapping/text.pt.md, text.en.md).
import TEXT from './environment-mapping/text.md';

/** The views' field of view across their narrower side (radians), and its half's tangent. */
const FOV = Math.PI / 4;
const HALF_FOV_TAN = Math.tan(FOV / 2);
/** The teapot's size on this page, against the teapot page's (it fits a view in any turn). */
const TEAPOT_FIT = 0.75;
/** The cube maps' size (texels a face). */
export const CUBE_SIZE = 128;
/** GL's faces: the direction each looks along and its up vector (rendering into a cube face). */
const FACES = [
  [
    [1, 0, 0],
    [0, -1, 0],
  ],
  [
    [-1, 0, 0],
    [0, -1, 0],
  ],
  [
    [0, 1, 0],
    [0, 0, 1],
  ],
  [
    [0, -1, 0],
    [0, 0, -1],
  ],
  [
    [0, 0, 1],
    [0, -1, 0],
  ],
  [
    [0, 0, -1],
    [0, -1, 0],
  ],
];
const ORBITERS = [
  [1, 0.25, 0.2],
  [0.2, 0.8, 0.3],
  [0.25, 0.4, 1],
];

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
          rebuild: true,
          options: [
            { value: 'teapot', label: { pt: 'bule', en: 'teapot' } },
            { value: 'sphere', label: { pt: 'esfera', en: 'sphere' } },
          ],
          label: { pt: 'objeto', en: 'object' },
        },
        {
          key: 'divisions',
          type: 'number',
          value: 6,
          min: 2,
          max: 32,
          integer: true,
          rebuild: true,
          label: { pt: 'divisões', en: 'divisions' },
        },
        {
          key: 'mode',
          type: 'choice',
          value: 'reflect',
          options: [
            { value: 'reflect', label: { pt: 'reflexão', en: 'reflection' } },
            { value: 'refract', label: { pt: 'refração', en: 'refraction' } },
            { value: 'schlick', label: { pt: 'Fresnel (Schlick)', en: 'Fresnel (Schlick)' } },
            { value: 'exact', label: { pt: 'Fresnel (exato)', en: 'Fresnel (exact)' } },
          ],
          label: { pt: 'modo', en: 'mode' },
        },
        {
          key: 'eta',
          type: 'number',
          value: 1.5,
          min: 1,
          max: 2.5,
          step: 0.01,
          label: { pt: 'índice de refração', en: 'index of refraction' },
        },
        {
          key: 'inside',
          type: 'boolean',
          value: false,
          label: { pt: 'de dentro do vidro (bolha de ar)', en: 'from inside glass (air bubble)' },
        },
        {
          key: 'space',
          type: 'choice',
          value: 'world',
          options: [
            { value: 'world', label: { pt: 'espaço do mundo', en: 'world space' } },
            {
              value: 'eye',
              label: { pt: 'espaço do olho (erro do livro)', en: "eye space (textbook's mistake)" },
            },
          ],
          label: { pt: 'R calculado em', en: 'R computed in' },
        },
        {
          key: 'environment',
          type: 'choice',
          value: 'static',
          options: [
            {
              value: 'static',
              label: { pt: 'estático (feito por código)', en: 'static (made by code)' },
            },
            { value: 'dynamic', label: { pt: 'dinâmico (6 passadas)', en: 'dynamic (6 passes)' } },
          ],
          label: { pt: 'ambiente', en: 'environment' },
        },
        {
          key: 'orbit',
          type: 'number',
          value: 30,
          min: 0,
          max: 360,
          step: 1,
          applies: (v) => v.environment === 'dynamic',
          label: { pt: 'esferas: ângulo (°)', en: 'spheres: angle (°)' },
        },
      ],
      { rebuild: () => build(), changed: () => ctx.invalidate() },
    );

    ctx.text.className = 'text';
    const fresnelTitle = el('h3', {}, ctx.text);
    const plotBox = el('div', { class: 'plot', 'data-testid': 'fresnel-plot' }, ctx.text);
    describePlot(ctx, plotBox, {
      pt: 'Gráfico: a refletância de Fresnel R contra o ângulo de incidência θi: as equações exatas, a aproximação de Schlick e a diferença entre elas.',
      en: "Chart: the Fresnel reflectance R against the angle of incidence θi: the exact equations, Schlick's approximation and the difference between them.",
    });
    const worstLine = el('p', { 'data-testid': 'fresnel-worst' }, ctx.text);
    const passesLine = el('p', { 'data-testid': 'passes' }, ctx.text);
    ctx.bindLecture(ctx.text, TEXT, {
      title: fresnelTitle,
      plot: plotBox,
      worst: worstLine,
      passes: passesLine,
    });

    const views = createViews(ctx, 2, 1, [
      { pt: 'por fragmento', en: 'per fragment' },
      { pt: 'por vértice (vetores interpolados)', en: 'per vertex (vectors interpolated)' },
    ]);
    const sky = scene.cubeTexture(CUBE_SIZE, skyCubeFaces(CUBE_SIZE), 'sky (made by code)');

    /** @type {import('../gl/buffers.js').Mesh} */
    let mesh = { positions: new Float32Array(0) };
    const model = mat4.create();
    const fit = mat4.create();
    function build() {
      if (params.object === 'teapot') {
        mesh = createTeapot({ level: params.divisions });
        teapotModelMatrix(model);
        // teapotModelMatrix centres the teapot: scaled about the origin, it stays centred.
        mat4.multiply(model, mat4.fromScaling(fit, [TEAPOT_FIT, TEAPOT_FIT, TEAPOT_FIT]), model);
      } else {
        const n = Math.max(3, params.divisions * 2);
        mesh = createSphere({ radius: 1, segments: n, rings: Math.max(2, n >> 1) });
        mat4.fromXRotation(model, -Math.PI / 2);
      }
      ctx.invalidate();
    }
    build();
    const orbiter = createSphere({ radius: 0.35, segments: 24, rings: 12 });

    /** The object's features, set in place per draw (the scene finds the program by value). */
    /** @type {import('../shading/features.js').Features} */
    const reflective = { shading: 'environment' };
    const features = (/** @type {boolean} */ perVertex) => {
      reflective.perVertex = perVertex;
      reflective.eyeSpace = params.space === 'eye';
      reflective.refract = params.mode === 'refract';
      reflective.fresnel = params.mode === 'schlick' || params.mode === 'exact';
      reflective.fresnelExact = params.mode === 'exact';
      return reflective;
    };

    const view = mat4.create();
    const projection = mat4.create();
    const inverseView = mat4.create();
    const objectValues = {
      modelMatrix: model,
      viewMatrix: view,
      projectionMatrix: projection,
      worldNormalMatrix: mat3.create(),
      cameraPosition: new Float32Array(3),
      indices: new Float32Array([1, 1.5]),
    };
    const envTextures = {
      environment: /** @type {import('../gl/renderer.js').TextureLike} */ (sky),
    };
    /** @type {import('../app/scene/scene.js').Item} */
    const objectItem = {
      mesh,
      features: reflective,
      uniforms: objectValues,
      state: NO_CULL,
      textures: envTextures,
      viewport: [0, 0, 1, 1],
      label: 'reflective object',
    };
    const skyValues = { cameraRotation: mat3.create(), spread: new Float32Array(2) };
    /** @type {import('../app/scene/scene.js').Item} */
    const skyItem = {
      mesh: FULL_SCREEN_QUAD,
      program: scene.programFiles('fullscreen3.vert', 'env/sky.frag'),
      uniforms: skyValues,
      state: FULL_SCREEN,
      textures: { environment: sky },
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    const orbiterValues = {
      modelViewMatrix: mat4.create(),
      projectionMatrix: projection,
      color: new Float32Array(4),
    };
    /** @type {import('../app/scene/scene.js').Item} */
    const orbiterItem = {
      mesh: orbiter,
      features: { shading: 'unlit' },
      uniforms: orbiterValues,
      state: DEFAULT_STATE,
      viewport: [0, 0, 1, 1],
      label: 'spheres',
    };
    const orbiterModel = mat4.create();

    /** Draw the sky and (dynamic) the orbiting spheres for camera `v` into `target`. */
    function drawSurroundings(
      /** @type {mat4} */ v,
      /** @type {import('../app/scene/viewports.js').Rect} */ rect,
      /** @type {any} */ target,
      /** @type {boolean} */ spheres,
    ) {
      mat3.fromMat4(skyValues.cameraRotation, v);
      mat3.transpose(skyValues.cameraRotation, skyValues.cameraRotation);
      skyItem.viewport = rect;
      skyItem.target = target;
      scene.draw(skyItem);
      if (!spheres) return;
      orbiterItem.viewport = rect;
      orbiterItem.target = target;
      for (let i = 0; i < ORBITERS.length; i++) {
        const a = ((params.orbit + i * 120) * Math.PI) / 180;
        mat4.fromTranslation(orbiterModel, [2.4 * Math.cos(a), 0.3 * (i - 1), 2.4 * Math.sin(a)]);
        mat4.multiply(orbiterValues.modelViewMatrix, v, orbiterModel);
        orbiterValues.color.set(ORBITERS[i]);
        orbiterValues.color[3] = 1;
        scene.draw(orbiterItem);
      }
    }

    // The dynamic cube map: six passes from the object's centre, only when the spheres moved.
    let passes = 0;
    let shownPasses = -1;
    let renderedFor = NaN;
    const faceView = mat4.create();
    const faceRect = /** @type {import('../app/scene/viewports.js').Rect} */ ([
      0,
      0,
      CUBE_SIZE,
      CUBE_SIZE,
    ]);
    const eye0 = vec3.create();
    const centre = vec3.create();
    /** @param {boolean} spheres */
    function renderCube(spheres) {
      const cube = scene.cubeTarget('dynamic environment', CUBE_SIZE);
      mat4.perspective(projection, Math.PI / 2, 1, 0.1, 100);
      skyValues.spread[0] = skyValues.spread[1] = 1;
      for (let f = 0; f < 6; f++) {
        const [dir, up] = FACES[f];
        vec3.set(centre, dir[0], dir[1], dir[2]);
        mat4.lookAt(faceView, eye0, centre, /** @type {any} */ (up));
        const face = cube.faces[f];
        scene.clear(/** @type {any} */ (face));
        drawSurroundings(faceView, faceRect, face, spheres);
        passes++;
      }
      return cube;
    }

    let plot = /** @type {any} */ (null);
    /** The indices the plot was drawn for (NaN: draw it again). */
    let plottedN1 = NaN;
    let plottedN2 = NaN;
    ctx.signal.addEventListener('abort', () => plot?.destroy());
    // The plot's legend in the page's language: drawn again on a switch.
    ctx.onLang(() => {
      plottedN1 = NaN;
      ctx.invalidate();
    });
    // Per frame: nothing is made unless the indices changed (the plot's closures live in
    // plotFresnel, whose scope is made only when it runs).
    function showFresnel() {
      const n1 = params.inside ? params.eta : 1;
      const n2 = params.inside ? 1 : params.eta;
      if (n1 === plottedN1 && n2 === plottedN2) return;
      plottedN1 = n1;
      plottedN2 = n2;
      plotFresnel(n1, n2);
    }
    function plotFresnel(/** @type {number} */ n1, /** @type {number} */ n2) {
      const c = fresnelCurves(n1, n2, 180);
      const diff = c.exact.map((e, i) => Math.abs(e - c.schlick[i]));
      let worst = 0;
      let at = 0;
      diff.forEach((d, i) => {
        if (d > worst) {
          worst = d;
          at = c.angle[i];
        }
      });
      ctx.bindText(fresnelTitle, {
        pt: numbers(`Fresnel de n1 = ${n1} para n2 = ${n2}`).pt,
        en: `Fresnel from n1 = ${n1} into n2 = ${n2}`,
      });
      const naiveWorst = Math.max(...c.exact.map((e, i) => Math.abs(e - c.naive[i])));
      ctx.bindText(worstLine, {
        pt: numbers(
          `Pior erro de Schlick contra as equações exatas: ${worst.toFixed(3)} a ${at.toFixed(1)}°.${n1 > n2 ? ` Schlick com o ângulo de incidência (sem reflexão interna total): erro de até ${naiveWorst.toFixed(2)}.` : ''}`,
        ).pt,
        en: `Schlick's worst error against the exact equations: ${worst.toFixed(3)} at ${at.toFixed(1)}°.${n1 > n2 ? ` Schlick with the incidence angle (no total internal reflection): off by up to ${naiveWorst.toFixed(2)}.` : ''}`,
      });
      loadUPlot(ctx).then((UPlot) => {
        if (!UPlot) return;
        plot?.destroy();
        const series = [
          { label: 'θi (°)' },
          { label: ctx.t({ pt: 'exato', en: 'exact' }), stroke: '#ecf0f1', width: 2 },
          { label: 'Schlick', stroke: '#e67e22' },
          {
            label: ctx.t({ pt: '|exato − Schlick|', en: '|exact − Schlick|' }),
            stroke: '#ff6b6b',
            dash: [4, 3],
          },
        ];
        /** @type {any[]} */
        const data = [c.angle, c.exact, c.schlick, diff];
        if (n1 > n2) {
          series.push({
            label: ctx.t({ pt: 'Schlick, ângulo de incidência', en: 'Schlick, incidence angle' }),
            stroke: '#c39bd3',
            dash: [2, 2],
          });
          data.push(c.naive);
        }
        plot = new UPlot(
          {
            width: Math.min(560, ctx.text.clientWidth || 560),
            height: 240,
            scales: { x: { time: false }, y: { range: [0, 1] } },
            axes: themedAxes(ctx, [{ label: 'θi (°)' }, { label: 'R' }]),
            series: legendValues(ctx, series),
          },
          data,
          plotBox,
        );
      });
    }

    const clipMatrix = mat4.create();
    const corner = vec4.create();
    return {
      params,
      /**
       * The object's extent in the first view's normalised device coordinates, as the last
       * frame drew it: [min x, max x, min y, max y] over the mesh's vertices (inside [−1, 1]:
       * the object fits its view). Tests read it.
       */
      objectExtent() {
        const r = views.rects[0];
        const aspect = r[2] / r[3];
        mat4.perspective(
          clipMatrix,
          2 * Math.atan(HALF_FOV_TAN / Math.min(1, aspect)),
          aspect,
          0.1,
          100,
        );
        mat4.multiply(clipMatrix, clipMatrix, view);
        mat4.multiply(clipMatrix, clipMatrix, model);
        const out = [Infinity, -Infinity, Infinity, -Infinity];
        const p = mesh.positions;
        for (let i = 0; i < p.length; i += 3) {
          vec4.set(corner, p[i], p[i + 1], p[i + 2], 1);
          vec4.transformMat4(corner, corner, clipMatrix);
          const x = corner[0] / corner[3];
          const y = corner[1] / corner[3];
          out[0] = Math.min(out[0], x);
          out[1] = Math.max(out[1], x);
          out[2] = Math.min(out[2], y);
          out[3] = Math.max(out[3], y);
        }
        return out;
      },
      /** Passes rendered into the dynamic cube map so far (tests count them). */
      get passes() {
        return passes;
      },
      /**
       * The dynamic map rendered with the sky alone, against the static one it samples: the mean
       * |difference| of each face's read-back, in levels (GL's face conventions hold when small).
       * Tests may pass six RGBA8 faces of CUBE_SIZE² to sample instead of the sky's (a cube whose
       * faces differ from their mirror images: the sky is symmetric on some, where a flipped face
       * would pass).
       * @param {Uint8Array[]} [faces]
       */
      checkFaces(faces) {
        const source = faces ? scene.cubeTexture(CUBE_SIZE, faces, 'test cube') : sky;
        skyItem.textures = { environment: source };
        const cube = renderCube(false);
        skyItem.textures = { environment: sky };
        if (source !== sky) scene.release(source);
        renderedFor = NaN;
        faces ??= skyCubeFaces(CUBE_SIZE);
        const px = new Uint8Array(CUBE_SIZE * CUBE_SIZE * 4);
        return cube.faces.map((face, f) => {
          scene.read(/** @type {any} */ (face), faceRect, px);
          let sum = 0;
          for (let i = 0; i < px.length; i++)
            if ((i & 3) !== 3) sum += Math.abs(px[i] - faces[f][i]);
          return sum / ((px.length / 4) * 3);
        });
      },
      draw() {
        showFresnel();
        const dynamic = params.environment === 'dynamic';
        if (dynamic && renderedFor !== params.orbit) {
          renderCube(true);
          renderedFor = params.orbit;
        } else if (!dynamic) {
          scene.dropTarget('dynamic environment');
          renderedFor = NaN;
        }
        if (passes !== shownPasses) {
          shownPasses = passes;
          ctx.bindText(passesLine, {
            pt: `Passadas no mapa cúbico dinâmico até agora: ${passes} (6 a cada vez que as esferas se movem).`,
            en: `Passes into the dynamic cube map so far: ${passes} (6 each time the spheres move).`,
          });
        }
        envTextures.environment = dynamic
          ? /** @type {any} */ (scene.cubeTarget('dynamic environment', CUBE_SIZE))
          : sky;
        objectValues.indices[0] = params.inside ? params.eta : 1;
        objectValues.indices[1] = params.inside ? 1 : params.eta;
        ctx.orbit.viewMatrix(view);
        mat4.invert(inverseView, view);
        objectValues.cameraPosition[0] = inverseView[12];
        objectValues.cameraPosition[1] = inverseView[13];
        objectValues.cameraPosition[2] = inverseView[14];
        mat3.normalFromMat4(objectValues.worldNormalMatrix, model);
        const rects = views.layout();
        scene.clear();
        objectItem.mesh = mesh;
        for (let i = 0; i < 2; i++) {
          const r = rects[i];
          // FOV across the narrower side: a tall view widens its vertical angle.
          const aspect = r[2] / r[3];
          const halfTan = HALF_FOV_TAN / Math.min(1, aspect);
          mat4.perspective(projection, 2 * Math.atan(halfTan), aspect, 0.1, 100);
          skyValues.spread[1] = halfTan;
          skyValues.spread[0] = halfTan * aspect;
          drawSurroundings(view, r, null, dynamic);
          objectItem.features = features(i === 1);
          objectItem.viewport = r;
          scene.draw(objectItem);
        }
        views.place();
      },
    };
  },
};
