/**
 * Set-up file of every browser test file: the shared browser must be on the renderer this run
 * asked for (LAB_RENDERER). The global set-up already refused to start otherwise; this keeps a
 * test file from running against a browser some other set-up provided.
 */
import { beforeAll, inject } from 'vitest';
import { selectedRenderer } from './chromium.js';

beforeAll(() => {
  const want = selectedRenderer();
  const got = inject('renderer');
  if (!got || got.name !== want.name || !want.expect.test(got.string)) {
    throw new Error(
      `[shading-lab] this run expects ${want.name}; the browser reports "${got?.string ?? 'nothing'}".`,
    );
  }
});
