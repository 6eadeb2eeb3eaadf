/**
 * Geometry benchmarks (Node), ratios measured in one run:
 * - smooth vertex normals of a 1M-triangle indexed mesh against three.js
 *   BufferGeometry.computeVertexNormals() (area-weighted, like ours with weighting 'area', which
 *   runs in the WebAssembly SIMD kernel at this size; the plain JS loop is reported too), and
 *   against the memory-bandwidth bound: the bytes the work must touch (indices, positions read,
 *   normals written) divided by a typed-array copy's bandwidth measured in the same run. Two ways
 *   into the kernel are timed: a workspace (the mesh kept in the kernel's memory, as a page that
 *   recomputes normals of a deforming mesh keeps it) and vertexNormals() on ordinary arrays, which
 *   copies the mesh in and the normals out on every call;
 * - tessellating a parametric surface with analytic normals against three.js ParametricGeometry
 *   (forward differences) at the same resolution, with the normal error of each.
 */
import * as THREE from 'three';
import { ParametricGeometry } from 'three/examples/jsm/geometries/ParametricGeometry.js';
import { vertexNormals, angularError } from '../../src/geometry/normals.js';
import { createNormalsWorkspace } from '../../src/geometry/normalsWasm.js';
import { tessellate } from '../../src/geometry/parametric.js';
import { torus, ellipsoid, ellipsoidGradient } from '../../src/geometry/surfaces.js';
import { median, middle as mid } from './timing.js';

export function benchVertexNormals() {
  // A torus grid of 1000 x 500 quads: 1M triangles, ~500k vertices.
  const m = tessellate(torus(1, 0.4), { nu: 1000, nv: 500, normals: false });
  const nt = m.indices.length / 3;
  const idx32 = Uint32Array.from(m.indices);
  const out = new Float32Array(m.positions.length);

  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(m.positions, 3));
  geo.setIndex(new THREE.BufferAttribute(idx32, 1));
  const tThree = median(() => geo.computeVertexNormals(), { runs: 7, warmup: 3 });
  const tArea = median(() => vertexNormals(m.positions, idx32, { weighting: 'area', out }), {
    runs: 7,
    warmup: 3,
  });
  const tAreaJs = median(
    () => vertexNormals(m.positions, idx32, { weighting: 'area', out, kernel: 'js' }),
    {
      runs: 7,
      warmup: 3,
    },
  );
  const ws = createNormalsWorkspace(m.positions.length / 3, idx32.length);
  if (!ws) throw new Error('WebAssembly SIMD is not available');
  ws.positions.set(m.positions);
  ws.indices.set(idx32);
  const tWorkspace = median(() => ws.compute(), { runs: 9, warmup: 3 });
  const tUnweighted = median(
    () => vertexNormals(m.positions, idx32, { weighting: 'unweighted', out }),
    { runs: 7, warmup: 3 },
  );
  // Same result as three.js (both area-weighted), by both ways in.
  const agree = angularError(
    vertexNormals(m.positions, idx32, { weighting: 'area' }),
    geo.getAttribute('normal').array,
  );
  const agreeWorkspace = angularError(ws.compute(), geo.getAttribute('normal').array);

  // Bandwidth: copy 256 MB. The ratios to the bound are medians of paired runs (one copy, then
  // each kernel), so that drift in the machine's speed hits both sides of a ratio alike; the copy
  // also flushes the caches, so the kernel reads the mesh from memory, as the bound assumes.
  // The warm ratio (the kernel run back to back, the mesh partly still in cache) is reported too.
  const src = new Float32Array(64 * 1024 * 1024);
  const dst = new Float32Array(src.length);
  src.fill(1);
  const bytes = idx32.byteLength + m.positions.byteLength + out.byteLength;
  const time = (/** @type {() => void} */ f) => {
    const t0 = performance.now();
    f();
    return performance.now() - t0;
  };
  const copyMs = [];
  const pairedWorkspace = [];
  const pairedCopying = [];
  for (let i = 0; i < 13; i++) {
    const c = time(() => dst.set(src));
    const w = time(() => ws.compute());
    const a = time(() => vertexNormals(m.positions, idx32, { weighting: 'area', out }));
    const boundOfPair = bytes / ((2 * src.byteLength) / c);
    if (i < 2) continue; // warm-up
    copyMs.push(c);
    pairedWorkspace.push(w / boundOfPair);
    pairedCopying.push(a / boundOfPair);
  }
  const tCopy = mid(copyMs);
  const bandwidth = (2 * src.byteLength) / tCopy; // bytes per ms, read + write
  const bound = bytes / bandwidth;
  return {
    triangles: nt,
    vertices: m.positions.length / 3,
    threeMs: tThree,
    workspaceMs: tWorkspace,
    areaMs: tArea,
    areaJsLoopMs: tAreaJs,
    unweightedMs: tUnweighted,
    speedupVsThree: tThree / tWorkspace,
    speedupCopyingVsThree: tThree / tArea,
    speedupJsLoopVsThree: tThree / tAreaJs,
    speedupUnweightedVsThree: tThree / tUnweighted,
    copyGBs: bandwidth / 1e6,
    boundMs: bound,
    ratioToBound: mid(pairedWorkspace),
    ratioToBoundWarm: tWorkspace / bound,
    ratioToBoundCopying: mid(pairedCopying),
    ratioToBoundUnweighted: tUnweighted / bound,
    maxDeviationFromThreeDeg: Math.max(agree.max, agreeWorkspace.max),
  };
}

export function benchTessellation() {
  const [a, b, c] = [1.5, 1, 0.6];
  const s = ellipsoid(a, b, c);
  const nu = 512;
  const nv = 256;
  const ours = () => tessellate(s, { nu, nv });
  const func = (
    /** @type {number} */ u,
    /** @type {number} */ v,
    /** @type {THREE.Vector3} */ target,
  ) => {
    const U = u * 2 * Math.PI;
    const V = v * Math.PI;
    // Outward in three's convention (it takes the cross product the other way round).
    target.set(a * Math.sin(V) * Math.cos(U), b * Math.sin(V) * Math.sin(U), c * Math.cos(V));
  };
  const theirs = () => new ParametricGeometry(func, nu, nv);
  const tOurs = median(ours, { runs: 5 });
  const tThree = median(theirs, { runs: 5 });
  const err = (/** @type {ArrayLike<number>} */ pos, /** @type {ArrayLike<number>} */ nrm) => {
    const ref = new Float32Array(pos.length);
    const g = [0, 0, 0];
    for (let i = 0; i < pos.length; i += 3) {
      ellipsoidGradient(g, [pos[i], pos[i + 1], pos[i + 2]], a, b, c);
      const l = Math.hypot(...g);
      ref[i] = g[0] / l;
      ref[i + 1] = g[1] / l;
      ref[i + 2] = g[2] / l;
    }
    // Compare directions regardless of the sign convention.
    const e1 = angularError(nrm, ref);
    const flipped = Float32Array.from(nrm, (x) => -x);
    const e2 = angularError(flipped, ref);
    return e1.mean < e2.mean ? e1 : e2;
  };
  const mo = ours();
  const mt = theirs();
  const eo = err(mo.positions, /** @type {Float32Array} */ (mo.normals));
  const et = err(mt.getAttribute('position').array, mt.getAttribute('normal').array);
  return {
    resolution: `${nu}x${nv}`,
    oursMs: tOurs,
    threeMs: tThree,
    speedup: tThree / tOurs,
    oursMeanErrDeg: eo.mean,
    oursMaxErrDeg: eo.max,
    threeMeanErrDeg: et.mean,
    threeMaxErrDeg: et.max,
  };
}
