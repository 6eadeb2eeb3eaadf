/**
 * Per-frame uniform values for the lecture's shaders, written into preallocated arrays
 * (nothing is allocated per frame). Pure gl-matrix math, no GL.
 */
import { mat3, mat4, vec4 } from 'gl-matrix';
import { createLightTerms, lightProducts } from './blinnPhong.js';

/** @param {number} [lights] how many lights */
export function createFrameUniforms(lights = 1) {
  return {
    view: mat4.create(),
    model: mat4.create(),
    modelViewMatrix: mat4.create(),
    projectionMatrix: mat4.create(),
    modelViewProjectionMatrix: mat4.create(),
    normalMatrix: mat3.create(),
    /** @type {import('./blinnPhong.js').LightTerms[]} */
    terms: Array.from({ length: lights }, createLightTerms),
  };
}

/**
 * @param {ReturnType<typeof createFrameUniforms>} u
 * @param {number} aspect width / height
 * @param {number} [fovy] radians
 * @param {number} [near] @param {number} [far]  the clipping planes (eye distances, 0 < near < far)
 */
export function updateMatrices(u, aspect, fovy = Math.PI / 4, near = 0.1, far = 100) {
  mat4.multiply(u.modelViewMatrix, u.view, u.model);
  // Normal matrix: inverse transpose of the model-view's upper 3x3 (zero when singular:
  // the safe normalisation in the shader then falls back to facing the eye).
  mat3.normalFromMat4(u.normalMatrix, u.modelViewMatrix) ??
    mat3.set(u.normalMatrix, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  mat4.perspective(u.projectionMatrix, fovy, aspect, near, far);
  mat4.multiply(u.modelViewProjectionMatrix, u.projectionMatrix, u.modelViewMatrix);
  return u;
}

/**
 * Products on the CPU as in the lecture, and the light's position from world to eye coordinates
 * (directions, w = 0, turn without translating).
 * @param {ReturnType<typeof createFrameUniforms>} u
 * @param {number} i which light
 * @param {import('./blinnPhong.js').Light} light  world coordinates
 * @param {import('./blinnPhong.js').Material} material
 */
export function updateLight(u, i, light, material) {
  const t = lightProducts(u.terms[i], light, material);
  vec4.transformMat4(/** @type {any} */ (t.position), /** @type {any} */ (light.position), u.view);
  return t;
}

/**
 * The uniform record of the lecture's one-light shaders, made once: its arrays are the frame
 * uniforms' own, updated in place; set `shininess` per frame.
 * @param {ReturnType<typeof createFrameUniforms>} u
 */
export function oneLightValues(u) {
  const t = u.terms[0];
  return {
    modelViewMatrix: u.modelViewMatrix,
    projectionMatrix: u.projectionMatrix,
    normalMatrix: u.normalMatrix,
    ambientProduct: t.ambientProduct,
    diffuseProduct: t.diffuseProduct,
    specularProduct: t.specularProduct,
    lightPosition: t.position,
    attenuation: t.attenuation,
    shininess: 0,
  };
}
