/**
 * Test scene for "shader vs reference": a flat grid in eye space (z = -2) under an orthographic
 * camera, whose vertices sit exactly on pixel centres, with a normal field that is an affine
 * function of position. N, L = light - P and E = -P are then affine, so the rasteriser interpolates
 * them exactly and the JS reference can be evaluated at any pixel centre (per fragment) or at the
 * vertices (per vertex). Drawn with the lecture's shaders (shaders/gouraud.*, shaders/phong.*) or
 * with the app's lit shaders (shaders/lit.*), the variant chosen by the feature table itself
 * (programFor): several lights in the uniform arrays, a model-view that is not the identity (the
 * grid is laid out in eye space and carried back to model space, so the shader's matrices have to
 * bring it there), back faces (the triangles wound the other way), and a Bézier patch's normal
 * (PATCH_NORMALS: the control points in a float texture, each vertex's (u, v, k) an affine
 * function of position, so that the fragment's (u, v) is exact too).
 */
import { mat3, mat4, vec3 } from 'gl-matrix';
import { createContext } from '/src/gl/context.js';
import { uploadMesh, drawMesh } from '/src/gl/buffers.js';
import { setUniforms } from '/src/gl/program.js';
import { requireProgram } from '/src/app/scene/programs.js';
import { programFor } from '/src/shading/features.js';

export const SIZE = 64;
export const STEP = 3;

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('c'));
const gl = createContext(canvas, { preserveDrawingBuffer: true });

/** Pixel centre -> eye coordinate, for a SIZE x SIZE target covering [-1, 1]. */
const coord = (/** @type {number} */ i) => ((i + 0.5) / SIZE) * 2 - 1;

/**
 * @typedef {{ position: number[], ambientProduct: number[], diffuseProduct: number[],
 *   specularProduct: number[], attenuation: number[] }} ProbeLight
 * @typedef {{ points: number[], rows: number, index: number, uv: number[] }} ProbePatch
 *   points: the patch's 16 control points (row i, column j at 4 i + j; xyz, model space); rows:
 *   how many patches the texture holds (the others filled with another surface); index: the row
 *   it sits in; uv: (u, v) = (uv[0] x + uv[1] y + uv[2], uv[3] x + uv[4] y + uv[5]) at eye (x, y)
 */

/**
 * @param {number[]} field 9 numbers: N = (a x + b y + c, d x + e y + f, g x + h y + k)
 * @param {{ modelView?: mat4|null, back?: boolean, patch?: ProbePatch|null }} [opts]
 *   modelView: the eye-space grid carried to model space by its inverse (and the normals by the
 *   normal matrix's); back: every triangle wound clockwise (a back face); patch: each vertex's
 *   (u, v, k)
 */
function gridMesh(field, { modelView = null, back = false, patch = null } = {}) {
  const ids = [];
  for (let i = 0; i < SIZE; i += STEP) ids.push(i);
  const n = ids.length;
  const positions = new Float32Array(n * n * 3);
  const normals = new Float32Array(n * n * 3);
  const patchCoords = patch ? new Float32Array(n * n * 3) : null;
  const toModel = modelView ? mat4.invert(mat4.create(), modelView) : null;
  const normalToModel = modelView
    ? mat3.invert(
        mat3.create(),
        /** @type {mat3} */ (mat3.normalFromMat4(mat3.create(), modelView)),
      )
    : null;
  const p = vec3.create();
  const nv = vec3.create();
  let k = 0;
  for (const j of ids) {
    for (const i of ids) {
      const x = coord(i);
      const y = coord(j);
      vec3.set(p, x, y, -2);
      vec3.set(
        nv,
        field[0] * x + field[1] * y + field[2],
        field[3] * x + field[4] * y + field[5],
        field[6] * x + field[7] * y + field[8],
      );
      if (toModel && normalToModel) {
        vec3.transformMat4(p, p, toModel);
        vec3.transformMat3(nv, nv, normalToModel);
      }
      positions.set(p, k * 3);
      normals.set(nv, k * 3);
      if (patchCoords && patch) {
        const w = patch.uv;
        patchCoords.set(
          [w[0] * x + w[1] * y + w[2], w[3] * x + w[4] * y + w[5], patch.index],
          k * 3,
        );
      }
      k++;
    }
  }
  const indices = [];
  for (let r = 0; r < n - 1; r++) {
    for (let c = 0; c < n - 1; c++) {
      const a = r * n + c;
      if (back) indices.push(a, a + n + 1, a + 1, a, a + n, a + n + 1);
      else indices.push(a, a + 1, a + n + 1, a, a + n + 1, a + n);
    }
  }
  return {
    positions,
    normals,
    ...(patchCoords ? { patchCoords } : {}),
    indices: Uint16Array.from(indices),
  };
}

/**
 * The patch texture lit.frag's PATCH_NORMALS reads: RGBA32F, 16 texels a row, one row a patch,
 * sampled nearest. The rows other than `index` hold a tilted plane: a wrong row would show.
 * @param {ProbePatch} patch
 */
function patchTexture(patch) {
  const data = new Float32Array(16 * patch.rows * 4);
  for (let r = 0; r < patch.rows; r++)
    for (let c = 0; c < 16; c++) {
      const i = c >> 2;
      const j = c & 3;
      const pt = r === patch.index ? patch.points.slice(c * 3, c * 3 + 3) : [j, 0.5 * i, i - j];
      data.set([pt[0], pt[1], pt[2], 1], (r * 16 + c) * 4);
    }
  const t = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 16, patch.rows, 0, gl.RGBA, gl.FLOAT, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return t;
}

/** The lights' terms packed as lit_lights.glsl's uniform arrays. @param {ProbeLight[]} lights */
function pack(lights) {
  /** @type {Record<string, number[]>} */
  const out = {
    lightPosition: [],
    ambientProduct: [],
    diffuseProduct: [],
    specularProduct: [],
    attenuation: [],
  };
  for (const l of lights) {
    out.lightPosition.push(...l.position);
    out.ambientProduct.push(...l.ambientProduct);
    out.diffuseProduct.push(...l.diffuseProduct);
    out.specularProduct.push(...l.specularProduct);
    out.attenuation.push(...l.attenuation);
  }
  return out;
}

/**
 * @param {{ shader?: 'gouraud'|'phong', features?: import('/src/shading/features.js').Features,
 *   field: number[], shininess: number, ambientAttenuated?: boolean, half?: boolean,
 *   light?: ProbeLight, lights?: ProbeLight[], modelView?: number[], back?: boolean,
 *   backAmbientProduct?: number[], backDiffuseProduct?: number[], patch?: ProbePatch }} spec
 *   shader: the lecture's pair, one light (`light`); features: the lit pair's variant for these
 *   features (programFor), `lights` in its arrays
 */
window.runProbe = (spec) => {
  let info;
  let attributes = ['positions', 'normals'];
  /** @type {Record<string, number|boolean>} */
  let defines;
  if (spec.features) {
    const p = programFor(spec.features);
    info = requireProgram(gl, p.vertex, p.fragment, { defines: p.defines });
    attributes = p.attributes;
    defines = p.defines;
  } else {
    defines = { ATTENUATE_AMBIENT: !!spec.ambientAttenuated, EMULATE_MEDIUMP: !!spec.half };
    info = requireProgram(gl, `${spec.shader}.vert`, `${spec.shader}.frag`, { defines });
  }
  const modelView = spec.modelView
    ? mat4.clone(/** @type {any} */ (spec.modelView))
    : mat4.create();
  const mesh = uploadMesh(
    gl,
    gridMesh(spec.field, {
      modelView: spec.modelView ? modelView : null,
      back: !!spec.back,
      patch: spec.patch ?? null,
    }),
    { attributes },
  );
  const texture = spec.patch ? patchTexture(spec.patch) : null;
  const projection = mat4.ortho(mat4.create(), -1, 1, -1, 1, 0.1, 10);
  gl.viewport(0, 0, SIZE, SIZE);
  gl.disable(gl.CULL_FACE);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.useProgram(info.program);
  setUniforms(info, {
    modelViewMatrix: modelView,
    projectionMatrix: projection,
    modelViewProjectionMatrix: mat4.multiply(mat4.create(), projection, modelView),
    normalMatrix: mat3.normalFromMat4(mat3.create(), modelView),
    ...(spec.lights ? pack(spec.lights) : { ...spec.light, lightPosition: spec.light?.position }),
    ...(spec.backAmbientProduct
      ? {
          backAmbientProduct: spec.backAmbientProduct,
          backDiffuseProduct: spec.backDiffuseProduct,
        }
      : {}),
    ...(spec.patch ? { patchControl: 0, patchCount: spec.patch.rows } : {}),
    shininess: spec.shininess,
  });
  drawMesh(gl, mesh);
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  mesh.dispose();
  if (texture) gl.deleteTexture(texture);
  return {
    pixels: Array.from(px),
    error: gl.getError(),
    size: SIZE,
    step: STEP,
    defines,
    uniforms: Object.fromEntries([...info.uniforms].map(([name, u]) => [name, u.size])),
  };
};
window.probeReady = true;
