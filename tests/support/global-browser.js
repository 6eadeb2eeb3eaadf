/**
 * Browser-suite global set-up: find (or install) Chromium, serve the site, launch the browser once
 * on the renderer LAB_RENDERER names, and check that the browser reports that renderer (one clear
 * line, and no test runs, when WebGL 2 or the renderer is missing). Tests connect with
 * `inject('wsEndpoint')`, load pages from `inject('baseUrl')`, and each test file checks
 * `inject('renderer')` again (tests/support/renderer-check.js).
 */
import puppeteer from 'puppeteer-core';
import {
  ensureChromium,
  chromiumArgs,
  checkRenderer,
  removeProfile,
  selectedRenderer,
} from './chromium.js';
import { startSite } from './server.js';

/** @param {import('vitest/node').TestProject} project */
export default async function setup(project) {
  const renderer = selectedRenderer();
  const executablePath = ensureChromium(renderer);
  const site = await startSite();
  const args = chromiumArgs(renderer);
  const browser = await puppeteer.launch({ executablePath, args, headless: true });
  try {
    const rendererString = await checkRenderer(browser, renderer);
    console.log(`[shading-lab] browser suite on ${renderer.name}: ${rendererString}`);
    project.provide('renderer', { name: renderer.name, string: rendererString });
  } catch (e) {
    await browser.close();
    removeProfile(args);
    await site.close();
    throw e;
  }
  project.provide('wsEndpoint', browser.wsEndpoint());
  project.provide('baseUrl', site.url);
  return async () => {
    await browser.close();
    removeProfile(args);
    await site.close();
  };
}
