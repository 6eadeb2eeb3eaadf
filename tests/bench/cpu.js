/**
 * Linux only: run the Node benchmarks on the quietest CPU the process may use.
 *
 * On a shared virtual machine a vCPU can share its physical core with work outside the guest.
 * On the machines this project is built on, one of the two vCPUs often runs a floating-point loop
 * 1.5-1.7x slower than the other (which one changes from minute to minute), and the normals
 * kernel, bound by instruction throughput, slows about as much, while the copy that sets the
 * memory-bandwidth bound hardly slows. A run that lands there measures the neighbour, not the
 * code. So each allowed CPU is timed on a short loop with the main thread pinned to it
 * (`taskset -p`, which moves only this thread), the main thread stays on the fastest, and the
 * report prints every CPU's time: when all of them are slow (about 26 ms is an undisturbed core
 * here), the whole machine was contended and the run's ratios read high.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { middle as mid } from './timing.js';

/** @param {string} list e.g. "0-3,6" */
function parseCpuList(list) {
  /** @type {number[]} */
  const cpus = [];
  for (const part of list.trim().split(',')) {
    const [a, b = a] = part.split('-').map(Number);
    for (let c = a; c <= b; c++) cpus.push(c);
  }
  return cpus;
}

/** A fixed floating-point loop, in milliseconds. */
function loopMs() {
  const a = new Float64Array(1 << 16);
  let s = 0;
  const t0 = performance.now();
  for (let r = 0; r < 400; r++)
    for (let i = 0; i < a.length; i++) {
      a[i] = a[i] * 0.5 + i;
      s += a[i];
    }
  const t = performance.now() - t0;
  if (!(s > 0)) throw new Error('calibration loop');
  return t;
}

const pin = (/** @type {string} */ list) =>
  execFileSync('taskset', ['-pc', list, String(process.pid)], { stdio: 'ignore' });

/**
 * @returns {{ report: string, restore: () => void }} `restore` gives back the affinity the
 *   process started with (before anything that spawns processes, such as a browser).
 */
export function pinToQuietestCpu() {
  const none = (/** @type {string} */ why) => ({ report: `not pinned (${why})`, restore() {} });
  if (process.platform !== 'linux') return none('not Linux');
  let allowed;
  try {
    const status = readFileSync('/proc/self/status', 'utf8');
    allowed = /^Cpus_allowed_list:\s*(\S+)/m.exec(status)?.[1];
    if (!allowed) return none('no Cpus_allowed_list');
    execFileSync('taskset', ['-V'], { stdio: 'ignore' });
  } catch {
    return none('no taskset');
  }
  const cpus = parseCpuList(allowed);
  if (cpus.length < 2) return none(`one CPU: ${allowed}`);
  /** @type {Map<number, number[]>} */
  const times = new Map(cpus.map((c) => [c, []]));
  loopMs(); // compile it first
  for (let round = 0; round < 3; round++)
    for (const c of cpus) {
      pin(String(c));
      /** @type {number[]} */ (times.get(c)).push(loopMs());
    }
  const ranked = cpus.map((c) => ({ c, ms: mid(/** @type {number[]} */ (times.get(c))) }));
  ranked.sort((p, q) => p.ms - q.ms);
  pin(String(ranked[0].c));
  const each = cpus
    .map((c) => `cpu${c} ${mid(/** @type {number[]} */ (times.get(c))).toFixed(0)} ms`)
    .join(', ');
  return {
    report: `pinned to cpu${ranked[0].c} (same loop on each: ${each})`,
    restore: () => pin(allowed),
  };
}
