/**
 * Renderer for the lights-and-materials pages: up to four lights (the shader is compiled for
 * exactly the number enabled, NUM_LIGHTS), shading per fragment (Phong), per vertex (Gouraud) or
 * flat (a mesh with face normals drawn per fragment), and small markers at the point lights.
 * Everything per frame writes into arrays made once.
 */
import { mat4 } from 'gl-matrix';
import { drawMesh, uploadMesh } from '../gl/buffers.js';
import { setUniforms } from '../gl/program.js';
import { requireProgram } from './programs.js';
import { setView } from './viewports.js';
import { createFrameUniforms, updateLight } from '../shading/frame.js';
import { createSphere } from '../geometry/sphere.js';

export const MAX_LIGHTS = 4;
/** Above this many triangles a mesh counts as dense: FRAGMENT_POSITION (see lights-phong.vert). */
export const DENSE_TRIANGLES = 100000;

/**
 * The #defines of a lit program: exactly the lights in use, and only the features needed.
 * @param {{ lights: number, attenuated: boolean, doubleSided?: boolean, dense?: boolean }} f
 */
export function litFeatures({ lights, attenuated, doubleSided = false, dense = false }) {
  return {
    NUM_LIGHTS: lights,
    NO_ATTENUATION: !attenuated,
    DOUBLE_SIDED: doubleSided,
    FRAGMENT_POSITION: dense,
  };
}

/** The default draw options, shared (no allocation per call). */
const NO_OPTIONS = Object.freeze({});
const UNLIT_COLOR = [0.7, 0.7, 0.7, 1];
/**
 * @param {import('./page.js').PageContext} ctx
 */
export function createLitScene(ctx) {
  const { gl } = ctx;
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
    inverseProjectionMatrix: mat4.create(),
    viewport: new Float32Array(4),
  };
  const inverseProjection = values.inverseProjectionMatrix;
  const viewport = values.viewport;
  /** @type {Map<number, import('../gl/program.js').ProgramInfo>} variants, compiled once each */
  const programs = new Map();
  const program = (
    /** @type {'phong'|'gouraud'} */ mode,
    /** @type {number} */ n,
    doubleSided = false,
    dense = false,
  ) => {
    const key =
      (mode === 'gouraud' ? 1 : 0) +
      2 * (doubleSided ? 1 : 0) +
      4 * (attenuated ? 1 : 0) +
      8 * (dense ? 1 : 0) +
      16 * n;
    let p = programs.get(key);
    if (!p) {
      p =
        mode === 'gouraud'
          ? requireProgram(gl, 'lights-gouraud.vert', 'gouraud.frag', {
              defines: litFeatures({ lights: n, attenuated }),
            })
          : requireProgram(gl, 'lights-phong.vert', 'lights-phong.frag', {
              defines: litFeatures({ lights: n, attenuated, doubleSided, dense }),
            });
      programs.set(key, p);
    }
    return p;
  };
  const marker = uploadMesh(gl, createSphere({ radius: 0.06, segments: 12, rings: 6 }), {
    attributes: ['positions'],
  });
  const unlit = requireProgram(gl, 'unlit.vert', 'unlit.frag');
  const markerModel = mat4.create();
  const markerValues = {
    modelViewMatrix: mat4.create(),
    projectionMatrix: u.projectionMatrix,
    color: new Float32Array(4),
  };
  let count = 1;
  /** Whether any enabled point light attenuates (else the shader leaves attenuation out). */
  let attenuated = false;

  return {
    u,
    get count() {
      return count;
    },
    /**
     * Per frame: camera, and the enabled lights' products packed into the uniform arrays.
     * @param {Array<import('../shading/blinnPhong.js').Light & { enabled: boolean }>} lights
     * @param {import('../shading/blinnPhong.js').Material} material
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
     * @param {import('../gl/buffers.js').GpuMesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {'phong'|'gouraud'} mode
     * @param {{ model?: mat4, doubleSided?: boolean }} [opts]
     */
    draw(mesh, rect, mode, opts = NO_OPTIONS) {
      setView(gl, u, rect, opts.model);
      if (count === 0) return; // no light: nothing but the background
      const dense = mode === 'phong' && mesh.count / 3 > DENSE_TRIANGLES;
      const p = program(mode, count, !!opts.doubleSided, dense);
      if (dense) {
        mat4.invert(inverseProjection, u.projectionMatrix);
        viewport[0] = rect[0];
        viewport[1] = rect[1];
        viewport[2] = rect[2];
        viewport[3] = rect[3];
      }
      if (opts.doubleSided) gl.disable(gl.CULL_FACE);
      else gl.enable(gl.CULL_FACE);
      gl.useProgram(p.program);
      setUniforms(p, values);
      drawMesh(gl, mesh);
    },
    /**
     * The mesh with no lighting and no varyings (one flat colour): the floor a shaded frame is
     * measured against (what rasterising the mesh costs before any shading).
     * @param {import('../gl/buffers.js').GpuMesh} mesh
     * @param {import('./viewports.js').Rect} rect
     * @param {{ model?: mat4, doubleSided?: boolean }} [opts]
     */
    drawUnlit(mesh, rect, opts = NO_OPTIONS) {
      setView(gl, u, rect, opts.model);
      if (opts.doubleSided) gl.disable(gl.CULL_FACE);
      else gl.enable(gl.CULL_FACE);
      gl.useProgram(unlit.program);
      mat4.copy(markerValues.modelViewMatrix, u.modelViewMatrix);
      markerValues.color.set(UNLIT_COLOR);
      setUniforms(unlit, markerValues);
      drawMesh(gl, mesh);
    },
    /**
     * Small spheres at the enabled point lights, in their diffuse colour.
     * @param {Array<import('../shading/blinnPhong.js').Light & { enabled: boolean }>} lights
     * @param {import('./viewports.js').Rect} rect
     */
    drawMarkers(lights, rect) {
      gl.viewport(rect[0], rect[1], rect[2], rect[3]);
      gl.useProgram(unlit.program);
      for (const l of lights) {
        if (!l.enabled || l.position[3] === 0) continue;
        mat4.fromTranslation(markerModel, /** @type {any} */ (l.position));
        mat4.multiply(markerValues.modelViewMatrix, u.view, markerModel);
        for (let k = 0; k < 3; k++) markerValues.color[k] = Math.min(1, 0.3 + l.diffuse[k]);
        setUniforms(unlit, markerValues);
        drawMesh(gl, marker);
      }
    },
  };
}
