/**
 * The unit sphere as shaders/bump/bump.vert and bump.frag draw it (the bump-mapping and orange
 * pages): its uniform record (made once, updated in place) and the camera's matrices for a view's
 * aspect. The variants are the feature table's `bump` shading (shading/features.js). No GL here.
 */
import { mat3, mat4 } from 'gl-matrix';
import { tessellate } from '../../geometry/parametric.js';
import { ellipsoid } from '../../geometry/surfaces.js';

/**
 * The unit sphere these shaders expect: the ellipsoid (1, 1, 1) tessellated with n divisions in
 * u and n/2 (at least 4) in v, with uvs and the tessellator's tangents. @param {number} n
 */
export function unitSphere(n) {
  return tessellate(ellipsoid(1, 1, 1), { nu: n, nv: Math.max(4, n >> 1), tangents: true });
}

/**
 * @param {{ heightSize: ArrayLike<number>, albedo: ArrayLike<number>, near?: number }} opts
 *   heightSize: the height texture's texels (the differences' step); near: the near plane
 */
export function createBumpSphere({ heightSize, albedo, near = 0.1 }) {
  const model = mat4.fromXRotation(mat4.create(), -Math.PI / 2); // poles up
  const view = mat4.create();
  const projection = mat4.create();
  const inverse = mat4.create();
  const values = {
    modelMatrix: model,
    viewMatrix: view,
    projectionMatrix: projection,
    worldNormalMatrix: mat3.normalFromMat4(mat3.create(), model),
    amplitude: 0,
    heightSize: new Float32Array(heightSize),
    fdStep: 1,
    lightDirection: new Float32Array([0.45, 0.65, 0.61]),
    cameraPosition: new Float32Array(3),
    albedo: new Float32Array(albedo),
  };
  return {
    model,
    view,
    values,
    /** The projection for this aspect, and the camera's position from `view`. @param {number} aspect */
    setCamera(aspect) {
      mat4.perspective(projection, Math.PI / 4, aspect, near, 100);
      mat4.invert(inverse, view);
      values.cameraPosition[0] = inverse[12];
      values.cameraPosition[1] = inverse[13];
      values.cameraPosition[2] = inverse[14];
    },
  };
}
