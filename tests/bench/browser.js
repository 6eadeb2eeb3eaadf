/**
 * Browser benchmarks (headless Chromium on SwiftShader, the same browser for both sides):
 * the per-fragment teapot at 512x512 against three.js MeshPhongMaterial at about 6k and 230k
 * triangles, and Gouraud against Phong; the GPGPU Blinn-Phong grid against its JS reference; the
 * texture filters' error and frame time.
 */
import puppeteer from 'puppeteer-core';
import { ensureChromium, chromiumArgs, removeProfile } from '../support/chromium.js';
import { startSite } from '../support/server.js';

/** @param {(title: string, r: Record<string, any>, targets: [string, boolean][]) => void} report */
export async function runBrowserBenches(report) {
  const site = await startSite();
  const args = chromiumArgs();
  const browser = await puppeteer.launch({ executablePath: ensureChromium(), args });
  try {
    {
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/cache.html', site.url).href);
      await page.waitForFunction('window.cacheReady === true', { timeout: 60_000 });
      const r = await page.evaluate(() => /** @type {any} */ (window).runCacheProbe());
      await page.close();
      // Reported, not a target: it tells how far vertexCache.js's per-batch model is pessimistic.
      report('SwiftShader vertex cache across batches (probe)', r, []);
    }
    {
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/gpgpu.html', site.url).href);
      await page.waitForFunction('window.gpgpuReady === true', { timeout: 60_000 });
      const r = await page.evaluate(() => /** @type {any} */ (window).runGpgpu({ size: 512 }));
      await page.close();
      report('GPGPU: Blinn-Phong for 512x512 inputs, fragment shader + read-back against JS', r, [
        ['GPU (with its read-back) faster than the JS reference', r.gpuOverJs < 1],
        ['max |GPU - JS| under 2e-3', r.maxDifference < 2e-3],
      ]);
    }
    {
      // The texture-mapping page's own measurement: each filter's error against 16 × 16
      // supersampling and its frame time (median of read-back-forced frames), in one run.
      const page = await browser.newPage();
      await page.goto(new URL('page.html?p=texture-mapping&capture', site.url).href);
      await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
        timeout: 60_000,
      });
      const rows = await page.evaluate(() =>
        /** @type {any} */ (window).__lab.view.measureFilters(),
      );
      await page.close();
      const by = Object.fromEntries(rows.map((/** @type {any} */ x) => [x.filter, x]));
      /** @type {Record<string, any>} */
      const r = {};
      for (const x of rows) {
        r[`${x.filter} PSNR (dB)`] = x.psnr;
        r[`${x.filter} ms`] = x.ms;
      }
      r.trilinearOverBilinearTime = by.trilinear.ms / by.bilinear.ms;
      if (by.aniso16) r.aniso16OverTrilinearTime = by.aniso16.ms / by.trilinear.ms;
      report(
        'Texture filters, oblique plane 256x256: error against 16x16 supersampling, frame time',
        r,
        [
          ['trilinear beats bilinear by more than 5 dB', by.trilinear.psnr - by.bilinear.psnr > 5],
          ['anisotropic 16x beats trilinear', !!by.aniso16 && by.aniso16.psnr > by.trilinear.psnr],
        ],
      );
    }
    {
      // Adaptive tessellation against the uniform one of equal maximum error, along a camera
      // path, and against three.js's own teapot at that level.
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/bench.html', site.url).href);
      await page.waitForFunction('window.benchReady === true', { timeout: 60_000 });
      const r = await page.evaluate(() => window.runAdaptiveBench());
      await page.close();
      const { rows, ...summary } = r;
      /** @type {Record<string, any>} */
      const flat = { ...summary };
      for (const row of rows)
        flat[`d=${row.distance}`] =
          `${row.adaptiveTriangles} tri (levels ${row.levels}), ${row.adaptiveMs.toFixed(2)} ms; uniform ${row.uniformMs.toFixed(2)} ms; three.js ${row.threeMs.toFixed(2)} ms`;
      report('Teapot by the view (1/2 px) along a camera path, 512x512', flat, [
        [
          'equal maximum error: both <= 0.5 px, uniform one level coarser > 0.5 px',
          r.maxAdaptiveDeviationPx <= 0.5 &&
            r.maxUniformDeviationPx <= 0.5 &&
            r.oneCoarserUniformDeviationPx > 0.5,
        ],
        ['<= 0.5x the frame time of uniform of equal error', r.adaptiveOverUniform <= 0.5],
        ['<= 0.5x the frame time of three.js at that level', r.adaptiveOverThree <= 0.5],
      ]);
    }
    {
      // The normal at each fragment (PATCH_NORMALS) against interpolated normals of equal error.
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/bench.html', site.url).href);
      await page.waitForFunction('window.benchReady === true', { timeout: 60_000 });
      const r = await page.evaluate(() => window.runPatchNormalBench());
      await page.close();
      /** @type {Record<string, any>} */
      const flat = {
        halfPixel: `${r.halfPixelTriangles} tri (levels ${r.halfPixelLevels}); interpolated normals: max ${r.halfPixelInterpolatedError.max}, ${(100 * r.halfPixelInterpolatedError.overShare).toFixed(2)} % over 1 level`,
      };
      for (const x of r.uniform)
        flat[`level ${x.level}`] =
          `${x.triangles} tri: interpolated normals max ${x.max}, ${(100 * x.overShare).toFixed(2)} % over 1 level`;
      flat.withinLevel = `${r.withinLevel} (${r.withinTriangles} tri), ${r.withinMs.toFixed(2)} ms`;
      flat.fragmentMs = r.fragmentMs.toFixed(2);
      flat.interpolatedMs = r.interpolatedMs.toFixed(2);
      flat.withinMaxLevel = `${r.withinMaxLevel} (${r.withinMaxTriangles} tri), ${r.withinMaxMs.toFixed(2)} ms`;
      flat.fragmentOverWithin = r.fragmentOverWithin.toFixed(2);
      flat.fragmentOverWithinMax = r.fragmentOverWithinMax.toFixed(2);
      flat.threeMs = r.threeMs.toFixed(2);
      flat.fragmentOverThree = r.fragmentOverThree.toFixed(2);
      flat.fragmentOverInterpolated = r.fragmentOverInterpolated.toFixed(2);
      report('Teapot 512x512: the normal at each fragment, or interpolated to within 1/255', flat, [
        [
          '<= 0.5x the frame time of uniform of equal maximum error (no pixel over 1 level)',
          r.fragmentOverWithinMax <= 0.5,
        ],
        ['<= 0.5x the frame time of three.js at that level', r.fragmentOverThree <= 0.5],
      ]);
    }
    {
      // Where the dense path (the position recovered from depth) starts to pay: reported, and
      // set against the bench's DENSE_TRIANGLES (tests/probe/bench.js).
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/bench.html', site.url).href);
      await page.waitForFunction('window.benchReady === true', { timeout: 60_000 });
      const d = await page.evaluate(() => window.runDenseBench());
      await page.close();
      /** @type {Record<string, any>} */
      const r = { DENSE_TRIANGLES: d.denseTriangles };
      for (const x of d.rows)
        r[`level ${x.level}`] =
          `${x.triangles} tri: interpolated ${x.interpolatedMs.toFixed(1)} ms, recovered ${x.recoveredMs.toFixed(1)} ms (${x.recoveredOverInterpolated.toFixed(2)}x)`;
      const first = d.rows.find((/** @type {any} */ x, /** @type {number} */ i) =>
        d.rows.slice(i).every((/** @type {any} */ y) => y.recoveredOverInterpolated < 1),
      );
      r.recoveredCheaperFrom = first ? `${first.triangles} triangles` : 'never, up to level 64';
      report('Phong teapot 512x512: position interpolated or recovered from depth', r, []);
    }
    for (const [level, target] of /** @type {[number, number][]} */ ([
      [10, 0.85],
      [60, 0.95],
    ])) {
      const page = await browser.newPage();
      await page.goto(new URL('tests/probe/bench.html', site.url).href);
      await page.waitForFunction('window.benchReady === true', { timeout: 60_000 });
      const r = await page.evaluate((l) => window.runBench({ level: l }), level);
      await page.close();
      const ratio = r.oursOverThree;
      // Gouraud against Phong is reported, not a target: which is cheaper depends on triangles
      // against pixels (the compare page's "Phong costs more, when" sweep measures where).
      report(`Phong teapot 512x512, level ${level}`, r, [
        [`Phong frame time <= ${target}x three.js MeshPhongMaterial`, ratio <= target],
      ]);
    }
  } finally {
    await browser.close();
    removeProfile(args);
    await site.close();
  }
}
