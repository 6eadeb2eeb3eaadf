/**
 * The teapot's control points as the texture litScene's DrawOptions.patchNormals reads: RGBA32F,
 * one patch a row, sampled nearest at texel centres (the shader fetches, never filters). A module
 * of its own, so that the pages that light other meshes do not ship the teapot.
 */
import { patchControlTexels } from '../../geometry/teapot.js';

/** @param {import('./scene.js').Scene} scene */
export function patchControlTexture(scene) {
  const texture = scene.floatTexture(patchControlTexels(), 'teapot control points');
  scene.setSampling(texture, { filter: 'nearest', wrap: 'clamp' });
  return texture;
}
