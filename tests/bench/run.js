/**
 * `npm run bench`: every benchmark, ratios measured in one run, printed as a table with the
 * targets. Benchmarks report; tests never check wall-clock time.
 */
import { benchVertexNormals, benchTessellation } from './geometry.js';
import { pinToQuietestCpu } from './cpu.js';

const fmt = (/** @type {number} */ x) =>
  Math.abs(x) >= 100 ? x.toFixed(0) : Math.abs(x) >= 1 ? x.toFixed(2) : x.toPrecision(3);

/** @param {string} title @param {Record<string, any>} r @param {[string, boolean][]} targets */
function report(title, r, targets) {
  console.log(`\n## ${title}`);
  for (const [k, v] of Object.entries(r))
    console.log(`  ${k.padEnd(28)} ${typeof v === 'number' ? fmt(v) : v}`);
  for (const [t, ok] of targets) console.log(`  target: ${t.padEnd(50)} ${ok ? 'met' : 'NOT MET'}`);
}

const only = process.argv[2];
if (!only || only === 'geometry') {
  const cpu = pinToQuietestCpu();
  console.log(`\nNode benchmarks: ${cpu.report}`);
  const n = benchVertexNormals();
  report('Smooth vertex normals, 1M-triangle indexed mesh', n, [
    ['workspace: >= 5x faster than three.js', n.speedupVsThree >= 5],
    ['workspace: within 4x of the memory-bandwidth bound', n.ratioToBound <= 4],
    ['copying API: >= 5x faster than three.js', n.speedupCopyingVsThree >= 5],
    ['copying API: within 4x of the memory-bandwidth bound', n.ratioToBoundCopying <= 4],
  ]);
  const t = benchTessellation();
  report('Parametric tessellation with analytic normals', t, [
    ['faster than three.js ParametricGeometry', t.speedup > 1],
    ['lower normal error than ParametricGeometry', t.oursMeanErrDeg < t.threeMeanErrDeg],
  ]);
  cpu.restore();
}
if (!only || only === 'browser') {
  const { runBrowserBenches } = await import('./browser.js');
  await runBrowserBenches(report);
}
if (!only || only === 'speed') {
  const { runSpeedBench } = await import('./speed.js');
  await runSpeedBench(report);
}
if (!only || only === 'grade') {
  const { runGradeBench } = await import('./grade.js');
  await runGradeBench(report);
}
