/**
 * The renderer against a recording stand-in for WebGL: which GL calls a draw makes. The point of
 * the state record is that a call is made only when the state differs.
 */
import { describe, it, expect } from 'vitest';
import { createRenderer } from '../../src/gl/renderer.js';

/** A WebGL stand-in: constants are distinct numbers, every method call is recorded. */
function fakeGl() {
  /** @type {{ name: string, args: any[] }[]} */
  const calls = [];
  let next = 1;
  /** @type {Record<string, number>} */
  const constants = {};
  const gl = new Proxy(
    {},
    {
      get(_, prop) {
        if (typeof prop !== 'string') return undefined;
        if (prop === 'drawingBufferWidth') return 64;
        if (prop === 'drawingBufferHeight') return 32;
        if (/^[A-Z0-9_]+$/.test(prop)) return (constants[prop] ??= next++);
        return (/** @type {any[]} */ ...args) => {
          calls.push({ name: prop, args });
          return null;
        };
      },
    },
  );
  return { gl: /** @type {any} */ (gl), calls, constants };
}

/** A linked program's stand-in: its uniforms record what is set. */
function fakeProgram(/** @type {string[]} */ uniformNames = []) {
  /** @type {Record<string, any>} */
  const set = {};
  const uniforms = new Map(
    uniformNames.map((n) => [n, { name: n, set: (/** @type {any} */ v) => (set[n] = v) }]),
  );
  return { info: /** @type {any} */ ({ program: {}, uniforms, attributes: new Map() }), set };
}

const mesh = /** @type {any} */ ({
  parts: [{ vao: {}, count: 6, offset: 0 }],
  indexType: 5123,
  mode: 4,
});
const rect = /** @type {[number, number, number, number]} */ ([0, 0, 64, 32]);
const STATE_CALLS = new Set([
  'enable',
  'disable',
  'depthMask',
  'colorMask',
  'blendFunc',
  'stencilFunc',
  'stencilOp',
  'stencilMask',
  'useProgram',
  'bindVertexArray',
  'activeTexture',
  'bindTexture',
  'bindFramebuffer',
  'viewport',
  'clearColor',
]);
const stateCalls = (/** @type {{ name: string, args: any[] }[]} */ c) =>
  c.filter((x) => STATE_CALLS.has(x.name));

describe('the renderer', () => {
  it('sets everything once, then nothing for the same draw', () => {
    const { gl, calls } = fakeGl();
    const r = createRenderer(gl);
    const p = fakeProgram();
    r.draw(p.info, mesh, {}, rect);
    expect(stateCalls(calls).length).toBeGreaterThan(5);
    calls.length = 0;
    r.beginFrame();
    r.draw(p.info, mesh, {}, rect);
    expect(stateCalls(calls)).toEqual([]);
    expect(calls.map((c) => c.name)).toEqual(['drawElements']);
    expect(r.stats.stateChanges).toBe(0);
    expect(r.stats.draws).toBe(1);
    expect(r.stats.primitives).toBe(2);
  });

  it('changes exactly what differs: one cull flag, one viewport', () => {
    const { gl, calls, constants } = fakeGl();
    const r = createRenderer(gl);
    const p = fakeProgram();
    r.draw(p.info, mesh, {}, rect);
    calls.length = 0;
    r.draw(p.info, mesh, {}, rect, { cull: false });
    expect(stateCalls(calls)).toEqual([{ name: 'disable', args: [constants.CULL_FACE] }]);
    calls.length = 0;
    r.draw(p.info, mesh, {}, [0, 0, 32, 32], { cull: false });
    expect(stateCalls(calls).map((c) => c.name)).toEqual(['viewport']);
  });

  it('stencil: enabled with its function once; a clear writes all bits, then the mask comes back', () => {
    const { gl, calls } = fakeGl();
    const r = createRenderer(gl);
    const p = fakeProgram();
    const mask = {
      stencil: {
        func: /** @type {const} */ ('always'),
        ref: 1,
        pass: /** @type {const} */ ('replace'),
        writeMask: 0x01,
      },
      colorWrite: false,
    };
    r.draw(p.info, mesh, {}, rect, mask);
    calls.length = 0;
    r.draw(p.info, mesh, {}, rect, mask);
    expect(stateCalls(calls)).toEqual([]);
    r.clear();
    const afterClear = stateCalls(calls).map((c) => `${c.name}(${c.args.join(',')})`);
    expect(afterClear).toContain('stencilMask(255)');
    expect(afterClear).toContain('colorMask(true,true,true,true)');
    calls.length = 0;
    r.draw(p.info, mesh, {}, rect, mask);
    expect(stateCalls(calls).map((c) => `${c.name}(${c.args.join(',')})`)).toEqual([
      'stencilMask(1)',
      'colorMask(false,false,false,false)',
    ]);
    calls.length = 0;
    // The same settings in another record: compared by value, nothing to change but the mask.
    r.draw(p.info, mesh, {}, rect, { ...mask, stencil: { ...mask.stencil } });
    expect(stateCalls(calls)).toEqual([]);
  });

  it('texture units by the order of the samplers the program has; a removed sampler takes none', () => {
    const { gl, calls } = fakeGl();
    const r = createRenderer(gl);
    const p = fakeProgram(['imageA', 'imageB']);
    const a = { texture: { id: 'a' } };
    const b = { texture: { id: 'b' } };
    r.draw(p.info, mesh, {}, rect, undefined, { gone: { texture: {} }, imageA: a, imageB: b });
    expect(p.set).toEqual({ imageA: 0, imageB: 1 });
    const binds = calls.filter((c) => c.name === 'bindTexture').map((c) => c.args[1]);
    expect(binds).toEqual([a.texture, b.texture]);
    calls.length = 0;
    r.draw(p.info, mesh, {}, rect, undefined, { imageA: a, imageB: b });
    expect(stateCalls(calls)).toEqual([]);
  });

  it('a redirected canvas draws into the target; forgetState makes the next draw set everything', () => {
    const { gl, calls } = fakeGl();
    const r = createRenderer(gl);
    const p = fakeProgram();
    r.draw(p.info, mesh, {}, rect);
    const target = /** @type {any} */ ({ fbo: { id: 'fbo' }, width: 8, height: 8 });
    calls.length = 0;
    r.redirect(target, () => {
      expect(r.width).toBe(8);
      r.draw(p.info, mesh, {}, rect);
    });
    const fbs = calls.filter((c) => c.name === 'bindFramebuffer').map((c) => c.args[1]);
    expect(fbs).toEqual([target.fbo, null]);
    expect(r.width).toBe(64);
    r.forgetState();
    calls.length = 0;
    r.draw(p.info, mesh, {}, rect);
    expect(stateCalls(calls).length).toBeGreaterThan(5);
  });
});
