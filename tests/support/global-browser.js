/**
 * Browser-suite global set-up: find (or install) Chromium, serve the site, launch the browser once.
 * Tests connect to it with `inject('wsEndpoint')` and load pages from `inject('baseUrl')`.
 */
import puppeteer from 'puppeteer-core';
import { ensureChromium, chromiumArgs } from './chromium.js';
import { startSite } from './server.js';

/** @param {import('vitest/node').TestProject} project */
export default async function setup(project) {
  const executablePath = ensureChromium();
  const site = await startSite();
  const browser = await puppeteer.launch({ executablePath, args: chromiumArgs(), headless: true });
  project.provide('wsEndpoint', browser.wsEndpoint());
  project.provide('baseUrl', site.url);
  return async () => {
    await browser.close();
    await site.server.close();
  };
}
