/**
 * Drawing allocates nothing (src/app/scene/scene.js), the pages' own draws included: each page's
 * per-frame function (`__lab.view.draw`, wrapped) runs FRAMES frames under the DevTools sampling
 * heap profiler (every few bytes sampled, objects collected since included), and what the page's
 * own module allocates on that path is found frame by frame: an array or object literal, a
 * spread, a `.map`, a template string, a closure, an iterator. One made every frame is in every
 * frame; the engine's own (code and feedback made as a function warms up) comes in a frame or
 * two: a site found in more than half the frames fails. The numbers the interpreter boxes (one
 * HeapNumber per double it holds, their size measured here by a function that makes only those)
 * are the engine's, not a literal a page can hoist: they do not count. The core's allocations
 * (scene, renderer, litScene) are not this test's: only the page's module is read.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

/** The pages whose draw is checked: every page with a scene. */
const PAGES = [
  'meshes',
  'orientation',
  'implicit',
  'parametric',
  'blinn-phong',
  'shading-process',
  'mesh-normals',
  'compare',
  'lecture-shaders',
  'teapot',
  'buffers',
  'float-buffers',
  'images',
  'render-to-texture',
  'texture-mapping',
  'environment-mapping',
  'bump-mapping',
  'orange',
  'lab',
  'playground',
];
/** Frames drawn before counting: feedback and baseline code are made as functions warm up. */
const WARM_UP = 20;
const FRAMES = 16;
/** Each counted frame starts with an allocation of this size (a frame's mark in the samples). */
const MARK_SLOTS = 2048;

/**
 * @typedef {import('devtools-protocol').Protocol.HeapProfiler.SamplingHeapProfileNode} Node
 */

/**
 * What the page's own module allocates on its draw path: for each site ("function size"), the
 * frames it was found in, of `frames` counted.
 * @param {import('puppeteer-core').Page} page
 */
async function drawAllocations(page) {
  await page.evaluate((slots) => {
    const lab = window.__lab;
    const draw = lab.view.draw;
    lab.drawsCounted = 0;
    // Time stands still in a counted frame: what a page does once a second by the clock (the
    // playground's frame-rate line, a text) is not a frame's allocation.
    const still = performance.now();
    const now = () => still;
    // The loop calls view.draw() each frame: its frames are found under this name, each marked
    // by an array no page makes (sampled for certain: thousands of bytes).
    lab.view.draw = function countedDraw() {
      lab.drawsCounted++;
      lab.frameMark = new Array(slots);
      performance.now = now;
      try {
        return draw.call(this);
      } finally {
        // The own property goes: the prototype's method is back.
        delete performance.now;
      }
    };
    /** Boxed doubles and nothing else (the interpreter's HeapNumbers): their size. */
    /** @type {any} */ (window).__boxes = function boxedNumbers(/** @type {number} */ n) {
      let s = 0.5;
      for (let i = 0; i < n; i++) s = s * 1.000001 + 0.25;
      return s;
    };
  }, MARK_SLOTS);
  for (let i = 0; i < WARM_UP; i++) await page.evaluate(() => window.__lab.nextFrame());
  const cdp = await page.createCDPSession();
  try {
    await cdp.send('HeapProfiler.enable');
    await cdp.send('HeapProfiler.startSampling', {
      samplingInterval: 4,
      includeObjectsCollectedByMajorGC: true,
      includeObjectsCollectedByMinorGC: true,
    });
    await page.evaluate(async (n) => {
      /** @type {any} */ (window).__boxes(100);
      for (let i = 0; i < n; i++) await window.__lab.nextFrame();
    }, FRAMES);
    const { profile } = await cdp.send('HeapProfiler.stopSampling');
    /**
     * Each node: its function, the script it counts for (a builtin's is its caller's), whether it
     * is on the draw path (under countedDraw).
     * @type {Map<number, { name: string, owner: string, drawing: boolean }>}
     */
    const nodes = new Map();
    /** The page's module: the script of the function countedDraw calls. */
    const pageScripts = new Set();
    const walk = (/** @type {Node} */ n, /** @type {string} */ owner, drawing = false) => {
      const f = n.callFrame;
      const mine = f.url || owner;
      if (drawing && owner === '' && f.url) pageScripts.add(f.url);
      nodes.set(n.id, { name: f.functionName, owner: mine, drawing });
      const marks = f.functionName === 'countedDraw';
      for (const c of n.children) walk(c, marks ? '' : mine, drawing || marks);
    };
    walk(profile.head, '(root)');
    const samples = [...profile.samples].sort((a, b) => a.ordinal - b.ordinal);
    /** @type {Map<number, number>} */
    const boxSizes = new Map();
    for (const s of samples)
      if (nodes.get(s.nodeId)?.name === 'boxedNumbers')
        boxSizes.set(s.size, (boxSizes.get(s.size) ?? 0) + 1);
    const boxed = [...boxSizes].sort((a, b) => b[1] - a[1])[0]?.[0];
    /** @type {Map<string, Set<number>>} */
    const sites = new Map();
    let frames = 0;
    for (const s of samples) {
      const n = nodes.get(s.nodeId);
      if (n?.name === 'countedDraw' && s.size >= MARK_SLOTS * 4) frames++;
      if (!n?.drawing || !pageScripts.has(n.owner) || s.size === boxed) continue;
      const key = `${n.name || '(anonymous)'} ${s.size} B`;
      if (!sites.has(key)) sites.set(key, new Set());
      sites.get(key)?.add(frames);
    }
    const draws = await page.evaluate(() => window.__lab.drawsCounted);
    /** @type {Record<string, number>} */
    const found = {};
    for (const [key, inFrames] of sites) found[key] = inFrames.size;
    return { boxed, draws, frames, pageScripts: [...pageScripts], found };
  } finally {
    await cdp.detach();
  }
}

describe.concurrent('drawing allocates nothing', () => {
  for (const id of PAGES) {
    it(`${id}: the page's draw makes no object, array, string or closure a frame`, async () => {
      const { page, errors } = await openPage(`page.html?p=${id}&capture&scale=0.25`);
      try {
        const { boxed, draws, frames, pageScripts, found } = await drawAllocations(page);
        // The measure itself worked: the frames went through the wrapper and were marked in
        // the samples, boxed numbers were seen, and at most one script (the page's module) was
        // called by the wrapper.
        expect(draws).toBeGreaterThanOrEqual(WARM_UP + FRAMES);
        expect(frames).toBeGreaterThanOrEqual(FRAMES);
        expect(boxed).toBeGreaterThan(0);
        expect(pageScripts.length).toBeLessThanOrEqual(1);
        const everyFrame = Object.entries(found).filter(([, n]) => n > frames / 2);
        expect(
          everyFrame,
          `the page's allocations, each with the number of frames (of ${frames}) it was in: ${JSON.stringify(found)}`,
        ).toEqual([]);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }
});
