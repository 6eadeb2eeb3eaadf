/**
 * A page's deferred measurement (app/measureLater.js): once, after the first frame, never in a
 * capture, never on a page that went away or a lost context (a page switch drops it on purpose),
 * and a failure goes to the status line, not out as an uncaught error.
 */
import { describe, it, expect } from 'vitest';
import { measureLater } from '../../src/app/measure/measureLater.js';

const tick = () => new Promise((r) => setTimeout(r, 5));
const fakeCtx = (/** @type {{ capture?: boolean, lost?: boolean }} */ o = {}) => {
  const controller = new AbortController();
  /** @type {any[]} */
  const messages = [];
  return {
    controller,
    messages,
    ctx: /** @type {any} */ ({
      capture: !!o.capture,
      signal: controller.signal,
      scene: { lost: !!o.lost, gpuIdle: () => Promise.resolve() },
      status: (/** @type {any} */ m) => messages.push(m),
    }),
  };
};

describe('measureLater', () => {
  it('runs once after being scheduled, however often the page draws', async () => {
    const { ctx } = fakeCtx();
    let runs = 0;
    const later = measureLater(ctx, () => runs++);
    later.schedule();
    later.schedule();
    expect(runs).toBe(0); // not inside the frame that scheduled it
    await tick();
    expect(runs).toBe(1);
  });

  it('not in a capture (until asked), not after unmount, not on a lost context', async () => {
    let runs = 0;
    const capture = fakeCtx({ capture: true });
    const a = measureLater(capture.ctx, () => runs++);
    a.schedule();
    await tick();
    expect(runs).toBe(0);
    await a.run(); // once the GPU has drawn what it was given (here at once)
    expect(runs).toBe(1);
    const gone = fakeCtx();
    measureLater(gone.ctx, () => runs++).schedule();
    gone.controller.abort();
    const lost = fakeCtx({ lost: true });
    measureLater(lost.ctx, () => runs++).schedule();
    await tick();
    expect(runs).toBe(1);
  });

  it('a failure is a status message, in both languages', async () => {
    const { ctx, messages } = fakeCtx();
    measureLater(ctx, () => {
      throw new Error('no RGBA32F render targets');
    }).schedule();
    await tick();
    expect(messages).toEqual([
      {
        pt: 'A medição falhou: no RGBA32F render targets',
        en: 'The measurement failed: no RGBA32F render targets',
      },
    ]);
  });
});
