/**
 * `npm run lab`: the speed/accuracy lab page's full measurement (src/pages/lab.js) in headless
 * Chromium on LAB_RENDERER's renderer, written to lab-results/lab-<renderer>.json and .csv, and
 * its plot to public/lab/lab-<renderer>.png (the README shows it), with the renderer string and
 * the machine named. Reports; never a test.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import puppeteer from 'puppeteer-core';
import { ensureChromium, chromiumArgs, selectedRenderer } from '../support/chromium.js';
import { startSite } from '../support/server.js';

const ROOT = new URL('../../', import.meta.url).pathname;
const renderer = selectedRenderer();
const site = await startSite();
const browser = await puppeteer.launch({ executablePath: ensureChromium(), args: chromiumArgs() });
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
} finally {
  await browser.close();
  await site.close();
}
