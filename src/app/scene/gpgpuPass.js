/**
 * The GPGPU pass of the render-to-texture page, as a scene helper the page and the benchmark
 * share: shaders/rtt/gpgpu.frag over a size × size RGBA32F target (the lecture's Blinn-Phong for
 * every pixel's inputs, src/shading/gpgpu.js), and its read-back.
 */
import { FULL_SCREEN_QUAD } from '../../geometry/quad.js';
import { FULL_SCREEN } from '../../gl/renderer.js';
import { GPGPU_TERMS } from '../../shading/gpgpu.js';
import { createDrawItem } from './drawItem.js';

/**
 * @param {import('./scene.js').Scene} scene @param {number} size  a multiple of 4
 */
export function createGpgpuPass(scene, size) {
  const values = {
    resolution: new Float32Array([size, size]),
    ambientProduct: new Float32Array(GPGPU_TERMS.ambientProduct),
    diffuseProduct: new Float32Array(GPGPU_TERMS.diffuseProduct),
    specularProduct: new Float32Array(GPGPU_TERMS.specularProduct),
  };
  const program = scene.programFiles('fullscreen3.vert', 'rtt/gpgpu.frag');
  const drawer = createDrawItem(scene, 'full-screen quad');
  const out = new Float32Array(size * size * 4);
  /** @type {[number, number, number, number]} */
  const rect = [0, 0, size, size];
  const options = Object.freeze({
    color: /** @type {const} */ ('rgba32f'),
    depth: /** @type {const} */ ('none'),
  });
  const target = () => scene.target('gpgpu', size, size, options);
  return {
    /** The float target the grid is in (made on first use). */
    target,
    /** Evaluate the grid and read it back (the read-back waits for the GPU). */
    run() {
      const t = target();
      drawer.draw(FULL_SCREEN_QUAD, rect, program, values, FULL_SCREEN, null, t);
      return scene.read(t, rect, out);
    },
  };
}
