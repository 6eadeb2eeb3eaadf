/**
 * The Utah teapot (slide "Exemplo com teapot") under up to four lights, with the lecture's and
 * classic materials: Newell's patches tessellated at a chosen level, normals from the patches'
 * partial derivatives (limit at the collapsed corners) or Gouraud's average.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { createLitScene } from '../app/litScene.js';
import { MATERIALS, material, LIGHT_RIGS, lightRig } from '../shading/materials.js';
import {
  addLightControls,
  addMaterialControls,
  clampModel,
  assignInPlace,
} from '../app/controls.js';
import { el } from '../app/dom.js';
import { bindLightDragging } from '../app/lightDrag.js';

/** z-up table coordinates to y-up, scaled to about 2 units wide and centred. */
export function teapotModelMatrix(/** @type {mat4} */ out) {
  mat4.identity(out);
  mat4.scale(out, out, [0.55, 0.55, 0.55]);
  mat4.rotateX(out, out, -Math.PI / 2);
  mat4.translate(out, out, [-0.2, 0, -1.55]);
  return out;
}

/** @type {import('../app/page.js').PageModule} */
export default {
  mount(ctx) {
    const q = ctx.params;
    const mat = /** @type {import('../shading/materials.js').MaterialName} */ (
      q.get('material') ?? 'gold'
    );
    const rig = /** @type {import('../shading/materials.js').RigName} */ (
      q.get('lights') ?? 'studio'
    );
    const params = {
      level: Math.round(ctx.number('level', 10, 1, 64)),
      normals: q.get('normals') === 'averaged' ? 'averaged' : 'patch',
      shading: q.get('shading') === 'gouraud' ? 'gouraud' : 'phong',
      material: mat in MATERIALS ? mat : 'gold',
      rig: rig in LIGHT_RIGS ? rig : 'studio',
      markers: true,
      lights: lightRig(rig in LIGHT_RIGS ? rig : 'studio'),
      surface: material(mat in MATERIALS ? mat : 'gold'),
    };
    const scene = createLitScene(ctx);
    const model = teapotModelMatrix(mat4.create());
    /** @type {import('../gl/buffers.js').Mesh|null} */
    let teapot = null;
    let builtLevel = -1;
    let builtNormals = '';
    const count = el('p', { 'data-testid': 'triangles' }, ctx.text);
    const changed = () => ctx.invalidate();
    const sync = () => {
      ctx.gui.controllersRecursive().forEach((/** @type {any} */ c) => c.updateDisplay());
      lightUis.forEach((l) => l.sync());
      changed();
    };

    ctx.label(ctx.gui.add(params, 'level', 1, 64, 1).onChange(changed), {
      pt: 'nível de tesselação',
      en: 'tessellation level',
    });
    ctx.label(ctx.gui.add(params, 'normals', ['patch', 'averaged']).onChange(changed), {
      pt: 'normais',
      en: 'normals',
    });
    ctx.label(ctx.gui.add(params, 'shading', ['phong', 'gouraud']).onChange(changed), {
      pt: 'tonalização',
      en: 'shading',
    });
    ctx.label(
      ctx.gui
        .add(params, 'material', Object.keys(MATERIALS))
        .onChange((/** @type {any} */ name) => {
          assignInPlace(params.surface, material(name));
          sync();
        }),
      { pt: 'material', en: 'material' },
    );
    ctx.label(
      ctx.gui.add(params, 'rig', Object.keys(LIGHT_RIGS)).onChange((/** @type {any} */ name) => {
        lightRig(name).forEach((l, i) => assignInPlace(params.lights[i], l));
        sync();
      }),
      { pt: 'luzes', en: 'lights' },
    );
    ctx.label(ctx.gui.add(params, 'markers').onChange(changed), {
      pt: 'marcadores das luzes',
      en: 'light markers',
    });
    const lightUis = params.lights.map((l, i) =>
      addLightControls(ctx, ctx.gui, l, { pt: `Luz ${i + 1}`, en: `Light ${i + 1}` }, changed),
    );
    lightUis.forEach((l, i) => i > 0 && l.folder.close());
    addMaterialControls(ctx, ctx.gui, params.surface, changed).close();

    ctx.bindText(el('p', {}, ctx.text), {
      pt: 'Os 32 retalhos bicúbicos de Bézier de Newell, cada um dividido em nível × nível quadriláteros. A normal vem de dP/du × dP/dv; na tampa e no fundo uma aresta do retalho colapsa num ponto e o produto vetorial se anula: usamos a direção limite, sem NaN. O shader é compilado com NUM_LIGHTS igual ao número de luzes ligadas.',
      en: "Newell's 32 bicubic Bézier patches, each divided into level × level quads. The normal comes from dP/du × dP/dv; at the lid and the bottom a patch edge collapses to a point and the cross product vanishes: the limit direction is used, no NaN. The shader is compiled with NUM_LIGHTS equal to the number of lights on.",
    });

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
    /** @type {import('../app/viewports.js').Rect} */
    const full = [0, 0, 0, 0];
    const drawOptions = { model, doubleSided: true, label: 'teapot' };
    return {
      params,
      /** Where light i's marker is on screen (for tests). */
      lightOnScreen: dragging.project,
      draw() {
        if (Math.round(params.level) !== builtLevel || params.normals !== builtNormals) {
          builtLevel = Math.round(params.level);
          builtNormals = params.normals;
          const t = createTeapot({
            level: builtLevel,
            normals: /** @type {any} */ (params.normals),
          });
          teapot = t;
          ctx.bindText(count, {
            pt: `${(t.indices.length / 3).toLocaleString('pt-BR')} triângulos (nível ${Math.round(params.level)}).`,
            en: `${(t.indices.length / 3).toLocaleString('en-US')} triangles (level ${Math.round(params.level)}).`,
          });
        }
        ctx.status(clampModel(lights, params.surface), 'warn');
        ctx.scene.clear();
        full[2] = ctx.scene.width;
        full[3] = ctx.scene.height;
        scene.begin(lights, params.surface);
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
