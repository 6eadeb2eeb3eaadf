/**
 * Renderer for the lights-and-materials pages: up to four lights (the shader is compiled for
 * exactly the number enabled, NUM_LIGHTS), shading per fragment (Phong) or per vertex (Gouraud;
 * flat is per vertex on a mesh with face normals, geometry/normals.js flatShaded), and small
 * markers at the point lights.
 * Everything per frame writes into arrays made once.
 */
import { mat4 } from 'gl-matrix';
import { viewMatrices } from './viewports.js';
import { createDrawItem } from './drawItem.js';
import { createFrameUniforms, updateLight } from '../../shading/frame.js';
import { createSphere } from '../../geometry/sphere.js';
import { MAX_LIGHTS, UNLIT } from '../../shading/features.js';
import { DEFAULT_STATE, NO_CULL } from '../../gl/renderer.js';

/**
 * @typedef {{ model?: mat4, doubleSided?: boolean, target?: import('../../gl/renderer.js').Target|null,
 *   label?: string, state?: import('../../gl/renderer.js').DrawState, near?: number, far?: number,
 *   color?: ArrayLike<number>, map?: import('../../gl/renderer.js').TextureLike,
 *   mapRepeat?: number, mediump?: boolean,
 *   patchNormals?: import('../../gl/renderer.js').TextureLike & { height: number } }} DrawOptions
 *   state: in place of the cull state doubleSided gives (a stencil pass); near, far: the
 *   clipping planes; color: the unlit colour; map: a texture on the ambient and diffuse colour
 *   (Phong only: USE_MAP), repeated mapRepeat times across the uvs; mediump: a phone's fp16
 *   mediump emulated (Phong only, not with a map: EMULATE_MEDIUMP); patchNormals: the mesh's patches' control points
 *   (patchControl.js), the normal evaluated per fragment from them (Phong only, not
 *   with a map or mediump: PATCH_NORMALS; the mesh carries patchCoords)
 */
/** The default draw options, shared (no allocation per call). */
const NO_OPTIONS = Object.freeze({});
const UNLIT_COLOR = [0.7, 0.7, 0.7, 1];
const CULLED = DEFAULT_STATE;
const UNCULLED = NO_CULL;
/**
 * @param {import('../host/page.js').PageContext} ctx
 */
export function createLitScene(ctx) {
  const { scene } = ctx;
  const u = createFrameUniforms(MAX_LIGHTS);
  const packed = {
    lightPosition: new Float32Array(4 * MAX_LIGHTS),
    ambientProduct: new Float32Array(4 * MAX_LIGHTS),
    diffuseProduct: new Float32Array(4 * MAX_LIGHTS),
    specularProduct: new Float32Array(4 * MAX_LIGHTS),
    attenuation: new Float32Array(3 * MAX_LIGHTS),
  };
  const values = {
    modelViewMatrix: u.modelViewMatrix,
    projectionMatrix: u.projectionMatrix,
    modelViewProjectionMatrix: u.modelViewProjectionMatrix,
    normalMatrix: u.normalMatrix,
    ...packed,
    shininess: 0,
    mapRepeat: new Float32Array([1, 1]),
    patchCount: 1,
  };
  /** The texture record of a textured draw (updated in place). */
  const mapTextures = {
    map: /** @type {import('../../gl/renderer.js').TextureLike} */ (/** @type {unknown} */ (null)),
  };
  /** The texture record of a draw with per-fragment patch normals (updated in place). */
  const patchTextures = {
    patchControl: /** @type {import('../../gl/renderer.js').TextureLike} */ (
      /** @type {unknown} */ (null)
    ),
  };
  /**
   * The lit items' features, one record set in place per draw (the scene finds the program by
   * its value, shading/features.js featureCode). Per vertex carries no per-fragment feature. No
   * mesh takes the dense path (FRAGMENT_POSITION): measured (npm run bench) it never pays on the
   * software renderers and costs up to 2 levels on llvmpipe; the feature stays for the bench.
   * @type {import('../../shading/features.js').Features}
   */
  const lit = {
    shading: 'phong',
    lights: 1,
    attenuated: false,
    ambientAttenuated: false,
    doubleSided: false,
    texture: false,
    mediump: false,
    patchNormals: false,
  };
  const features = (
    /** @type {'phong'|'gouraud'} */ mode,
    /** @type {number} */ n,
    doubleSided = false,
    texture = false,
    mediump = false,
    patchNormals = false,
  ) => {
    const perFragment = mode === 'phong';
    lit.shading = mode;
    lit.lights = n;
    lit.attenuated = attenuated;
    // The ambient term's attenuation matters only where there is attenuation.
    lit.ambientAttenuated = attenuated && ambientAttenuation;
    lit.doubleSided = perFragment && doubleSided;
    lit.texture = perFragment && texture;
    lit.mediump = perFragment && mediump;
    lit.patchNormals = perFragment && patchNormals;
    return lit;
  };
  const marker = createSphere({ radius: 0.06, segments: 12, rings: 6 });
  const markerModel = mat4.create();
  const markerValues = {
    modelViewMatrix: mat4.create(),
    projectionMatrix: u.projectionMatrix,
    color: new Float32Array(4),
  };
  const drawer = createDrawItem(scene, 'mesh');
  let count = 1;
  /** Whether any enabled point light attenuates (else the shader leaves attenuation out). */
  let attenuated = false;
  /** Whether attenuation applies to the ambient term too (classic OpenGL), set by the page. */
  let ambientAttenuation = false;

  return {
    u,
    get count() {
      return count;
    },
    /** Attenuate the ambient term too (classic OpenGL) or not (the lecture's text, Angel). */
    set ambientAttenuated(/** @type {boolean} */ v) {
      ambientAttenuation = !!v;
    },
    /**
     * Per frame: camera, and the enabled lights' products packed into the uniform arrays.
     * @param {Array<import('../../shading/blinnPhong.js').Light & { enabled: boolean }>} lights
     * @param {import('../../shading/blinnPhong.js').Material} material
     */
    begin(lights, material) {
      ctx.orbit.viewMatrix(u.view);
      count = 0;
      attenuated = false;
      for (let i = 0; i < lights.length && i < MAX_LIGHTS; i++) {
        if (!lights[i].enabled) continue;
        const a = lights[i].attenuation;
        if (lights[i].position[3] !== 0 && (a[0] !== 1 || a[1] !== 0 || a[2] !== 0))
          attenuated = true;
        const t = updateLight(u, count, lights[i], material);
        packed.lightPosition.set(t.position, count * 4);
        packed.ambientProduct.set(t.ambientProduct, count * 4);
        packed.diffuseProduct.set(t.diffuseProduct, count * 4);
        packed.specularProduct.set(t.specularProduct, count * 4);
        packed.attenuation.set(t.attenuation, count * 3);
        count++;
      }
      values.shininess = material.shininess;
    },
    /**
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {'phong'|'gouraud'} mode
     * @param {DrawOptions} [opts]
     */
    draw(mesh, rect, mode, opts = NO_OPTIONS) {
      viewMatrices(u, rect, opts.model, opts.near, opts.far);
      if (count === 0) {
        scene.keep(mesh); // no light: nothing but the background, and the mesh stays uploaded
        return;
      }
      const doubleSided = !!opts.doubleSided;
      // Per-vertex lighting cannot turn the normal per fragment: double-sided is the cull state
      // alone there.
      const textured = mode === 'phong' && !!opts.map;
      const mediump = mode === 'phong' && !textured && !!opts.mediump;
      const patched = mode === 'phong' && !textured && !mediump && !!opts.patchNormals;
      const how = features(
        mode,
        count,
        mode === 'phong' && doubleSided,
        textured,
        mediump,
        patched,
      );
      if (textured) {
        mapTextures.map = /** @type {import('../../gl/renderer.js').TextureLike} */ (opts.map);
        values.mapRepeat[0] = values.mapRepeat[1] = opts.mapRepeat ?? 1;
      }
      if (patched && opts.patchNormals) {
        patchTextures.patchControl = opts.patchNormals;
        values.patchCount = opts.patchNormals.height;
      }
      drawer.draw(
        mesh,
        rect,
        how,
        values,
        opts.state ?? (doubleSided ? UNCULLED : CULLED),
        textured ? mapTextures : patched ? patchTextures : null,
        opts.target ?? null,
        opts.label ?? 'mesh',
      );
    },
    /**
     * The mesh with no lighting and no varyings (one flat colour): the floor a shaded frame is
     * measured against (what rasterising the mesh costs before any shading).
     * @param {import('../../gl/buffers.js').Mesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {DrawOptions} [opts]
     */
    drawUnlit(mesh, rect, opts = NO_OPTIONS) {
      viewMatrices(u, rect, opts.model, opts.near, opts.far);
      mat4.copy(markerValues.modelViewMatrix, u.modelViewMatrix);
      markerValues.color.set(opts.color ?? UNLIT_COLOR);
      drawer.draw(
        mesh,
        rect,
        UNLIT,
        markerValues,
        opts.state ?? (opts.doubleSided ? UNCULLED : CULLED),
        null,
        opts.target ?? null,
        opts.label ?? 'mesh',
      );
    },
    /**
     * Small spheres at the enabled point lights, in their diffuse colour.
     * @param {Array<import('../../shading/blinnPhong.js').Light & { enabled: boolean }>} lights
     * @param {import('./viewports.js').Rect} rect
     */
    drawMarkers(lights, rect) {
      for (let i = 0; i < lights.length; i++) {
        const l = lights[i];
        if (!l.enabled || l.position[3] === 0) continue;
        mat4.fromTranslation(markerModel, /** @type {any} */ (l.position));
        mat4.multiply(markerValues.modelViewMatrix, u.view, markerModel);
        for (let k = 0; k < 3; k++) markerValues.color[k] = Math.min(1, 0.3 + l.diffuse[k]);
        // Closed spheres: culled.
        drawer.draw(marker, rect, UNLIT, markerValues, CULLED, null, null, 'light markers');
      }
    },
  };
}
