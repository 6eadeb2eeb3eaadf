import { describe, it, expect } from 'vitest';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromiumArgs, removeProfile, RENDERERS } from '../support/chromium.js';

describe('the browser suite launch flags (tests/support/chromium.js)', () => {
  it('give each launch a fresh profile, and removeProfile takes it away after the run', () => {
    const a = chromiumArgs(RENDERERS.swiftshader);
    const b = chromiumArgs(RENDERERS.llvmpipe);
    const dir = (/** @type {string[]} */ args) =>
      args.find((x) => x.startsWith('--user-data-dir='))?.slice('--user-data-dir='.length) ?? '';
    expect(dir(a)).not.toBe(dir(b));
    expect([existsSync(dir(a)), existsSync(dir(b))]).toEqual([true, true]);
    removeProfile(a);
    removeProfile(b);
    expect([existsSync(dir(a)), existsSync(dir(b))]).toEqual([false, false]);
  });

  it('removeProfile leaves alone a folder it did not make (in the temporary folder or not)', () => {
    const here = mkdtempSync(join(tmpdir(), 'shading-lab-not-a-profile-'));
    try {
      removeProfile([`--user-data-dir=${here}`]);
      expect(existsSync(here)).toBe(true);
    } finally {
      rmSync(here, { recursive: true, force: true });
    }
  });

  it('turn off what a headless window does not need: the back-forward cache, the omnibox popup', () => {
    const args = chromiumArgs(RENDERERS.swiftshader);
    removeProfile(args);
    const features = args.find((x) => x.startsWith('--disable-features='));
    expect(features?.split('=')[1].split(',')).toEqual(
      expect.arrayContaining([
        'BackForwardCache',
        'WebUIOmniboxPopup',
        'WebUIOmniboxAimPopup',
        'SpareRendererForSitePerProcess',
      ]),
    );
  });
});
