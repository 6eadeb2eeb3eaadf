/**
 * Draw items for the geometry pages: meshes drawn per fragment (the "surface" shading of the
 * feature table) under one studio light, in one or more viewports with the page's camera, with
 * the features a view asks for (doubleSided, twoTone). Line segments (normals made visible) are
 * drawn in one flat colour ("unlit"), compiled only when a page draws lines.
 */
import { viewMatrices } from './viewports.js';
import { createDrawItem } from './drawItem.js';
import { UNLIT } from '../../shading/features.js';
import { DEFAULT_STATE, NO_CULL } from '../../gl/renderer.js';
import { createFrameUniforms, updateLight, oneLightValues } from '../../shading/frame.js';
import { STUDIO, copyPreset } from '../../shading/presets.js';

/** The default draw options, shared (no allocation per call). */
const NO_OPTIONS = Object.freeze({});
const CULLED = DEFAULT_STATE;
const UNCULLED = NO_CULL;
/**
 * Normals drawn as segments: face normals cyan, vertex normals yellow, both clear against the
 * orange surface.
 */
export const NORMAL_COLOURS = Object.freeze({ face: [0.3, 0.85, 1], vertex: [1, 0.92, 0.3] });
/** Back faces: a cool blue, so a flipped triangle stands out against the orange front. */
const BACK = { ambient: [0.05, 0.1, 0.25, 1], diffuse: [0.15, 0.35, 0.85, 1] };

/**
 * @param {import('../host/page.js').PageContext} ctx
 */
export function createMeshScene(ctx) {
  const { scene } = ctx;
  const preset = copyPreset(STUDIO);
  const u = createFrameUniforms(1);
  const back = { ambientProduct: new Float32Array(4), diffuseProduct: new Float32Array(4) };
  const values = {
    ...oneLightValues(u),
    backAmbientProduct: back.ambientProduct,
    backDiffuseProduct: back.diffuseProduct,
  };
  /** The surface's features, set in place per draw (the scene finds the program by value). */
  /** @type {import('../../shading/features.js').Features} */
  const surface = { shading: 'surface', doubleSided: false, twoTone: false };
  const lineValues = {
    modelViewMatrix: u.modelViewMatrix,
    projectionMatrix: u.projectionMatrix,
    color: new Float32Array(4),
  };
  const drawer = createDrawItem(scene, 'mesh');

  /** @type {import('./viewports.js').Rect} */
  const full = [0, 0, 0, 0];
  /** The whole canvas as a rect (the same array every time: no allocation per frame). */
  const fullRect = () => {
    full[2] = scene.width;
    full[3] = scene.height;
    return full;
  };
  return {
    light: preset.light,
    material: preset.material,
    model: u.model,
    /** Clear the whole canvas and set per-frame light values. */
    begin() {
      scene.clear();
      ctx.orbit.viewMatrix(u.view);
      updateLight(u, 0, preset.light, preset.material);
      for (let i = 0; i < 4; i++) {
        back.ambientProduct[i] = preset.light.ambient[i] * BACK.ambient[i];
        back.diffuseProduct[i] = preset.light.diffuse[i] * BACK.diffuse[i];
      }
      values.shininess = preset.material.shininess;
    },
    /**
     * begin() and one view over the whole canvas.
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {{ doubleSided?: boolean, twoTone?: boolean, label?: string }} [opts]
     */
    drawFull(mesh, opts = NO_OPTIONS) {
      this.begin();
      this.draw(mesh, fullRect(), opts);
    },
    fullRect,
    /**
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {{ doubleSided?: boolean, twoTone?: boolean, cull?: boolean, label?: string,
     *   model?: import('gl-matrix').mat4 }} [opts]
     */
    draw(mesh, rect, opts = NO_OPTIONS) {
      viewMatrices(u, rect, opts.model);
      surface.doubleSided = !!opts.doubleSided;
      surface.twoTone = !!opts.twoTone;
      const culled = opts.cull ?? !(opts.doubleSided || opts.twoTone);
      drawer.draw(
        mesh,
        rect,
        surface,
        values,
        culled ? CULLED : UNCULLED,
        null,
        null,
        opts.label ?? 'mesh',
      );
    },
    /**
     * Segments in one colour, in the same view and model transform as draw(); hidden where the
     * surface is in front of them. The segments are a lines mesh (`lines()`).
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {ArrayLike<number>} color  RGB
     * @param {{ model?: import('gl-matrix').mat4, label?: string }} [opts]
     */
    drawLines(mesh, rect, color, opts = NO_OPTIONS) {
      viewMatrices(u, rect, opts.model);
      lineValues.color[0] = color[0];
      lineValues.color[1] = color[1];
      lineValues.color[2] = color[2];
      lineValues.color[3] = 1;
      // (lines have no facing: culling leaves them alone)
      drawer.draw(mesh, rect, UNLIT, lineValues, CULLED, null, null, opts.label ?? 'lines');
    },
  };
}

/**
 * Line segments (6 floats each: two points) as a mesh of lines. Pure.
 * @param {Float32Array} segments
 * @returns {import('../../gl/buffers.js').Mesh}
 */
export function lines(segments) {
  return { positions: segments, primitive: 'lines' };
}
