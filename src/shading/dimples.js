/**
 * The height field of the bump-mapping and orange pages (the float64 twin of
 * shaders/chunks/dimples.glsl): h̃(p) = cos(k x) cos(k y) cos(k z) on the unit sphere, a 3-D
 * field read on the surface, so there is no uv seam or pole artefact; its gradient is analytic
 * (tests/unit hold it to central differences). Baked over (u, v) into a float texture.
 */

/** The field's frequency. */
const DIMPLE_K = 12;

/** @param {number} x @param {number} y @param {number} z */
export function dimples(x, y, z) {
  return Math.cos(DIMPLE_K * x) * Math.cos(DIMPLE_K * y) * Math.cos(DIMPLE_K * z);
}

/** ∇h̃ at (x, y, z), into out. @param {number} x @param {number} y @param {number} z @param {number[]|Float64Array} out */
export function dimplesGradient(x, y, z, out) {
  const cx = Math.cos(DIMPLE_K * x);
  const cy = Math.cos(DIMPLE_K * y);
  const cz = Math.cos(DIMPLE_K * z);
  out[0] = -DIMPLE_K * Math.sin(DIMPLE_K * x) * cy * cz;
  out[1] = -DIMPLE_K * cx * Math.sin(DIMPLE_K * y) * cz;
  out[2] = -DIMPLE_K * cx * cy * Math.sin(DIMPLE_K * z);
  return out;
}

/** The unit sphere's point at (u, v) in [0, 1]²: θ = π v from +z, φ = 2π u. */
export function spherePoint(/** @type {number} */ u, /** @type {number} */ v) {
  const t = Math.PI * v;
  const p = 2 * Math.PI * u;
  return [Math.sin(t) * Math.cos(p), Math.sin(t) * Math.sin(p), Math.cos(t)];
}

/**
 * h̃ baked at texel centres over (u, v), RGBA32F (h̃ in r), rows bottom-up (v = 0 first).
 * @param {number} width @param {number} height
 */
export function bakeDimples(width, height) {
  const out = new Float32Array(width * height * 4);
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++) {
      const [x, y, z] = spherePoint((i + 0.5) / width, (j + 0.5) / height);
      out[(j * width + i) * 4] = dimples(x, y, z);
      out[(j * width + i) * 4 + 3] = 1;
    }
  return out;
}

/**
 * The normal map of the field at height `amplitude` (h = amplitude · h̃), over (u, v), RGBA32F:
 * the analytic perturbed normal n' = normalize(n − ∇s h) written in the sphere's tangent frame,
 * (n'·t, n'·b, n'·n) with t along dP/du and b along dP/dv (at a pole, t is the limit direction
 * (−sin φ, cos φ, 0)). Float, so that the map itself adds no 8-bit error to the measurement.
 * @param {number} width @param {number} height @param {number} amplitude
 */
export function bakeNormalMap(width, height, amplitude) {
  const out = new Float32Array(width * height * 4);
  const g = [0, 0, 0];
  for (let j = 0; j < height; j++) {
    const theta = (Math.PI * (j + 0.5)) / height;
    const st = Math.sin(theta);
    const ct = Math.cos(theta);
    for (let i = 0; i < width; i++) {
      const phi = (2 * Math.PI * (i + 0.5)) / width;
      const sp = Math.sin(phi);
      const cp = Math.cos(phi);
      const n = [st * cp, st * sp, ct];
      dimplesGradient(n[0], n[1], n[2], g);
      const gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
      let x = n[0] - amplitude * (g[0] - gn * n[0]);
      let y = n[1] - amplitude * (g[1] - gn * n[1]);
      let z = n[2] - amplitude * (g[2] - gn * n[2]);
      const l = Math.hypot(x, y, z);
      x /= l;
      y /= l;
      z /= l;
      const t = [-sp, cp, 0];
      const b = [ct * cp, ct * sp, -st];
      const o = (j * width + i) * 4;
      out[o] = x * t[0] + y * t[1] + z * t[2];
      out[o + 1] = x * b[0] + y * b[1] + z * b[2];
      out[o + 2] = x * n[0] + y * n[1] + z * n[2];
      out[o + 3] = 1;
    }
  }
  return out;
}
