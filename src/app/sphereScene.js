/**
 * The lecture's sphere (analytic normals, n = p) drawn by a list of one-light programs, one per
 * view of a cols x rows grid, same camera and light: the Blinn-Phong page (per vertex | per
 * fragment) and the corrected-shaders page (printed | corrected, twice). The sphere is rebuilt
 * when params.segments changes; out-of-range inputs are clamped with a message.
 */
import { createSphere } from '../geometry/sphere.js';
import { uploadMesh, drawMesh } from '../gl/buffers.js';
import { setUniforms } from '../gl/program.js';
import {
  createFrameUniforms,
  updateMatrices,
  updateLight,
  oneLightValues,
} from '../shading/frame.js';
import { clampModel } from './controls.js';
import { viewports } from './viewports.js';

/**
 * @param {import('./page.js').PageContext} ctx
 * @param {{ light: import('../shading/blinnPhong.js').Light, material: import('../shading/blinnPhong.js').Material,
 *   segments: number }} params
 * @param {import('../gl/program.js').ProgramInfo[]} programs  one per view, in reading order
 * @param {number} cols @param {number} rows
 * @param {() => void} [beforeDraw]  e.g. keep a panel in step
 */
export function createSphereScene(ctx, params, programs, cols, rows, beforeDraw) {
  const { gl } = ctx;
  const u = createFrameUniforms(1);
  // One uniform record for the whole session: the arrays are updated in place every frame.
  const values = oneLightValues(u);
  const lights = [params.light];
  /** @type {import('./viewports.js').Rect[]} */
  const rects = [];
  /** @type {import('../gl/buffers.js').GpuMesh|null} */
  let mesh = null;
  let built = -1;
  return {
    rects,
    draw() {
      if (Math.round(params.segments) !== built) {
        mesh?.dispose();
        built = Math.round(params.segments);
        mesh = uploadMesh(gl, createSphere({ segments: built, rings: Math.max(2, built >> 1) }), {
          attributes: ['positions', 'normals'],
        });
      }
      ctx.status(clampModel(lights, params.material), 'warn');
      beforeDraw?.();
      gl.enable(gl.DEPTH_TEST);
      gl.enable(gl.CULL_FACE);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.clearColor(0.06, 0.07, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      viewports(gl.drawingBufferWidth, gl.drawingBufferHeight, cols, rows, rects);
      ctx.orbit.viewMatrix(u.view);
      updateLight(u, 0, params.light, params.material);
      values.shininess = params.material.shininess;
      for (let i = 0; i < rects.length && i < programs.length; i++) {
        const r = rects[i];
        gl.viewport(r[0], r[1], r[2], r[3]);
        updateMatrices(u, r[2] / r[3]);
        gl.useProgram(programs[i].program);
        setUniforms(programs[i], values);
        drawMesh(gl, /** @type {import('../gl/buffers.js').GpuMesh} */ (mesh));
      }
    },
  };
}
