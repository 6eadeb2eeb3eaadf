/**
 * GPGPU against JS (slide "Renderizar em textura"): the lecture's Blinn-Phong for a size × size
 * grid of inputs, as the render-to-texture page runs it (app/gpgpuPass.js: a fragment shader into
 * an RGBA32F target, then the read-back that waits for it) against the float64 JS reference on
 * the same inputs (shading/gpgpu.js). Rounds interleave the two; medians are kept.
 */
import { createContext } from '/src/gl/context.js';
import { createScene } from '/src/app/scene/scene.js';
import { createGpgpuPass } from '/src/app/scene/gpgpuPass.js';
import { gpgpuReference } from '/src/shading/gpgpu.js';

const median = (/** @type {number[]} */ t) => [...t].sort((a, b) => a - b)[t.length >> 1];

/** @param {{ size?: number, rounds?: number }} [opts] */
window.runGpgpu = ({ size = 512, rounds = 7 } = {}) => {
  const gl = createContext(/** @type {HTMLCanvasElement} */ (document.getElementById('c')));
  const scene = createScene(gl);
  const pass = createGpgpuPass(scene, size);
  pass.run(); // compile, allocate
  gpgpuReference(size, size);
  const gpu = [];
  const js = [];
  /** @type {ArrayLike<number>} */
  let got = new Float32Array(0);
  let ref = new Float64Array(0);
  for (let r = 0; r < rounds; r++) {
    let t0 = performance.now();
    got = pass.run();
    gpu.push(performance.now() - t0);
    t0 = performance.now();
    ref = gpgpuReference(size, size);
    js.push(performance.now() - t0);
  }
  let max = 0;
  for (let i = 0; i < ref.length; i++) max = Math.max(max, Math.abs(got[i] - ref[i]));
  scene.dispose();
  const g = median(gpu);
  const j = median(js);
  return { evaluations: size * size, gpuMs: g, jsMs: j, gpuOverJs: g / j, maxDifference: max };
};
window.gpgpuReady = true;
