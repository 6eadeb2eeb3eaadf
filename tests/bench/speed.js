/**
 * `npm run bench speed`: what a lecturer feels as speed, on the built site, in headless Chromium on
 * LAB_RENDERER's renderer, the real UI (not capture mode) at 1280 × 800:
 * - every page's first frame after navigation (ms since the navigation started, to the end of
 *   the page's first draw), median and spread over a few loads;
 * - the longest main-thread task that starts after the first frame, watched for a few seconds
 *   (PerformanceObserver 'longtask': tasks over 50 ms);
 * - a keystroke in the editor to the first frame drawn after its compile, on the playground's
 *   small shader (and, reported without a goal, the Blinn-Phong page's Phong shader);
 * - the bias the timing's yielding introduces (gl/frameTimer.js `slice`): the lab page's
 *   measurement timed with and without yielding, alternately, on the same page.
 * Goals: first frame <= 1 s, no task > 200 ms after it, keystroke -> frame <= 150 ms median.
 * SPEED_LOADS (3), SPEED_WATCH_MS (4000) and SPEED_PAGES (ids, comma-separated) narrow a run.
 * Reports; never a test.
 */
import puppeteer from 'puppeteer-core';
import {
  ensureChromium,
  chromiumArgs,
  removeProfile,
  selectedRenderer,
} from '../support/chromium.js';
import { startSite } from '../support/server.js';
import { readyPages } from '../../src/course.js';
import { summarize } from '../../src/app/measure/stats.js';

const FIRST_FRAME_GOAL_MS = 1000;
const TASK_GOAL_MS = 200;
const KEY_GOAL_MS = 150;

/**
 * Installed before the page's scripts: the time of the first counted frame (window.__lab.frames
 * going above 0), every long task, and a hook called on each frame.
 */
function instrument() {
  const w = /** @type {any} */ (window);
  const s = (w.__speed = { first: null, tasks: [], onFrame: null });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) s.tasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  let lab = /** @type {any} */ (undefined);
  Object.defineProperty(w, '__lab', {
    configurable: true,
    get: () => lab,
    set(v) {
      lab = v;
      let frames = v.frames;
      Object.defineProperty(v, 'frames', {
        configurable: true,
        enumerable: true,
        get: () => frames,
        set(n) {
          frames = n;
          if (n > 0 && s.first === null) s.first = performance.now();
          s.onFrame?.(n);
        },
      });
    },
  });
}

const fmt = (/** @type {number} */ v) => (Number.isFinite(v) ? v.toFixed(0) : '—');
/** "median (q1–q3)" in ms. @param {import('../../src/app/measure/stats.js').Summary} s */
const spread = (s) => `${fmt(s.median)} (${fmt(s.q1)}–${fmt(s.q3)})`;

/** @param {(title: string, r: Record<string, any>, targets: [string, boolean][]) => void} report */
export async function runSpeedBench(report) {
  const renderer = selectedRenderer().name;
  const loads = Number(process.env.SPEED_LOADS ?? 3);
  const watchMs = Number(process.env.SPEED_WATCH_MS ?? 4000);
  const only = process.env.SPEED_PAGES?.split(',');
  const site = await startSite();
  const args = chromiumArgs();
  const browser = await puppeteer.launch({ executablePath: ensureChromium(), args });
  /** @param {string} query */
  const open = async (query) => {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 });
    await page.evaluateOnNewDocument(instrument);
    await page.goto(new URL(`page.html?${query}`, site.url).href);
    try {
      await page.waitForFunction('window.__speed.first !== null', { timeout: 120_000 });
    } catch (e) {
      const status = await page.evaluate(() => document.querySelector('.status')?.textContent);
      throw new Error(`page.html?${query}: no first frame in 120 s (status: ${status})`, {
        cause: e,
      });
    }
    return page;
  };
  try {
    // Every page: its first frame, and the longest task after it.
    const ids = readyPages()
      .map((p) => p.id)
      .filter((id) => !only || only.includes(id));
    /** @type {Record<string, { first: number[], task: number[] }>} */
    const per = {};
    for (let l = 0; l < loads; l++)
      for (const id of ids) {
        const page = await open(`p=${id}&lang=en`);
        await new Promise((r) => setTimeout(r, watchMs));
        const { first, longest } = await page.evaluate(() => {
          const s = /** @type {any} */ (window).__speed;
          const after = s.tasks.filter((/** @type {number[]} */ t) => t[0] >= s.first);
          return { first: s.first, longest: Math.max(0, ...after.map((t) => t[1])) };
        });
        await page.close();
        (per[id] ??= { first: [], task: [] }).first.push(first);
        per[id].task.push(longest);
      }
    const rows = Object.entries(per).map(([id, r]) => ({
      id,
      first: summarize(r.first),
      task: Math.max(...r.task),
    }));
    /** @type {Record<string, string>} */
    const table = {};
    for (const r of rows)
      table[r.id] = `first frame ${spread(r.first)} ms; longest task after it ${fmt(r.task)} ms`;
    const slow = rows.filter((r) => !(r.first.median <= FIRST_FRAME_GOAL_MS));
    const long = rows.filter((r) => !(r.task <= TASK_GOAL_MS));
    report(
      `Every page on ${renderer}: first frame after navigation, median (q1–q3) of ${loads} loads; the longest task in ${watchMs / 1000} s after it, of all loads`,
      {
        ...table,
        'first frame over 1 s': slow.map((r) => r.id).join(', ') || 'none',
        'a task over 200 ms': long.map((r) => r.id).join(', ') || 'none',
      },
      [
        [`every page's first frame <= ${FIRST_FRAME_GOAL_MS} ms (median)`, !slow.length],
        [`no task > ${TASK_GOAL_MS} ms after the first frame`, !long.length],
      ],
    );

    // A keystroke to its frame, on a small shader and on a bigger one.
    /** @param {string} query @param {string} file @param {number} n */
    const keystrokes = async (query, file, n) => {
      const page = await open(query);
      await new Promise((r) => setTimeout(r, 1500));
      await page.click('[data-testid=edit]');
      await page.waitForFunction('window.__lab.editor');
      await page.evaluate((f) => /** @type {any} */ (window).__lab.editor.showFile(f), file);
      await page.click('.cm-content');
      await page.keyboard.down('Control');
      await page.keyboard.press('End');
      await page.keyboard.up('Control');
      /** @type {number[]} */
      const times = [];
      /** @type {number[]} */
      const compiled = [];
      for (let i = 0; i < n; i++) {
        await page.evaluate(() => {
          const w = /** @type {any} */ (window);
          const s = w.__speed;
          s.key = null;
          s.keyFrame = null;
          const c0 = w.__lab.editor.compiles;
          document.addEventListener('keydown', (e) => (s.key = e.timeStamp), {
            capture: true,
            once: true,
          });
          s.compiled = null;
          // When the compile ran (a poll between tasks: a few ms late at most).
          const poll = () => {
            if (w.__lab.editor.compiles > c0) s.compiled = performance.now();
            else setTimeout(poll, 0);
          };
          setTimeout(poll, 0);
          s.onFrame = () => {
            if (s.key !== null && s.keyFrame === null && w.__lab.editor.compiles > c0)
              s.keyFrame = performance.now();
          };
        });
        await page.keyboard.press(i % 2 ? 'Backspace' : 'Space');
        await page.waitForFunction('window.__speed.keyFrame !== null', { timeout: 30_000 });
        const [frameMs, compiledMs] = await page.evaluate(() => {
          const s = /** @type {any} */ (window).__speed;
          s.costs = [...(s.costs ?? []), /** @type {any} */ (window).__lab.editor.compileMs];
          return [s.keyFrame - s.key, s.compiled - s.key];
        });
        times.push(frameMs);
        compiled.push(compiledMs);
        await new Promise((r) => setTimeout(r, 500));
      }
      console.log(
        `  ${file}: each compile, ms: ${(await page.evaluate(() => /** @type {any} */ (window).__speed.costs)).map(fmt).join(', ')}`,
      );
      await page.close();
      return { frame: summarize(times), compiled: summarize(compiled), all: times };
    };
    const small = await keystrokes('p=playground&lang=en', 'playground/book.frag', 12);
    const big = await keystrokes('p=blinn-phong&lang=en', 'phong.frag', 8);
    report(
      `A keystroke in the editor to the new frame on ${renderer}, median (q1–q3)`,
      {
        'playground book.frag (small), ms': spread(small.frame),
        '  of which to the compile': spread(small.compiled),
        '  each keystroke': small.all.map(fmt).join(', '),
        'blinn-phong phong.frag, ms': spread(big.frame),
        '  of which to the compile ': spread(big.compiled),
        '  each keystroke ': big.all.map(fmt).join(', '),
      },
      [
        [
          `keystroke -> frame <= ${KEY_GOAL_MS} ms median, small shader`,
          small.frame.median <= KEY_GOAL_MS,
        ],
      ],
    );

    // The bias of yielding: the lab's measurement with and without it, alternately, one page.
    if (!only || only.includes('lab')) {
      const page = await open('p=lab&capture&lang=en');
      await page.waitForFunction('window.__lab.ready', { timeout: 120_000 });
      const MODES = /** @type {const} */ (['yielding', 'rewarmed', 'not']);
      /** @type {Record<string, Record<(typeof MODES)[number], number[]>>} */
      const runs = {};
      /** @type {Record<(typeof MODES)[number], number[]>} */
      const wall = { yielding: [], rewarmed: [], not: [] };
      for (let k = 0; k < 4; k++)
        for (const mode of MODES) {
          const t0 = performance.now();
          const rows = await page.evaluate(
            (slice, rewarm) =>
              /** @type {any} */ (window).__lab.view.measure({
                rounds: 5,
                slice: slice ?? Infinity,
                rewarm,
              }),
            mode === 'not' ? null : 50,
            mode === 'rewarmed' ? 1 : 0,
          );
          wall[mode].push(performance.now() - t0);
          for (const r of rows) {
            const e = (runs[`${r.shading} ${r.level}`] ??= { yielding: [], rewarmed: [], not: [] });
            e[mode].push(r.ms);
          }
        }
      await page.close();
      // Per variant: the median of its runs each way; their ratio to not yielding, over variants.
      const ratioOf = (/** @type {'yielding'|'rewarmed'} */ m) =>
        summarize(Object.values(runs).map((r) => summarize(r[m]).median / summarize(r.not).median));
      const iqrs = (/** @type {(typeof MODES)[number]} */ m) =>
        summarize(
          Object.values(runs).map((r) => {
            const s = summarize(r[m]);
            return s.iqr / s.median;
          }),
        ).median;
      const plain = ratioOf('yielding');
      const rewarmed = ratioOf('rewarmed');
      const q = (/** @type {ReturnType<typeof summarize>} */ r) =>
        `${r.median.toFixed(3)} (q1–q3 ${r.q1.toFixed(3)}–${r.q3.toFixed(3)})`;
      const secs = (/** @type {number[]} */ v) => v.map((x) => (x / 1000).toFixed(1)).join(', ');
      report(
        `The lab's timing yielding every 50 ms against not yielding, on ${renderer}`,
        {
          variants: Object.keys(runs).length,
          'frame time, yielding / not (median over variants)': q(plain),
          'frame time, yielding with 1 untimed frame after each yield / not': q(rewarmed),
          "a variant's spread between runs, IQR / median: yielding, rewarmed, not": MODES.map((m) =>
            iqrs(m).toFixed(3),
          ).join(', '),
          'whole measurement, yielding, s': secs(wall.yielding),
          'whole measurement, rewarmed, s': secs(wall.rewarmed),
          'whole measurement, not, s': secs(wall.not),
        },
        [],
      );
    }
  } finally {
    await browser.close();
    removeProfile(args);
    await site.close();
  }
}
