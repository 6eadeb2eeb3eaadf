/**
 * Test scene for "shader vs reference": a flat grid in eye space (z = -2) under an orthographic
 * camera, whose vertices sit exactly on pixel centres, with a normal field that is an affine
 * function of position. N, L = light - P and E = -P are then affine, so the rasteriser interpolates
 * them exactly and the JS reference can be evaluated at any pixel centre (per fragment) or at the
 * vertices (per vertex). Drawn with the site's own shaders (shaders/gouraud.*, shaders/phong.*).
 */
import { mat3, mat4 } from 'gl-matrix';
import { createContext } from '/src/gl/context.js';
import { uploadMesh, drawMesh } from '/src/gl/buffers.js';
import { setUniforms } from '/src/gl/program.js';
import { requireProgram } from '/src/app/programs.js';

export const SIZE = 64;
export const STEP = 3;

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('c'));
const gl = createContext(canvas, { preserveDrawingBuffer: true });

/** Pixel centre -> eye coordinate, for a SIZE x SIZE target covering [-1, 1]. */
const coord = (/** @type {number} */ i) => ((i + 0.5) / SIZE) * 2 - 1;

/** @param {number[]} field 9 numbers: N = (a x + b y + c, d x + e y + f, g x + h y + k) */
function gridMesh(field) {
  const ids = [];
  for (let i = 0; i < SIZE; i += STEP) ids.push(i);
  const n = ids.length;
  const positions = new Float32Array(n * n * 3);
  const normals = new Float32Array(n * n * 3);
  let k = 0;
  for (const j of ids) {
    for (const i of ids) {
      const x = coord(i);
      const y = coord(j);
      positions.set([x, y, -2], k * 3);
      normals.set(
        [
          field[0] * x + field[1] * y + field[2],
          field[3] * x + field[4] * y + field[5],
          field[6] * x + field[7] * y + field[8],
        ],
        k * 3,
      );
      k++;
    }
  }
  const indices = [];
  for (let r = 0; r < n - 1; r++) {
    for (let c = 0; c < n - 1; c++) {
      const a = r * n + c;
      indices.push(a, a + 1, a + n + 1, a, a + n + 1, a + n);
    }
  }
  return { positions, normals, indices: Uint16Array.from(indices) };
}

/**
 * @param {{ shader: 'gouraud'|'phong', field: number[], shininess: number, ambientAttenuated?: boolean, half?: boolean,
 *   light: { position: number[], ambientProduct: number[], diffuseProduct: number[],
 *   specularProduct: number[], attenuation: number[] } }} spec
 */
window.runProbe = (spec) => {
  const info = requireProgram(gl, `${spec.shader}.vert`, `${spec.shader}.frag`, {
    defines: { ATTENUATE_AMBIENT: !!spec.ambientAttenuated, EMULATE_MEDIUMP: !!spec.half },
  });
  const mesh = uploadMesh(gl, gridMesh(spec.field), { attributes: ['positions', 'normals'] });
  gl.viewport(0, 0, SIZE, SIZE);
  gl.disable(gl.CULL_FACE);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.useProgram(info.program);
  setUniforms(info, {
    modelViewMatrix: mat4.create(),
    projectionMatrix: mat4.ortho(mat4.create(), -1, 1, -1, 1, 0.1, 10),
    normalMatrix: mat3.create(),
    ...spec.light,
    lightPosition: spec.light.position,
    shininess: spec.shininess,
  });
  drawMesh(gl, mesh);
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  mesh.dispose();
  return { pixels: Array.from(px), error: gl.getError(), size: SIZE, step: STEP };
};
window.probeReady = true;
