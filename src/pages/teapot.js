/**
 * The Utah teapot (slide "Exemplo com teapot") under up to four lights, with the lecture's and
 * classic materials: Newell's patches tessellated at a chosen level, normals from the patches'
 * partial derivatives (limit at the collapsed corners) or Gouraud's average.
 */
import { mat4, vec3 } from 'gl-matrix';
import { createTeapot, PATCH_COUNT } from '../geometry/teapot.js';
import {
  createAdaptiveTeapot,
  patchLevels,
  shadingLevels,
  MAX_LEVEL,
} from '../geometry/adaptiveTeapot.js';
import { normalTolerance } from '../shading/blinnPhong.js';
import { createLitScene } from '../app/scene/litScene.js';
import { patchControlTexture } from '../app/scene/patchControl.js';
import { material, lightRig, MATERIAL_LABELS, RIG_LABELS } from '../shading/materials.js';
import { lightParams, materialParams, clampModel, assignInPlace } from '../app/panel/controls.js';
import { el } from '../app/ui/dom.js';
import { bindLightDragging } from '../app/scene/lightDrag.js';
// The page's text: Markdown a language, beside this file (teapot/text.pt.md, text.en.md).
import TEXT from './teapot/text.md';

/** The table's units to the scene's. */
const TEAPOT_SCALE = 0.55;

/** z-up table coordinates to y-up, scaled to about 2 units wide and centred. */
export function teapotModelMatrix(/** @type {mat4} */ out) {
  mat4.identity(out);
  mat4.scale(out, out, [TEAPOT_SCALE, TEAPOT_SCALE, TEAPOT_SCALE]);
  mat4.rotateX(out, out, -Math.PI / 2);
  mat4.translate(out, out, [-0.2, 0, -1.55]);
  return out;
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const scene = createLitScene(ctx);
    const model = teapotModelMatrix(mat4.create());
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let teapot = null;
    const count = el('p', { 'data-testid': 'triangles' }, ctx.text);
    const sync = () => {
      lightUis.forEach((l) => l.sync());
      ctx.gui.controllersRecursive().forEach((/** @type {any} */ c) => c.updateDisplay());
      ctx.invalidate();
    };
    const { values } = ctx.declare(
      [
        {
          key: 'level',
          type: 'number',
          value: 10,
          min: 1,
          max: 64,
          integer: true,
          rebuild: true,
          label: { pt: 'nível de tesselação', en: 'tessellation level' },
        },
        {
          key: 'tessellation',
          type: 'choice',
          value: 'uniform',
          rebuild: true,
          options: [
            { value: 'uniform', label: { pt: 'uniforme (o nível)', en: 'uniform (the level)' } },
            {
              value: 'adaptive',
              label: { pt: 'pela vista (½ px na tela)', en: 'by the view (½ px on screen)' },
            },
            {
              value: 'adaptive-shading',
              label: {
                pt: 'pela vista e pelo brilho (½ px, 1/255)',
                en: 'by the view and the shading (½ px, 1/255)',
              },
            },
          ],
          label: { pt: 'tesselação', en: 'tessellation' },
        },
        {
          key: 'normals',
          type: 'choice',
          value: 'patch',
          rebuild: true,
          options: [
            {
              value: 'patch',
              label: { pt: 'dos retalhos (dP/du × dP/dv)', en: 'patch (dP/du × dP/dv)' },
            },
            {
              value: 'fragment',
              label: {
                pt: 'dos retalhos, em cada fragmento',
                en: 'patch, at each fragment',
              },
            },
            { value: 'averaged', label: { pt: 'médias (Gouraud)', en: 'averaged (Gouraud)' } },
          ],
          label: { pt: 'normais', en: 'normals' },
        },
        {
          key: 'shading',
          type: 'choice',
          value: 'phong',
          options: [
            { value: 'phong', label: { pt: 'Phong (por fragmento)', en: 'Phong (per fragment)' } },
            {
              value: 'gouraud',
              label: { pt: 'Gouraud (por vértice)', en: 'Gouraud (per vertex)' },
            },
          ],
          label: { pt: 'tonalização', en: 'shading' },
        },
        {
          key: 'material',
          type: 'choice',
          value: 'gold',
          options: Object.entries(MATERIAL_LABELS).map(([value, label]) => ({ value, label })),
          label: { pt: 'material', en: 'material' },
          change: (name) => {
            assignInPlace(params.surface, material(name));
            sync();
          },
        },
        {
          key: 'rig',
          url: 'lights',
          type: 'choice',
          value: 'studio',
          options: Object.entries(RIG_LABELS).map(([value, label]) => ({ value, label })),
          label: { pt: 'luzes', en: 'lights' },
          change: (name) => {
            lightRig(name).forEach((l, i) => assignInPlace(params.lights[i], l));
            sync();
          },
        },
        {
          key: 'markers',
          type: 'boolean',
          value: true,
          url: false,
          label: { pt: 'marcadores das luzes', en: 'light markers' },
        },
        {
          // The lecture's text attenuates diffuse and specular only (as Angel does); classic
          // OpenGL attenuated each light's ambient term too. The slide leaves it open: both.
          key: 'ambient',
          type: 'choice',
          value: 'kept',
          options: [
            {
              value: 'kept',
              label: {
                pt: 'só difusa e especular (texto da aula)',
                en: 'diffuse and specular only (lecture text)',
              },
            },
            {
              value: 'attenuated',
              label: {
                pt: 'também a ambiente (OpenGL clássico)',
                en: 'ambient too (classic OpenGL)',
              },
            },
          ],
          label: { pt: 'atenuação por distância', en: 'distance attenuation' },
        },
      ],
      {
        rebuild: () => {
          build();
          ctx.invalidate();
        },
      },
    );
    const params = Object.assign(values, {
      lights: lightRig(/** @type {any} */ (values.rig)),
      surface: material(/** @type {any} */ (values.material)),
    });
    const changed = () => ctx.invalidate();
    // The lights and the material, in their own arrays (the rig and material chosen above).
    // Folded at first, like the material: the rig and the attenuation are chosen above, and the
    // text comes into the first screen (a click on a light's title opens it).
    const lightUis = params.lights.map((l, i) =>
      lightParams(l, { pt: `Luz ${i + 1}`, en: `Light ${i + 1}`, closed: true }),
    );
    ctx.declare([
      ...lightUis.flatMap((l) => l.params),
      ...materialParams(params.surface, { closed: true }),
    ]);

    ctx.bindLecture(ctx.text, TEXT, { triangles: count });

    const lights = params.lights;
    const dragging = bindLightDragging(
      ctx,
      scene,
      lights,
      () => {
        ctx.gui.controllersRecursive().forEach((/** @type {any} */ c) => c.updateDisplay());
        changed();
      },
      () => params.markers,
    );
    // "By the view": each patch's level from its distance, so that no triangle strays more than
    // half a pixel from its patch on screen (geometry/adaptiveTeapot.js); rebuilt only when a
    // level changes. Averaged normals stay uniform (they average over one welded mesh).
    const levels = new Uint8Array(PATCH_COUNT);
    const built = new Uint8Array(PATCH_COUNT);
    const inverse = /** @type {mat4} */ (mat4.invert(mat4.create(), model));
    const eye = vec3.create();
    const viewMatrix = mat4.create();
    const adaptive = () => params.tessellation !== 'uniform' && params.normals !== 'averaged';
    // "At each fragment": the normal is each patch's dP/du × dP/dv evaluated per fragment from the
    // control points (lit.frag's PATCH_NORMALS), not interpolated; per vertex (Gouraud) the
    // vertices' own patch normals light the mesh. The control points' texture is made when first
    // asked for.
    const perFragment = () => params.normals === 'fragment';
    /** @type {ReturnType<typeof ctx.scene.floatTexture>|null} */
    let control = null;
    const controlPoints = () => {
      if (!control) control = patchControlTexture(ctx.scene);
      return control;
    };
    // "By the view and the shading": also the level each patch's interpolated normals need for
    // the colour to stay within 1/255 under these lights and this material (view-independent;
    // past MAX_LEVEL no level of this mesh gets there, and the page says for how many patches).
    const needs = new Float64Array(PATCH_COUNT);
    let overMax = 0;
    const viewLevels = () => {
      ctx.orbit.viewMatrix(viewMatrix);
      vec3.transformMat4(eye, ctx.orbit.eye, inverse);
      // Pixels a teapot unit spans at unit distance: the canvas height over the field of view
      // (π/4, shading/frame.js), times the model's scale.
      const f = ((ctx.scene.height || 1) / 2 / Math.tan(Math.PI / 8)) * TEAPOT_SCALE;
      patchLevels({ eye, pixelsPerUnit: f }, levels);
      overMax = 0;
      // The interpolated normals' own need; a normal evaluated per fragment has none of it.
      if (params.tessellation === 'adaptive-shading' && !perFragment()) {
        shadingLevels(normalTolerance(lights, params.surface), needs);
        for (let k = 0; k < PATCH_COUNT; k++) {
          if (needs[k] > MAX_LEVEL) overMax++;
          levels[k] = Math.max(levels[k], Math.min(MAX_LEVEL, needs[k]));
        }
      }
      return levels;
    };
    /** @param {boolean} [fresh]  false: `levels` were just computed for this frame (draw) */
    function build(fresh = true) {
      const patchCoords = perFragment();
      const t = adaptive()
        ? createAdaptiveTeapot(fresh ? viewLevels() : levels, { patchCoords })
        : createTeapot({
            level: params.level,
            normals: params.normals === 'averaged' ? 'averaged' : 'patch',
            patchCoords,
          });
      if (adaptive()) built.set(levels);
      else built.fill(0);
      teapot = t;
      // By the view, the patches choose their levels: the level slider is not used, and says so.
      for (const c of ctx.gui.controllersRecursive())
        if (c.property === 'level') c.enable(!adaptive());
      describe(t);
    }
    /** The triangle count and what chose it (again when the patches over MAX_LEVEL change). */
    let described = -1;
    /** The shading the count line was written for (its note on per-vertex lighting). */
    let describedShading = '';
    /** @param {import('../gl/buffers.js').Mesh} t */
    function describe(t) {
      described = overMax;
      describedShading = String(params.shading);
      const tri = (/** @type {'pt-BR'|'en-US'} */ locale) =>
        ((t.indices?.length ?? 0) / 3).toLocaleString(locale);
      const line =
        adaptive() && params.tessellation === 'adaptive-shading' && perFragment()
          ? {
              pt: `${tri('pt-BR')} triângulos (pela vista e pelo brilho: níveis ${Math.min(...built)} a ${Math.max(...built)}; a normal é calculada em cada fragmento, e o meio pixel basta).`,
              en: `${tri('en-US')} triangles (by the view and the shading: levels ${Math.min(...built)} to ${Math.max(...built)}; the normal is evaluated at each fragment, and the half pixel is enough).`,
            }
          : adaptive() && params.tessellation === 'adaptive'
            ? {
                pt: `${tri('pt-BR')} triângulos (pela vista: níveis ${Math.min(...built)} a ${Math.max(...built)}).`,
                en: `${tri('en-US')} triangles (by the view: levels ${Math.min(...built)} to ${Math.max(...built)}).`,
              }
            : adaptive()
              ? {
                  pt: `${tri('pt-BR')} triângulos (pela vista e pelo brilho: níveis ${Math.min(...built)} a ${Math.max(...built)}${overMax ? `; ${overMax} dos ${PATCH_COUNT} retalhos pediriam mais que ${MAX_LEVEL} para ficar a 1/255 com normais interpoladas, e ficam em ${MAX_LEVEL}` : ''}).`,
                  en: `${tri('en-US')} triangles (by the view and the shading: levels ${Math.min(...built)} to ${Math.max(...built)}${overMax ? `; ${overMax} of the ${PATCH_COUNT} patches would need more than ${MAX_LEVEL} to stay within 1/255 with interpolated normals, and stay at ${MAX_LEVEL}` : ''}).`,
                }
              : params.tessellation !== 'uniform'
                ? {
                    pt: `${tri('pt-BR')} triângulos (nível ${params.level}: a tesselação pela vista usa as normais dos retalhos; as médias de Gouraud pedem uma malha uniforme).`,
                    en: `${tri('en-US')} triangles (level ${params.level}: tessellation by the view takes the patch normals; Gouraud's averages need one uniform mesh).`,
                  }
                : {
                    pt: `${tri('pt-BR')} triângulos (nível ${params.level}).`,
                    en: `${tri('en-US')} triangles (level ${params.level}).`,
                  };
      // Per vertex there is no fragment to evaluate the normal at: the vertices' own light it.
      const gouraud = perFragment() && params.shading === 'gouraud';
      ctx.bindText(
        count,
        gouraud
          ? {
              pt: `${line.pt} Gouraud ilumina os vértices: a normal por fragmento pede Phong, e aqui valem as normais dos retalhos nos vértices.`,
              en: `${line.en} Gouraud lights the vertices: the per-fragment normal needs Phong, and the patch normals at the vertices are used here.`,
            }
          : line,
      );
    }
    build();
    /** @type {import('../app/scene/viewports.js').Rect} */
    const full = [0, 0, 0, 0];
    /** @type {import('../app/scene/litScene.js').DrawOptions} */
    const drawOptions = { model, doubleSided: true, label: 'teapot', patchNormals: undefined };
    return {
      params,
      /** Where light i's marker is on screen (for tests). */
      lightOnScreen: dragging.project,
      draw() {
        if (adaptive()) {
          viewLevels();
          let same = true;
          for (let k = 0; k < PATCH_COUNT; k++) same &&= levels[k] === built[k];
          if (!same) build(false);
          else if (overMax !== described && teapot) describe(teapot);
        }
        if (teapot && describedShading !== params.shading) describe(teapot);
        ctx.status(clampModel(lights, params.surface), 'warn');
        ctx.scene.clear();
        full[2] = ctx.scene.width;
        full[3] = ctx.scene.height;
        scene.ambientAttenuated = params.ambient === 'attenuated';
        scene.begin(lights, params.surface);
        drawOptions.patchNormals = perFragment() ? controlPoints() : undefined;
        scene.draw(
          /** @type {any} */ (teapot),
          full,
          /** @type {any} */ (params.shading),
          drawOptions,
        );
        if (params.markers) scene.drawMarkers(lights, full);
      },
    };
  },
};
