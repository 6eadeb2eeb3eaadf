/**
 * Find the system's Chromium (never download one): $CHROME_PATH, then /usr/bin/chromium,
 * chromium-browser, google-chrome on PATH. When none is found and we run as root with apt-get,
 * install Debian's `chromium` and say so; otherwise stop with one line naming what to install.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const CANDIDATES = ['/usr/bin/chromium', 'chromium', 'chromium-browser', 'google-chrome'];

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

export function ensureChromium() {
  const found = findChromium();
  if (found) return found;
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (isRoot && which('apt-get')) {
    console.log(
      '[shading-lab] No Chromium found: installing Debian\'s "chromium" with apt-get (one time).',
    );
    execFileSync('apt-get', ['update', '-qq'], { stdio: 'inherit' });
    execFileSync('apt-get', ['install', '-y', '-qq', 'chromium'], {
      stdio: 'inherit',
      env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
    });
    const p = findChromium();
    if (p) return p;
  }
  throw new Error(
    'No Chromium found: install Debian\'s "chromium" (apt-get install chromium) or set CHROME_PATH.',
  );
}

/** The launch flags for headless Chromium on SwiftShader (WebGL 2 without a GPU). */
export function chromiumArgs() {
  return [
    '--headless',
    '--no-sandbox',
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--no-first-run',
    '--hide-scrollbars',
    '--force-color-profile=srgb',
    `--user-data-dir=${mkdtempSync(join(tmpdir(), 'shading-lab-chromium-'))}`,
  ];
}
