/**
 * "Only what the scene requires", checked on an open page (with the WebGL witness installed,
 * openPage's `trace`): each mesh carries exactly the attributes its programs read; a redraw with
 * nothing changed makes no redundant GL state call and no redundant uniform upload, and the
 * renderer's own count of state changes is the witness's; a frame of one draw makes no state
 * call at all.
 */
import { expect } from 'vitest';

/**
 * @param {import('puppeteer-core').Page} page
 * @param {string} name  for the messages
 */
export async function expectMinimal(page, name) {
  const r = await page.evaluate(async () => {
    const lab = /** @type {any} */ (window).__lab;
    const trace = /** @type {any} */ (window).__glTrace;
    // Call it right after the page's first frame (before any probe, which resets the state):
    // the next frame is a redraw with nothing changed.
    trace.reset();
    await lab.nextFrame();
    return {
      report: lab.sceneReport(),
      stateCalls: trace.stateCalls,
      redundant: trace.redundant,
      uniformRedundant: trace.uniformRedundant,
      byName: trace.byName,
    };
  });
  expect(r.report.programs.length, `${name}: programs`).toBeGreaterThan(0);
  for (const m of r.report.meshes) {
    // No normals for an unlit mesh, no uvs or tangents that nothing samples.
    expect(m.attributes, `${name}: ${m.label}`).toEqual(m.needs);
    expect(m.bytes).toBeGreaterThan(0);
  }
  expect(r.redundant, `${name}: redundant state calls ${JSON.stringify(r.byName)}`).toBe(0);
  expect(r.uniformRedundant, `${name}: redundant uniform uploads`).toBe(0);
  expect(r.report.frame.stateChanges, `${name}: the renderer's count`).toBe(r.stateCalls);
  if (r.report.frame.draws === 1)
    expect(r.stateCalls, `${name}: one draw: ${JSON.stringify(r.byName)}`).toBe(0);
}
