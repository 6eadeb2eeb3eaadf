/**
 * `npm run lab`: the speed/accuracy lab page's full measurement (src/pages/lab.js) in headless
 * Chromium on LAB_RENDERER's renderer, written to lab-results/lab-<renderer>.json and .csv, and
 * its plot to public/lab/lab-<renderer>.png (the README shows it), with the renderer string and
 * the machine named; then the knobs measured on their own pages (src/pages/lab-knobs.js: texture
 * filter, bump step, buffer precision, depth format), each through its page's knobRows(), to
 * lab-results/knobs-<renderer>.json and .csv. Reports; never a test.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import puppeteer from 'puppeteer-core';
import {
  ensureChromium,
  chromiumArgs,
  removeProfile,
  selectedRenderer,
} from '../support/chromium.js';
import { startSite } from '../support/server.js';
import { KNOBS } from '../../src/pages/lab-knobs.js';
import { paretoFront } from '../../src/app/measure/stats.js';

const ROOT = new URL('../../', import.meta.url).pathname;
const renderer = selectedRenderer();
const site = await startSite();
const args = chromiumArgs();
const browser = await puppeteer.launch({ executablePath: ensureChromium(), args });
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
  await page.goto(new URL('page.html?p=lab&capture&lang=en', site.url).href);
  await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
    timeout: 60_000,
  });
  const rendererString = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const ext = gl?.getExtension('WEBGL_debug_renderer_info');
    return ext && gl ? String(gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  const rows = await page.evaluate(() => window.__lab.view.measure({ rounds: 7 }));
  const verdict = await page.$eval('[data-testid=lab-verdict]', (e) => e.textContent);
  await page.waitForFunction(() => document.querySelectorAll('.plots .uplot').length === 1);
  const machine = `${cpus().length} × ${cpus()[0]?.model ?? 'CPU'}`;
  mkdirSync(`${ROOT}lab-results`, { recursive: true });
  mkdirSync(`${ROOT}public/lab`, { recursive: true });
  const base = `lab-${renderer.name}`;
  writeFileSync(
    `${ROOT}lab-results/${base}.json`,
    JSON.stringify(
      { renderer: rendererString, machine, date: new Date().toISOString(), verdict, rows },
      null,
      1,
    ),
  );
  const keys = Object.keys(rows[0]);
  writeFileSync(
    `${ROOT}lab-results/${base}.csv`,
    [keys.join(','), ...rows.map((/** @type {any} */ r) => keys.map((k) => r[k]).join(','))].join(
      '\n',
    ) + '\n',
  );
  const plot = await page.$('.plots');
  await plot?.screenshot({ path: `${ROOT}public/lab/${base}.png` });
  console.log(`renderer: ${rendererString}\nmachine: ${machine}\n${verdict}`);
  console.log(`wrote lab-results/${base}.json, lab-results/${base}.csv, public/lab/${base}.png`);
  for (const r of rows)
    console.log(
      `  ${`${r.shading} ${r.level}`.padEnd(12)} ${r.ms.toFixed(2).padStart(7)} ms  RMSE ${r.rmse.toFixed(2).padStart(6)}  ${r.front ? 'front' : ''}`,
    );
  await page.close();

  // The knobs measured on their own pages (src/pages/lab-knobs.js), through each one's hook.
  /** @type {any[]} */
  const knobRows = [];
  for (const k of KNOBS) {
    const p = await browser.newPage();
    await p.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
    await p.goto(new URL(`page.html?p=${k.page}&capture&lang=en`, site.url).href);
    await p.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
      timeout: 60_000,
    });
    /** @type {import('../../src/pages/lab-knobs.js').KnobRow[]} */
    const got = await p.evaluate(async () => {
      const view = /** @type {any} */ (window).__lab.view;
      await view.settled;
      return view.knobRows();
    });
    await p.close();
    // The front against the knob's cost: the frame time, or the bytes (src/pages/lab-knobs.js).
    const front = new Set(
      paretoFront(
        got.map((r) => ({ x: k.cost === 'ms' ? (r.ms ?? NaN) : r.bytes, y: r.error })),
      ).map((i) => got[i]),
    );
    console.log(`${k.knob.en} (${k.page}): error is ${k.error.en}`);
    for (const r of got) {
      knobRows.push({
        knob: k.id,
        page: k.page,
        setting: r.setting,
        ms: r.ms,
        iqr: r.iqr,
        bytes: r.bytes,
        error: r.error,
        front: front.has(r),
        isDefault: r.setting === k.default,
      });
      const time = r.ms === null ? '      —   ' : `${r.ms.toFixed(2).padStart(7)} ms`;
      console.log(
        `  ${r.setting.padEnd(14)} ${time}  ${String(r.bytes).padStart(9)} B  error ${r.error.toPrecision(3).padStart(9)}  ${front.has(r) ? 'front' : ''}${r.setting === k.default ? ' (default)' : ''}`,
      );
    }
  }
  writeFileSync(
    `${ROOT}lab-results/knobs-${renderer.name}.json`,
    JSON.stringify(
      { renderer: rendererString, machine, date: new Date().toISOString(), rows: knobRows },
      null,
      1,
    ),
  );
  const knobKeys = Object.keys(knobRows[0]);
  writeFileSync(
    `${ROOT}lab-results/knobs-${renderer.name}.csv`,
    [knobKeys.join(','), ...knobRows.map((r) => knobKeys.map((k) => r[k] ?? '').join(','))].join(
      '\n',
    ) + '\n',
  );
  console.log(
    `wrote lab-results/knobs-${renderer.name}.json, lab-results/knobs-${renderer.name}.csv`,
  );
} finally {
  await browser.close();
  removeProfile(args);
  await site.close();
}
