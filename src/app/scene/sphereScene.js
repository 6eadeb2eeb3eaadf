/**
 * The lecture's sphere (analytic normals, n = p) drawn by a list of one-light programs, one per
 * view of a cols x rows grid, same camera and light: the Blinn-Phong page (per vertex | per
 * fragment) and the corrected-shaders page (printed | corrected, twice). The sphere is rebuilt
 * when params.segments changes; out-of-range inputs are clamped with a message.
 *
 * With `clipped()` true, the views are rendered unclamped into a float target and shown through
 * shaders/clipped.frag, which stripes every pixel where a channel passes 1 (what the canvas
 * clamps away). Off, they are drawn straight into the canvas.
 */
import { FULL_SCREEN_QUAD } from '../../geometry/quad.js';
import { FULL_SCREEN } from '../../gl/renderer.js';
import { createSphere } from '../../geometry/sphere.js';
import {
  createFrameUniforms,
  updateMatrices,
  updateLight,
  oneLightValues,
} from '../../shading/frame.js';
import { clampModel } from '../panel/controls.js';
import { createViews } from './viewports.js';
import { createDrawItem } from './drawItem.js';

/**
 * @param {import('../host/page.js').PageContext} ctx
 * @param {{ light: import('../../shading/blinnPhong.js').Light, material: import('../../shading/blinnPhong.js').Material,
 *   segments: number }} params
 * @param {import('../../gl/program.js').ProgramInfo[]} programs  one per view, in reading order
 * @param {number} cols @param {number} rows
 * @param {import('../ui/i18n.js').Msg[]} names  the views' labels
 * @param {() => void} [beforeDraw]  e.g. keep a panel in step
 * @param {() => boolean} [clipped]  show where a channel clips
 */
export function createSphereScene(
  ctx,
  params,
  programs,
  cols,
  rows,
  names,
  beforeDraw,
  clipped = () => false,
) {
  const { scene } = ctx;
  const u = createFrameUniforms(1);
  // One uniform record for the whole session: the arrays are updated in place every frame.
  const values = oneLightValues(u);
  const lights = [params.light];
  const views = createViews(ctx, cols, rows, names);
  /** @type {import('../../gl/buffers.js').Mesh} */
  let mesh = { positions: new Float32Array(0) };
  let built = -1;
  const drawer = createDrawItem(scene, 'sphere');
  /** The overlay pass: the unclamped frame, striped where it clips, onto the canvas. */
  /** @type {Record<string, import('../../gl/renderer.js').TextureLike>} */
  const clipTextures = {};
  const clip = createDrawItem(scene, 'full-screen quad');
  /** @type {import('../../gl/program.js').ProgramInfo|undefined} */
  let clipProgram;
  const clipValues = {};
  /** @type {import('./viewports.js').Rect} */
  const whole = [0, 0, 1, 1];
  return {
    draw() {
      if (Math.round(params.segments) !== built) {
        built = Math.round(params.segments);
        mesh = createSphere({ segments: built, rings: Math.max(2, built >> 1) });
      }
      ctx.status(clampModel(lights, params.material), 'warn');
      beforeDraw?.();
      scene.clear();
      const rects = views.layout();
      ctx.orbit.viewMatrix(u.view);
      updateLight(u, 0, params.light, params.material);
      values.shininess = params.material.shininess;
      const overlay = clipped();
      /** @type {import('../../gl/renderer.js').Target|null} */
      let target = null;
      if (overlay) {
        target = scene.target('unclamped', scene.width, scene.height, { float: true });
        scene.clear(target);
      } else scene.dropTarget('unclamped');
      for (let i = 0; i < rects.length && i < programs.length; i++) {
        const r = rects[i];
        updateMatrices(u, r[2] / r[3]);
        drawer.draw(mesh, r, programs[i], values, undefined, null, target);
      }
      if (target) {
        clipProgram ??= scene.programFiles('fullscreen.vert', 'clipped.frag');
        clipTextures.image = target;
        whole[2] = scene.width;
        whole[3] = scene.height;
        clip.draw(FULL_SCREEN_QUAD, whole, clipProgram, clipValues, FULL_SCREEN, clipTextures);
      }
      views.place();
    },
  };
}
