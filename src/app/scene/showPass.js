/**
 * A render target (or any texture) on screen: one full-screen pass through shaders/buffers/
 * show.frag, shared by the buffers, float-buffers, images and render-to-texture pages. Its colour
 * times a gain, its depth raw or linearised (set `values.clipPlanes` and `values.range` first), or
 * |image − other| times the gain. One item and its records, made once: drawing allocates nothing.
 */
import { FULL_SCREEN_QUAD } from '../../geometry/quad.js';
import { FULL_SCREEN } from '../../gl/renderer.js';
import { createDrawItem } from './drawItem.js';

/** show.frag's modes. */
export const SHOW = Object.freeze({ COLOR: 0, RAW_DEPTH: 1, LINEAR_DEPTH: 2, DIFFERENCE: 3 });

/** @param {import('./scene.js').Scene} scene */
export function createShowPass(scene) {
  const values = {
    mode: 0,
    gain: 1,
    clipPlanes: new Float32Array(2),
    range: new Float32Array(2),
  };
  const none = /** @type {import('../../gl/renderer.js').TextureLike} */ (
    /** @type {unknown} */ (null)
  );
  const one = { image: none };
  const two = { image: none, other: none };
  const program = scene.programFiles('fullscreen.vert', 'buffers/show.frag');
  const drawer = createDrawItem(scene, 'full-screen quad');
  return {
    values,
    /**
     * @param {import('../../gl/renderer.js').TextureLike} image
     * @param {import('./viewports.js').Rect} rect  on the canvas
     * @param {number} [mode] @param {number} [gain]
     * @param {import('../../gl/renderer.js').TextureLike|null} [other]  the difference's other image
     */
    draw(image, rect, mode = SHOW.COLOR, gain = 1, other = null) {
      values.mode = mode;
      values.gain = gain;
      if (other) {
        two.image = image;
        two.other = other;
      } else one.image = image;
      drawer.draw(FULL_SCREEN_QUAD, rect, program, values, FULL_SCREEN, other ? two : one);
    },
  };
}
