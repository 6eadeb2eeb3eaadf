// The frame-time harness gives the event loop back between its timed frames, lets the GPU finish
// what the page gave it meanwhile before timing the next, and stops with its page.
import { describe, expect, it } from 'vitest';
import { createFrameTimer } from '../../src/gl/frameTimer.js';

/** A context without timer queries; lost while `lost()` says so. */
const fakeGl = (lost = () => false) =>
  /** @type {WebGL2RenderingContext} */ (
    /** @type {unknown} */ ({ getExtension: () => null, isContextLost: lost })
  );

/** Variants that log their draws and finishes, and a macrotask's turns, in one list. */
function logged(names = ['a', 'b']) {
  /** @type {string[]} */
  const log = [];
  const variants = names.map((name) => ({
    name,
    draw: () => void log.push(`draw ${name}`),
    finish: () => void log.push(`finish ${name}`),
  }));
  return { log, variants };
}

describe('frame timer', () => {
  it('gives the event loop back between frames, and the GPU finishes before the next is timed', async () => {
    const { log, variants } = logged();
    const page = setInterval(() => log.push('page'), 0);
    const t = await createFrameTimer(fakeGl()).time(variants, { rounds: 3, warmup: 1, slice: 0 });
    clearInterval(page);
    expect(t.stopped).toBe(false);
    expect(t.yields).toBe(8);
    expect(t.wall.a).toHaveLength(3);
    // The page ran between timed frames, and every frame after a turn of the page starts with
    // the GPU's work finished (a read-back) before its clock starts.
    expect(log.filter((e) => e === 'page').length).toBeGreaterThan(1);
    for (let i = 0; i < log.length; i++)
      if (log[i] === 'page' && log[i + 1]?.startsWith('draw')) throw new Error(log.join(', '));
  });

  it('after each turn of the page, an untimed frame of the variant before its timed one', async () => {
    const { log, variants } = logged();
    const t = await createFrameTimer(fakeGl()).time(variants, {
      rounds: 2,
      warmup: 0,
      slice: 0,
      rewarm: 1,
    });
    expect(t.yields).toBe(4);
    expect(t.wall.a).toHaveLength(2);
    // Each frame: the page's work finished, one untimed frame, then the timed one.
    expect(log.slice(0, 5)).toEqual(['finish a', 'draw a', 'finish a', 'draw a', 'finish a']);
    expect(log.filter((e) => e.startsWith('draw'))).toHaveLength(8);
    const none = logged();
    await createFrameTimer(fakeGl()).time(none.variants, {
      rounds: 2,
      warmup: 0,
      slice: 0,
      rewarm: 0,
    });
    expect(none.log.filter((e) => e.startsWith('draw'))).toHaveLength(4);
  });

  it('runs without a break when the slice is never reached', async () => {
    const { log, variants } = logged();
    setTimeout(() => log.push('page'), 0);
    const t = await createFrameTimer(fakeGl()).time(variants, {
      rounds: 3,
      slice: Infinity,
    });
    expect(t.yields).toBe(0);
    expect(log).not.toContain('page');
    expect(log).toHaveLength(16);
  });

  it('stops when the page goes, its rounds kept in pairs', async () => {
    const { log, variants } = logged(['a', 'b', 'c']);
    let draws = 0;
    for (const v of variants) {
      const d = v.draw;
      v.draw = () => void (draws++, d());
    }
    const t = await createFrameTimer(fakeGl()).time(variants, {
      rounds: 10,
      warmup: 0,
      slice: 0,
      rewarm: 0,
      stop: () => draws >= 7,
    });
    expect(t.stopped).toBe(true);
    expect(draws).toBe(7);
    expect(log.filter((e) => e.startsWith('draw'))).toHaveLength(7);
    // Round 3 was cut after its first variant: two whole rounds remain for each.
    expect([t.wall.a.length, t.wall.b.length, t.wall.c.length]).toEqual([2, 2, 2]);
  });

  it('stops when its scene goes, and on a context lost even when it comes back', async () => {
    let sceneGone = false;
    const { variants } = logged();
    variants[0].draw = () => void (sceneGone = true);
    const timer = createFrameTimer(fakeGl(), { stop: () => sceneGone });
    expect((await timer.time(variants, { rounds: 5, slice: 0, rewarm: 0 })).stopped).toBe(true);

    let checks = 0;
    // Lost once, for one look, then restored: a run that saw it lost does not go on.
    const gl = fakeGl(() => ++checks === 4);
    const after = logged();
    const t = await createFrameTimer(gl).time(after.variants, { rounds: 5, slice: 0, rewarm: 0 });
    expect(t.stopped).toBe(true);
    expect(after.log.filter((e) => e.startsWith('draw'))).toEqual(['draw a']);
  });
});
