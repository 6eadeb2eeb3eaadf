/**
 * The system's Chromium and the software renderer it draws WebGL with, in one place.
 *
 * Find the browser (never download one): $CHROME_PATH, then /usr/bin/chromium, chromium-browser,
 * google-chrome on PATH. When none is found and we run as root with apt-get, install Debian's
 * `chromium` (and, for llvmpipe, Mesa's EGL and DRI drivers) and say so; otherwise stop with one
 * line naming what to install.
 *
 * The renderer is chosen by one environment variable, LAB_RENDERER:
 * - `swiftshader` (the default): ANGLE on Vulkan on SwiftShader;
 * - `llvmpipe`: ANGLE on OpenGL ES on Mesa's llvmpipe, through EGL, with no X server.
 * Each has the renderer string it must report; a browser that reports another one (a silent
 * fallback) stops the suite with one line.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, dirname, join } from 'node:path';

const CANDIDATES = ['/usr/bin/chromium', 'chromium', 'chromium-browser', 'google-chrome'];

/** @typedef {{ name: string, flags: string[], expect: RegExp, debian: string[] }} Renderer */

/** @type {Record<string, Renderer>} */
export const RENDERERS = {
  swiftshader: {
    name: 'swiftshader',
    flags: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    expect: /SwiftShader/,
    debian: ['chromium'],
  },
  llvmpipe: {
    name: 'llvmpipe',
    flags: ['--use-angle=gl-egl', '--ignore-gpu-blocklist'],
    expect: /llvmpipe/,
    // Mesa's EGL vendor library and its DRI drivers (llvmpipe is in swrast_dri.so).
    debian: ['chromium', 'libegl-mesa0', 'libgl1-mesa-dri'],
  },
};

/** The renderer LAB_RENDERER names (swiftshader when unset); an unknown name throws. */
export function selectedRenderer() {
  const name = process.env.LAB_RENDERER || 'swiftshader';
  const r = RENDERERS[name];
  if (!r) {
    throw new Error(
      `LAB_RENDERER=${name} is not a renderer here: use ${Object.keys(RENDERERS).join(' or ')}`,
    );
  }
  return r;
}

function which(/** @type {string} */ name) {
  if (name.startsWith('/')) return existsSync(name) ? name : null;
  const r = spawnSync('sh', ['-c', `command -v ${name}`], { encoding: 'utf8' });
  return r.status === 0 ? r.stdout.trim() || null : null;
}

export function findChromium() {
  const env = process.env.CHROME_PATH;
  if (env) {
    if (!existsSync(env)) throw new Error(`CHROME_PATH=${env} does not exist`);
    return env;
  }
  for (const c of CANDIDATES) {
    const p = which(c);
    if (p) return p;
  }
  return null;
}

/**
 * The Debian packages besides the browser that `renderer` needs and dpkg says are missing (none
 * when this is not a Debian system: the renderer check then says what is wrong).
 * @param {Renderer} renderer
 */
function missingPackages(renderer) {
  if (!which('dpkg-query')) return [];
  return renderer.debian.filter((p) => {
    if (p === 'chromium') return false;
    const r = spawnSync('dpkg-query', ['-W', '-f=${Status}', p], { encoding: 'utf8' });
    return !(r.status === 0 && r.stdout.includes('install ok installed'));
  });
}

/** The browser's path, installing Debian's packages for `renderer` when we can. */
export function ensureChromium(renderer = selectedRenderer()) {
  let found = findChromium();
  if (found && missingPackages(renderer).length === 0) return found;
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot && which('apt-get')) {
    const packages = found ? missingPackages(renderer) : renderer.debian;
    console.log(
      `[shading-lab] Installing Debian's ${packages.join(', ')} with apt-get (one time) for ${renderer.name}.`,
    );
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    execFileSync('apt-get', ['update', '-qq'], { stdio: 'inherit', env });
    execFileSync('apt-get', ['install', '-y', '-qq', ...packages], { stdio: 'inherit', env });
    found = findChromium();
    if (found && missingPackages(renderer).length === 0) return found;
  }
  throw new Error(
    found
      ? `${renderer.name} needs Debian's ${missingPackages(renderer).join(', ')}: apt-get install ${renderer.debian.join(' ')}`
      : `No Chromium found: install Debian's "chromium" (apt-get install ${renderer.debian.join(' ')}) or set CHROME_PATH.`,
  );
}

/** The name each fresh profile starts with: `removeProfile` removes only such folders. */
const PROFILE_PREFIX = 'shading-lab-chromium-';

/** The launch flags for headless Chromium with WebGL 2 on `renderer`, and a fresh profile. */
export function chromiumArgs(renderer = selectedRenderer()) {
  return [
    '--headless',
    '--no-sandbox',
    ...renderer.flags,
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    // The page's text and panels are rasterised on the CPU; WebGL still draws on the renderer
    // named above, and layers are still composited on it (software compositing would read each
    // WebGL frame back and block the page while a long frame runs, which the editor's "frame
    // still running" notice must not). Rasterising pages through the software GPU cost the GPU
    // process about 0.2 s of CPU a capture (955 ms against 755 ms).
    '--disable-gpu-rasterization',
    // No back-forward cache: a page the suite leaves (a test's close() goes to about:blank) would
    // stay alive, frozen with its WebGL context, and the next page of that tab would need a new
    // renderer process (measured: 24 new renderers in 12 loads, none without the cache; a load and
    // its leaving cost 0.78 s and 1.3 CPU-s with it, 0.5 s and 0.85 CPU-s without).
    //
    // No omnibox popup pages: each new window of this Chromium (156) preloads its address bar's
    // popup as two WebUI pages (chrome://omnibox-popup.top-chrome) in a renderer of their own,
    // though headless shows no address bar (measured: 1.4 to 1.6 CPU-s a new window with them,
    // 0.6 to 0.8 without).
    //
    // No spare renderer: Chromium keeps a renderer process warm for the next navigation, made for
    // one browser context; with two test files' contexts loading pages at once, each page load
    // started a new spare that was thrown away unused, 0.1 CPU-s each (measured: 316 renderers in a browser run of 56
    // windows; two files of 8 loads each, 30 renderers and 18.1 s; without the spare, 3 renderers
    // and 13.5 s; the whole browser run 360 s to 325 s, 662 to 603 CPU-s).
    '--disable-features=BackForwardCache,WebUIOmniboxPopup,WebUIOmniboxAimPopup,SpareRendererForSitePerProcess',
    '--no-first-run',
    '--hide-scrollbars',
    '--force-color-profile=srgb',
    `--user-data-dir=${mkdtempSync(join(tmpdir(), PROFILE_PREFIX))}`,
  ];
}

/**
 * Remove the fresh profile `chromiumArgs` made (call it once the browser has closed), so that
 * runs leave no profiles behind in the temporary folder (about 4.5 MB each).
 * @param {string[]} args  the arguments the browser was launched with
 */
export function removeProfile(args) {
  const dir = args.find((a) => a.startsWith('--user-data-dir='))?.slice('--user-data-dir='.length);
  // Only a profile chromiumArgs made: a folder of the temporary folder with its prefix (the
  // repository itself may be in the temporary folder, as CI's clean clone is).
  if (dir && dirname(dir) === tmpdir() && basename(dir).startsWith(PROFILE_PREFIX))
    rmSync(dir, { recursive: true, force: true });
}

/**
 * Ask the browser for its WebGL 2 renderer string; throw one line when there is no WebGL 2 or
 * the string is not `renderer`'s.
 * @param {import('puppeteer-core').Browser} browser
 * @param {Renderer} renderer
 */
export async function checkRenderer(browser, renderer) {
  const page = await browser.newPage();
  try {
    const got = await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2');
      if (!gl) return null;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    });
    if (got === null) {
      throw new Error(`[shading-lab] ${renderer.name}: this Chromium gives no WebGL 2 context.`);
    }
    if (!renderer.expect.test(got)) {
      throw new Error(
        `[shading-lab] expected the ${renderer.name} renderer, the browser reports "${got}".`,
      );
    }
    return got;
  } finally {
    await page.close();
  }
}
