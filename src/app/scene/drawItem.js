/**
 * The one way the scene's builders draw (litScene, meshScene, sphereScene, showPass, gpgpuPass):
 * one draw item a builder, made once and written whole before each `scene.draw`, so that nothing
 * of one draw leaks into the next (a texture, a target, a cull state left by the last one) and no
 * frame allocates. The arguments are those of the renderer's own draw, in its order: a mesh in a
 * rect, by a program or by features (the feature table's variant), with its uniforms, state,
 * textures and target.
 */
import { DEFAULT_STATE } from '../../gl/renderer.js';

/** @type {import('../../gl/buffers.js').Mesh} */
const NOTHING = Object.freeze({ positions: new Float32Array(0) });

/**
 * @param {import('./scene.js').Scene} scene
 * @param {string} label  the item's name in "What this scene built" when a draw gives none
 */
export function createDrawItem(scene, label) {
  /** @type {import('./scene.js').Item} */
  const item = {
    mesh: NOTHING,
    features: undefined,
    program: undefined,
    uniforms: {},
    state: DEFAULT_STATE,
    textures: null,
    target: null,
    viewport: [0, 0, 1, 1],
    label,
  };
  return {
    /**
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {import('../../gl/renderer.js').Rect} rect
     * @param {import('../../shading/features.js').Features|import('../../gl/program.js').ProgramInfo} how
     *   a compiled program, or the features its variant is made from
     * @param {Record<string, any>} uniforms
     * @param {import('../../gl/renderer.js').DrawState} [state]
     * @param {Record<string, import('../../gl/renderer.js').TextureLike>|null} [textures]
     * @param {import('../../gl/renderer.js').Target|null} [target]  null: the canvas
     * @param {string} [name]  this draw's label
     */
    draw(
      mesh,
      rect,
      how,
      uniforms,
      state = DEFAULT_STATE,
      textures = null,
      target = null,
      name = label,
    ) {
      item.mesh = mesh;
      if ('program' in how) {
        item.program = /** @type {import('../../gl/program.js').ProgramInfo} */ (how);
        item.features = undefined;
      } else {
        item.features = /** @type {import('../../shading/features.js').Features} */ (how);
        item.program = undefined;
      }
      item.uniforms = uniforms;
      item.viewport = rect;
      item.state = state;
      item.textures = textures;
      item.target = target;
      item.label = name;
      scene.draw(item);
    },
  };
}
