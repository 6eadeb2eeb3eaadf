/**
 * The scene builders' one way to draw (src/app/scene/drawItem.js): every field of the item is
 * written by every draw, so nothing of the last draw (its textures, target, state, program)
 * reaches the next, and the same record is reused (no allocation a draw).
 */
import { describe, it, expect } from 'vitest';
import { createDrawItem } from '../../src/app/scene/drawItem.js';
import { DEFAULT_STATE, NO_CULL } from '../../src/gl/renderer.js';

describe('createDrawItem', () => {
  it('writes the whole item on every draw, into the same record', () => {
    /** @type {any[]} */
    const seen = [];
    const scene = /** @type {any} */ ({
      draw: (/** @type {any} */ item) => seen.push({ ...item, self: item }),
    });
    const d = createDrawItem(scene, 'mesh');
    const mesh = { positions: new Float32Array(9) };
    const program = /** @type {any} */ ({ program: {}, uniforms: new Map() });
    const features = /** @type {any} */ ({ shading: 'phong', lights: 1 });
    const textures = { map: /** @type {any} */ ({ texture: {} }) };
    const target = /** @type {any} */ ({ framebuffer: {} });
    d.draw(mesh, [0, 0, 4, 4], program, { a: 1 }, NO_CULL, textures, target, 'first');
    d.draw(mesh, [1, 1, 2, 2], features, { b: 2 });
    expect(seen[0]).toMatchObject({ program, state: NO_CULL, textures, target, label: 'first' });
    expect(seen[0].features).toBeUndefined();
    expect(seen[1]).toMatchObject({
      features,
      uniforms: { b: 2 },
      viewport: [1, 1, 2, 2],
      state: DEFAULT_STATE,
      textures: null,
      target: null,
      label: 'mesh',
    });
    expect(seen[1].program).toBeUndefined();
    expect(seen[1].self).toBe(seen[0].self);
  });
});
