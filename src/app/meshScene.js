/**
 * A small renderer for the geometry pages: meshes drawn per fragment (shaders/phong.vert +
 * shaders/surface.frag) under one studio light, in one or more viewports with the page's camera.
 * The features a scene asks for become #defines (DOUBLE_SIDED, TWO_TONE); each variant compiles once.
 * Line segments (normals made visible) are drawn in one flat colour (shaders/unlit.*), compiled
 * only when a page draws lines.
 */
import { uploadMesh, drawMesh } from '../gl/buffers.js';
import { setUniforms } from '../gl/program.js';
import { requireProgram } from './programs.js';
import { setView } from './viewports.js';
import { createFrameUniforms, updateLight, oneLightValues } from '../shading/frame.js';
import { STUDIO, copyPreset } from '../shading/presets.js';

/** The default draw options, shared (no allocation per call). */
const NO_OPTIONS = Object.freeze({});
/**
 * Normals drawn as segments: face normals cyan, vertex normals yellow, both clear against the
 * orange surface.
 */
export const NORMAL_COLOURS = Object.freeze({ face: [0.3, 0.85, 1], vertex: [1, 0.92, 0.3] });
/** Back faces: a cool blue, so a flipped triangle stands out against the orange front. */
const BACK = { ambient: [0.05, 0.1, 0.25, 1], diffuse: [0.15, 0.35, 0.85, 1] };

/**
 * @param {import('./page.js').PageContext} ctx
 */
export function createMeshScene(ctx) {
  const { gl } = ctx;
  const preset = copyPreset(STUDIO);
  const u = createFrameUniforms(1);
  const back = { ambientProduct: new Float32Array(4), diffuseProduct: new Float32Array(4) };
  const values = {
    ...oneLightValues(u),
    backAmbientProduct: back.ambientProduct,
    backDiffuseProduct: back.diffuseProduct,
  };

  /** @type {import('../gl/program.js').ProgramInfo[]} one per feature combination, compiled once */
  const variants = [];
  /** @param {{ doubleSided?: boolean, twoTone?: boolean }} f */
  const program = (f) => {
    const key = (f.doubleSided ? 1 : 0) | (f.twoTone ? 2 : 0);
    return (variants[key] ??= requireProgram(gl, 'phong.vert', 'surface.frag', {
      defines: { DOUBLE_SIDED: !!f.doubleSided, TWO_TONE: !!f.twoTone },
    }));
  };

  /** @type {import('../gl/program.js').ProgramInfo|null} */
  let unlit = null;
  const lineValues = {
    modelViewMatrix: u.modelViewMatrix,
    projectionMatrix: u.projectionMatrix,
    color: new Float32Array(4),
  };

  /** @type {import('./viewports.js').Rect} */
  const full = [0, 0, 0, 0];
  /** The whole canvas as a rect (the same array every time: no allocation per frame). */
  const fullRect = () => {
    full[2] = gl.drawingBufferWidth;
    full[3] = gl.drawingBufferHeight;
    return full;
  };
  return {
    light: preset.light,
    material: preset.material,
    model: u.model,
    /** @param {import('../gl/buffers.js').Mesh} mesh */
    upload(mesh) {
      return uploadMesh(gl, mesh, { attributes: ['positions', 'normals'] });
    },
    /** Clear the whole canvas and set per-frame light values. */
    begin() {
      gl.bindVertexArray(null);
      gl.enable(gl.DEPTH_TEST);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.clearColor(0.06, 0.07, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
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
     * @param {import('../gl/buffers.js').GpuMesh} gpu
     * @param {{ doubleSided?: boolean, twoTone?: boolean }} [opts]
     */
    drawFull(gpu, opts = NO_OPTIONS) {
      this.begin();
      this.draw(gpu, fullRect(), opts);
    },
    fullRect,
    /**
     * @param {import('../gl/buffers.js').GpuMesh} gpu
     * @param {import('./viewports.js').Rect} rect
     * @param {{ doubleSided?: boolean, twoTone?: boolean, cull?: boolean, model?: import('gl-matrix').mat4 }} [opts]
     */
    draw(gpu, rect, opts = NO_OPTIONS) {
      setView(gl, u, rect, opts.model);
      if (opts.cull ?? !(opts.doubleSided || opts.twoTone)) gl.enable(gl.CULL_FACE);
      else gl.disable(gl.CULL_FACE);
      const p = program(opts);
      gl.useProgram(p.program);
      setUniforms(p, values);
      drawMesh(gl, gpu);
    },
    /**
     * Line segments (6 floats each: two points) for drawLines.
     * @param {Float32Array} segments
     */
    uploadLines(segments) {
      return uploadMesh(gl, { positions: segments }, { attributes: ['positions'], mode: gl.LINES });
    },
    /**
     * Segments in one colour, in the same view and model transform as draw(); hidden where the
     * surface is in front of them.
     * @param {import('../gl/buffers.js').GpuMesh} gpu
     * @param {import('./viewports.js').Rect} rect
     * @param {ArrayLike<number>} color  RGB
     * @param {{ model?: import('gl-matrix').mat4 }} [opts]
     */
    drawLines(gpu, rect, color, opts = NO_OPTIONS) {
      setView(gl, u, rect, opts.model);
      unlit ??= requireProgram(gl, 'unlit.vert', 'unlit.frag');
      gl.useProgram(unlit.program);
      lineValues.color[0] = color[0];
      lineValues.color[1] = color[1];
      lineValues.color[2] = color[2];
      lineValues.color[3] = 1;
      setUniforms(unlit, lineValues);
      drawMesh(gl, gpu);
    },
  };
}
