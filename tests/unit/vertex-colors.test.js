import { describe, it, expect } from 'vitest';
import { mat3, mat4 } from 'gl-matrix';
import { createSphere } from '../../src/geometry/sphere.js';
import { flatShaded } from '../../src/geometry/normals.js';
import { blinnPhong, createLightTerms, lightProducts } from '../../src/shading/blinnPhong.js';
import { STUDIO, copyPreset } from '../../src/shading/presets.js';
import { vertexColors, triangleSpread } from '../../src/shading/vertexColors.js';

const view = mat4.lookAt(mat4.create(), [0.4, 0.7, 3.2], [0, 0, 0], [0, 1, 0]);
const normalMatrix = mat3.normalFromMat4(mat3.create(), view);

/** @param {number} w @param {boolean} specular */
function terms(w, specular = true) {
  const { light, material } = copyPreset(STUDIO);
  light.position = [2, 3, 4, w];
  const t = lightProducts(createLightTerms(), light, material);
  // Light positions are given in eye space here (the page transforms them first).
  if (!specular) t.specularProduct.fill(0);
  return { t, shininess: material.shininess };
}

/** @param {{ positions: Float32Array, normals: Float32Array, indices: ArrayLike<number> }} m */
function spread(m, w, specular, localViewer) {
  const { t, shininess } = terms(w, specular);
  const c = vertexColors(m.positions, m.normals, view, normalMatrix, t, shininess, { localViewer });
  return triangleSpread(c, m.indices);
}

describe("slide 'Vetor normal': one normal per triangle", () => {
  const flat = flatShaded(createSphere({ segments: 12, rings: 6 }));

  it('gives one colour per triangle for a distant light and a distant viewer, or no specular', () => {
    expect(spread(flat, 0, true, false).max).toBe(0);
    expect(spread(flat, 0, false, true).max).toBe(0);
    expect(spread(flat, 0, false, false).max).toBe(0);
  });

  it('gives corners that differ when the light or the viewer is near (with a specular term)', () => {
    expect(spread(flat, 0, true, true).max).toBeGreaterThan(1);
    expect(spread(flat, 1, false, false).max).toBeGreaterThan(1);
    expect(spread(flat, 1, true, true).max).toBeGreaterThan(1);
  });

  it('with a normal per vertex, a triangle is never one colour under a lit side', () => {
    const smooth = createSphere({ segments: 12, rings: 6 });
    expect(spread(smooth, 0, false, false).max).toBeGreaterThan(10);
  });
});

describe("slide 'Processo de tonalização': the application's vertex colours", () => {
  it('are the Blinn-Phong reference at each eye-space vertex (local viewer)', () => {
    const s = createSphere({ segments: 8, rings: 4 });
    const { t, shininess } = terms(1);
    const c = vertexColors(s.positions, s.normals, view, normalMatrix, t, shininess);
    const P = new Float64Array(3);
    const N = new Float64Array(3);
    const ref = new Float64Array(4);
    for (let v = 0; v < s.positions.length / 3; v += 5) {
      const p = s.positions.subarray(v * 3, v * 3 + 3);
      const n = s.normals.subarray(v * 3, v * 3 + 3);
      for (let k = 0; k < 3; k++) {
        P[k] = view[k] * p[0] + view[4 + k] * p[1] + view[8 + k] * p[2] + view[12 + k];
        N[k] = normalMatrix[k] * n[0] + normalMatrix[3 + k] * n[1] + normalMatrix[6 + k] * n[2];
      }
      blinnPhong(ref, P, N, [t], shininess);
      for (let k = 0; k < 4; k++) expect(c[v * 4 + k]).toBeCloseTo(ref[k], 6);
    }
  });

  it('are finite for a zero normal and a light on a vertex', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const normals = new Float32Array([0, 0, 0, 0, 0, 1, 0, 0, 1]);
    const { t } = terms(1);
    t.position.set([0, 0, 0, 1]);
    const c = vertexColors(positions, normals, mat4.create(), mat3.create(), t, 40);
    expect([...c].every(Number.isFinite)).toBe(true);
    expect(triangleSpread(c, [0, 1, 2]).max).toBeGreaterThanOrEqual(0);
  });
});
