/**
 * Capture a page's canvas and compare it with its reference PNG (pixelmatch). On failure the
 * actual image and the diff are written to tests/screens/out/<renderer>/. `UPDATE_SCREENS=1`
 * rewrites the references instead (a deliberate act: say why in the commit).
 *
 * One set of references per renderer (tests/screens/ref/<renderer>/): SwiftShader and llvmpipe
 * differ by a level of rounding over whole gradients (up to 1.6 % of a page's pixels), while the
 * thresholds must catch a 10 % change of one lighting term, which can touch fewer pixels than that.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { THRESHOLDS } from '../screens/thresholds.js';
import { selectedRenderer } from './chromium.js';

const ROOT = new URL('../screens/', import.meta.url).pathname;
const RENDERER = selectedRenderer().name;
export const REF_DIR = join(ROOT, 'ref', RENDERER);
export const OUT_DIR = join(ROOT, 'out', RENDERER);
export const UPDATING = process.env.UPDATE_SCREENS === '1';

/** Read the page's canvas (capture mode keeps the drawing buffer) as a decoded PNG. */
export async function captureCanvas(/** @type {import('puppeteer-core').Page} */ page) {
  const dataUrl = await page.$eval('canvas[data-testid="canvas"]', (c) =>
    /** @type {HTMLCanvasElement} */ (c).toDataURL('image/png'),
  );
  return PNG.sync.read(Buffer.from(dataUrl.split(',')[1], 'base64'));
}

/**
 * @param {PNG} a
 * @param {PNG} b
 * @returns {{ diffPixels: number, ratio: number, diff: PNG|null, sizeMismatch: boolean }}
 */
export function diffImages(a, b) {
  if (a.width !== b.width || a.height !== b.height) {
    return { diffPixels: Infinity, ratio: 1, diff: null, sizeMismatch: true };
  }
  const diff = new PNG({ width: a.width, height: a.height });
  const diffPixels = pixelmatch(a.data, b.data, diff.data, a.width, a.height, {
    threshold: THRESHOLDS.pixelThreshold,
    includeAA: THRESHOLDS.includeAA,
  });
  return { diffPixels, ratio: diffPixels / (a.width * a.height), diff, sizeMismatch: false };
}

/** Whether a diff is within the thresholds. */
export function withinThresholds(/** @type {{ ratio: number, sizeMismatch: boolean }} */ d) {
  return !d.sizeMismatch && d.ratio <= THRESHOLDS.maxDiffRatio;
}

/**
 * Compare with (or, when updating, write) the reference `name`.png.
 * @param {PNG} actual
 * @param {string} name
 * @returns {{ ok: boolean, message: string }}
 */
export function matchReference(actual, name) {
  const refPath = join(REF_DIR, `${name}.png`);
  if (UPDATING) {
    mkdirSync(REF_DIR, { recursive: true });
    writeFileSync(refPath, PNG.sync.write(actual));
    return { ok: true, message: `wrote ${refPath}` };
  }
  if (!existsSync(refPath)) {
    return {
      ok: false,
      message: `no reference ${refPath}: run "LAB_RENDERER=${RENDERER} npm run screens:update" on purpose`,
    };
  }
  const ref = PNG.sync.read(readFileSync(refPath));
  const d = diffImages(actual, ref);
  if (withinThresholds(d)) return { ok: true, message: `${d.diffPixels} pixels differ` };
  mkdirSync(OUT_DIR, { recursive: true });
  writeFileSync(join(OUT_DIR, `${name}.actual.png`), PNG.sync.write(actual));
  if (d.diff) writeFileSync(join(OUT_DIR, `${name}.diff.png`), PNG.sync.write(d.diff));
  return {
    ok: false,
    message: d.sizeMismatch
      ? `${name}: size ${actual.width}x${actual.height} differs from the reference ${ref.width}x${ref.height}`
      : `${name}: ${d.diffPixels} pixels (${(d.ratio * 100).toFixed(3)}%) differ, more than ${(THRESHOLDS.maxDiffRatio * 100).toFixed(3)}%; see tests/screens/out/${RENDERER}/${name}.{actual,diff}.png`,
  };
}
