import { describe, it, expect } from 'vitest';
import {
  quantile,
  summarize,
  costAbove,
  formatCost,
  formatTime,
  timersAgree,
  timersTrack,
  believedTimes,
  GPU_RESOLUTION,
  dearer,
  crossover,
  paretoFront,
} from '../../src/app/measure/stats.js';

describe('time statistics a page shows', () => {
  it('quantiles interpolate between order statistics; summaries ignore non-finite samples', () => {
    expect(quantile([1, 2, 3, 4], 0.5)).toBe(2.5);
    expect(quantile([1, 2, 3, 4], 0.25)).toBe(1.75);
    expect(quantile([5], 0.75)).toBe(5);
    const s = summarize([4, NaN, 1, 3, 2, Infinity]);
    expect(s).toEqual({ n: 4, median: 2.5, q1: 1.75, q3: 3.25, iqr: 1.5 });
    expect(summarize([]).n).toBe(0);
  });

  it('a cost is taken round by round, and below the noise it is never a negative number', () => {
    // Drift: both grow by 1 ms a round; the paired cost is exactly 0.5.
    const base = [1, 2, 3, 4, 5, 6];
    const a = base.map((v) => v + 0.5);
    const c = costAbove(a, base, 0.1);
    expect(c.median).toBeCloseTo(0.5, 12);
    expect(c.belowNoise).toBe(false);
    expect(formatCost(c).en).toBe('+0.50 ms ± 0.00');
    expect(formatCost(c).pt).toBe('+0,50 ms ± 0,00');
    // Gouraud "−2.00 ms above unlit" on a busy machine: now "below noise".
    const noisy = costAbove([3, 1, 9, 2], [5, 4, 3, 6], 0.1);
    expect(noisy.median).toBeLessThan(0);
    expect(noisy.belowNoise).toBe(true);
    expect(formatCost(noisy).en).toMatch(/^below noise \(< \d+\.\d+ ms\)$/);
    expect(formatCost(noisy).pt).toMatch(/^abaixo do ruído \(< \d+,\d+ ms\)$/);
    // Under the clock's resolution: below noise even without spread.
    expect(costAbove([1.05, 1.05], [1, 1], 0.1).belowNoise).toBe(true);
    expect(formatTime(summarize([]))).toBe('—');
  });

  it('a timer query above the wall clock of the same frames is not believed', () => {
    const wall = summarize([2, 2.2, 2.1]);
    expect(timersAgree(summarize([1.5, 1.6, 1.7]), wall, 0.1)).toBe(true);
    expect(timersAgree(summarize([5, 5, 5]), wall, 0.1)).toBe(false);
    expect(timersAgree(summarize([]), wall, 0.1)).toBe(false);
  });

  it('says which of two costs more beyond the noise, and where a sweep crosses over', () => {
    expect(dearer([3, 3.1, 3, 3.2], [1, 1.1, 1, 1], 0.1)).toBe('a');
    expect(dearer([1, 1.1, 1, 1], [3, 3.1, 3, 3.2], 0.1)).toBe('b');
    expect(dearer([1, 1.05, 0.95, 1], [1, 0.95, 1.05, 1], 0.1)).toBe('tie');
    expect(crossover([1, 2, 4, 8, 16], ['a', 'a', 'tie', 'b', 'b'])).toEqual({
      lastA: 2,
      firstB: 8,
    });
    expect(crossover([1, 2, 4], ['b', 'a', 'a'])).toBeNull();
    expect(crossover([1, 2], ['a', 'tie'])).toBeNull();
  });

  it('the Pareto front keeps the points nothing beats on both time and error', () => {
    const pts = [
      { x: 1, y: 10 },
      { x: 2, y: 5 },
      { x: 3, y: 6 }, // beaten by (2, 5)
      { x: 4, y: 1 },
      { x: 4, y: 2 }, // beaten by (4, 1)
      { x: NaN, y: 0 },
      { x: 0.5, y: 10 }, // beats (1, 10)
    ];
    expect(paretoFront(pts)).toEqual([6, 1, 3]);
  });

  it('believes the timer query only when every variant is under its wall clock', () => {
    const wall = { a: [2, 2.1, 2.2], b: [3, 3.1, 3.2] };
    const ok = believedTimes({ wall, gpu: { a: [1, 1, 1], b: [2, 2, 2] }, resolution: 0.1 });
    expect([ok.method, ok.useGpu, ok.resolution, ok.samples.a]).toEqual([
      'timer query',
      true,
      GPU_RESOLUTION,
      [1, 1, 1],
    ]);
    const off = believedTimes({ wall, gpu: { a: [1, 1, 1], b: [9, 9, 9] }, resolution: 0.1 });
    expect([off.method, off.resolution, off.samples]).toEqual(['read-back', 0.1, wall]);
    expect(believedTimes({ wall, gpu: null, resolution: 0.1 }).method).toBe('read-back');
  });

  it('does not believe a timer query that reads zero or less than any drawn frame takes', () => {
    const wall = summarize([2, 2.1, 2.2]);
    expect(timersAgree(summarize([0, 0, 0]), wall, 0.1)).toBe(false);
    // llvmpipe's: 2 µs for a frame of 2 ms by the read-back.
    expect(timersAgree(summarize([0.002, 0.002, 0.003]), wall, 0.1)).toBe(false);
    expect(timersAgree(summarize([0.05, 0.05, 0.05]), wall, 0.1)).toBe(true);
    const walls = { a: [2, 2.1, 2.2], b: [4, 4.1, 4.2] };
    const llvmpipe = believedTimes({
      wall: walls,
      gpu: { a: [0.002, 0.002, 0.002], b: [0.002, 0.003, 0.002] },
      resolution: 0.1,
    });
    expect([llvmpipe.method, llvmpipe.useGpu, llvmpipe.samples]).toEqual([
      'read-back',
      false,
      walls,
    ]);
  });

  it('does not believe a timer query that misses what the read-back sees between variants', () => {
    const s = (/** @type {number[]} */ v) => summarize(v);
    const wall = { a: s([2, 2.1, 2.2]), b: s([6, 6.1, 6.2]) };
    // 4 ms apart by the read-back, 0.05 ms by the query: it did not time the drawing.
    expect(timersTrack({ a: s([0.5, 0.5, 0.5]), b: s([0.55, 0.55, 0.55]) }, wall, 0.1)).toBe(false);
    expect(timersTrack({ a: s([0.5, 0.5, 0.5]), b: s([4, 4, 4]) }, wall, 0.1)).toBe(true);
    // Within the read-back's noise the query is free to see no difference.
    const close = { a: s([2, 2.5, 3]), b: s([2.2, 2.7, 3.2]) };
    expect(timersTrack({ a: s([1, 1, 1]), b: s([1, 1, 1]) }, close, 0.1)).toBe(true);
    const missed = believedTimes({
      wall: { a: [2, 2.1, 2.2], b: [6, 6.1, 6.2] },
      gpu: { a: [0.5, 0.5, 0.5], b: [0.55, 0.55, 0.55] },
      resolution: 0.1,
    });
    expect(missed.method).toBe('read-back');
  });
});
