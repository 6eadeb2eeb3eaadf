/**
 * The one renderer: it owns the bound GL state in one record, changes only what differs from it,
 * assigns texture units, and draws items (a program, an uploaded mesh, uniforms, fixed-function
 * state, textures, a target, a viewport). It also creates and deletes the GPU resources a scene
 * uses, so that it can say what exists (the scene report) and free all of it on unmount.
 *
 * Nothing here allocates per draw: items and their state objects are made once by the caller.
 * Code that issues its own GL calls between frames (a probe) calls `forgetState()` after, so
 * that the record is not trusted where it may be wrong.
 */
import { uploadMesh } from './buffers.js';
import { createTarget, createCubeTarget } from './framebuffers.js';
import {
  createTexture,
  setTextureImage,
  setSampling,
  createCubeTexture,
  createFloatTexture,
} from './textures.js';
import { setUniforms } from './program.js';

/**
 * @typedef {import('./buffers.js').GpuMesh} GpuMesh
 * @typedef {import('./program.js').ProgramInfo} ProgramInfo
 * @typedef {ReturnType<typeof createTarget>} Target
 * @typedef {{ texture: WebGLTexture, cube?: boolean }} TextureLike  a texture, or a target (its
 *   colour texture); cube: a cube map (bound to TEXTURE_CUBE_MAP)
 * @typedef {'less'|'lequal'|'always'|'equal'|'notequal'|'greater'|'never'} CompareName
 * @typedef {'keep'|'replace'|'incr'|'decr'|'invert'|'zero'} StencilOpName
 * @typedef {{ func: CompareName, ref: number, mask?: number, fail?: StencilOpName,
 *   zfail?: StencilOpName, pass?: StencilOpName, writeMask?: number }} StencilState
 * @typedef {{ depth?: boolean, depthWrite?: boolean, cull?: boolean, blend?: 'alpha'|'add'|null,
 *   stencil?: StencilState|null, colorWrite?: boolean }} DrawState
 *   each absent field takes its default: depth test on, depth writes on, back faces culled, no
 *   blending, no stencil, colour written
 * @typedef {[number, number, number, number]} Rect
 */

/** The state an item has when it says nothing: depth test on, back faces culled. */
export const DEFAULT_STATE = Object.freeze({});
/** Both faces drawn (double-sided or two-tone surfaces). */
export const NO_CULL = Object.freeze({ cull: false });
/** A full-screen pass over what is there: no depth test. */
export const FULL_SCREEN = Object.freeze({ depth: false });
/** The canvas's background (one place: pages, reference probes and image comparison use it). */
export const BACKGROUND = Object.freeze([0.06, 0.07, 0.08, 1]);

const UNSET = Symbol('unset');
const MAX_UNITS = 16;

/**
 * @param {WebGL2RenderingContext} gl
 */
export function createRenderer(gl) {
  const COMPARE = {
    less: gl.LESS,
    lequal: gl.LEQUAL,
    always: gl.ALWAYS,
    equal: gl.EQUAL,
    notequal: gl.NOTEQUAL,
    greater: gl.GREATER,
    never: gl.NEVER,
  };
  const OPS = {
    keep: gl.KEEP,
    replace: gl.REPLACE,
    incr: gl.INCR,
    decr: gl.DECR,
    invert: gl.INVERT,
    zero: gl.ZERO,
  };
  /** The bound state as last set by this renderer (UNSET: not known, set it before use). */
  const rec = {
    /** @type {any} */ fb: UNSET,
    vp: new Int32Array(4),
    vpKnown: false,
    /** @type {any} */ depth: UNSET,
    /** @type {any} */ depthWrite: UNSET,
    /** @type {any} */ cull: UNSET,
    /** @type {any} */ blend: UNSET,
    /** @type {any} */ stencil: UNSET,
    /** The stencil function and operations last set, field by field (compared by value). */
    /** @type {any[]} */ stencilSet: [UNSET, UNSET, UNSET, UNSET, UNSET, UNSET],
    /** @type {any} */ stencilWrite: UNSET,
    /** @type {any} */ colorWrite: UNSET,
    /** @type {any} */ program: UNSET,
    /** @type {any} */ vao: UNSET,
    /** @type {any} */ unit: UNSET,
    /** @type {any[]} */ units: new Array(MAX_UNITS).fill(UNSET),
    clear: new Float32Array(4),
    clearKnown: false,
  };
  /** Per frame: draw calls, GL state calls made, triangles (or lines) submitted. */
  const stats = { draws: 0, stateChanges: 0, primitives: 0, clears: 0 };
  /** The last finished frame's figures (the scene report shows these). */
  const lastFrame = { ...stats };
  /** The canvas's stand-in while `redirect` runs (a probe drawing the page into a target). */
  /** @type {Target|null} */
  let redirected = null;

  /** GPU resources made here, each with its size in bytes. @type {Map<object, { kind: string, bytes: number, label: string }>} */
  const owned = new Map();

  const change = () => {
    stats.stateChanges++;
  };
  const flag = (/** @type {number} */ cap, /** @type {boolean} */ on, /** @type {any} */ was) => {
    if (was === on) return on;
    if (on) gl.enable(cap);
    else gl.disable(cap);
    change();
    return on;
  };

  /** @param {Target|null|undefined} target */
  function bindTarget(target) {
    const t = target ?? redirected;
    const fb = t ? t.fbo : null;
    if (rec.fb === fb) return;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    rec.fb = fb;
    change();
  }
  /** @param {number} x @param {number} y @param {number} w @param {number} h */
  function viewport(x, y, w, h) {
    const v = rec.vp;
    if (rec.vpKnown && v[0] === x && v[1] === y && v[2] === w && v[3] === h) return;
    gl.viewport(x, y, w, h);
    v[0] = x;
    v[1] = y;
    v[2] = w;
    v[3] = h;
    rec.vpKnown = true;
    change();
  }
  /** @param {DrawState} s */
  function applyState(s) {
    rec.depth = flag(gl.DEPTH_TEST, s.depth ?? true, rec.depth);
    const dw = s.depthWrite ?? true;
    if (rec.depthWrite !== dw) {
      gl.depthMask(dw);
      rec.depthWrite = dw;
      change();
    }
    rec.cull = flag(gl.CULL_FACE, s.cull ?? true, rec.cull);
    const blend = s.blend ?? null;
    if (rec.blend !== blend) {
      if (blend === null) gl.disable(gl.BLEND);
      else {
        if (rec.blend === null || rec.blend === UNSET) {
          gl.enable(gl.BLEND);
          change();
        }
        if (blend === 'alpha') gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
        else gl.blendFunc(gl.ONE, gl.ONE);
      }
      rec.blend = blend;
      change();
    }
    const st = s.stencil ?? null;
    if (rec.stencil !== st) {
      if (st === null) {
        if (rec.stencil !== null) {
          gl.disable(gl.STENCIL_TEST);
          change();
        }
      } else {
        if (rec.stencil === null || rec.stencil === UNSET) {
          gl.enable(gl.STENCIL_TEST);
          change();
        }
        // Compared by value: two items' stencil records with the same settings change nothing
        // (field by field: no key made per draw).
        const set = rec.stencilSet;
        const mask = st.mask ?? 0xff;
        const fail = st.fail ?? 'keep';
        const zfail = st.zfail ?? 'keep';
        const pass = st.pass ?? 'keep';
        if (
          set[0] !== st.func ||
          set[1] !== st.ref ||
          set[2] !== mask ||
          set[3] !== fail ||
          set[4] !== zfail ||
          set[5] !== pass
        ) {
          gl.stencilFunc(COMPARE[st.func], st.ref, mask);
          change();
          gl.stencilOp(OPS[fail], OPS[zfail], OPS[pass]);
          change();
          set[0] = st.func;
          set[1] = st.ref;
          set[2] = mask;
          set[3] = fail;
          set[4] = zfail;
          set[5] = pass;
        }
      }
      rec.stencil = st;
    }
    // Outside the identity check: a clear in between sets the write mask back to all bits.
    if (st !== null) stencilWrite(st.writeMask ?? 0xff);
    const cw = s.colorWrite ?? true;
    if (rec.colorWrite !== cw) {
      gl.colorMask(cw, cw, cw, cw);
      rec.colorWrite = cw;
      change();
    }
  }
  /** @param {number} m */
  function stencilWrite(m) {
    if (rec.stencilWrite === m) return;
    gl.stencilMask(m);
    rec.stencilWrite = m;
    change();
  }
  /** @param {WebGLProgram} p */
  function useProgram(p) {
    if (rec.program === p) return;
    gl.useProgram(p);
    rec.program = p;
    change();
  }
  /** @param {WebGLVertexArrayObject|null} vao */
  function bindVao(vao) {
    if (rec.vao === vao) return;
    gl.bindVertexArray(vao);
    rec.vao = vao;
    change();
  }
  /** A helper bound (then unbound) a texture on the active unit: that unit holds none now. */
  function textureUnbound() {
    if (rec.unit !== UNSET) rec.units[rec.unit] = null;
    else rec.units.fill(UNSET);
  }
  /** @param {number} unit @param {WebGLTexture|null} tex @param {boolean} [cube] */
  function bindTexture(unit, tex, cube = false) {
    if (rec.units[unit] === tex) return;
    if (rec.unit !== unit) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      rec.unit = unit;
      change();
    }
    gl.bindTexture(cube ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D, tex);
    // A unit holds a 2-D and a cube binding at once; the record keeps the last one bound.
    rec.units[unit] = tex;
    change();
  }

  return {
    gl,
    stats,
    lastFrame,
    /** The canvas's drawing-buffer size (or the redirect target's). */
    get width() {
      return redirected ? redirected.width : gl.drawingBufferWidth;
    },
    get height() {
      return redirected ? redirected.height : gl.drawingBufferHeight;
    },
    /** Start counting a frame. */
    beginFrame() {
      stats.draws = 0;
      stats.stateChanges = 0;
      stats.primitives = 0;
      stats.clears = 0;
    },
    /** Keep the frame's figures for the report. */
    endFrame() {
      Object.assign(lastFrame, stats);
    },

    /**
     * Clear a target (the canvas when null) to `color` (the background by default), with depth
     * and stencil. Clears the whole target: the viewport does not limit a clear.
     * @param {Target|null} [target] @param {ArrayLike<number>} [color]
     */
    clear(target = null, color = BACKGROUND) {
      bindTarget(target);
      const c = rec.clear;
      if (
        !rec.clearKnown ||
        c[0] !== Math.fround(color[0]) ||
        c[1] !== Math.fround(color[1]) ||
        c[2] !== Math.fround(color[2]) ||
        c[3] !== Math.fround(color[3])
      ) {
        gl.clearColor(color[0], color[1], color[2], color[3]);
        c[0] = color[0];
        c[1] = color[1];
        c[2] = color[2];
        c[3] = color[3];
        rec.clearKnown = true;
        change();
      }
      // Colour, depth and stencil writes must be on for their clears to happen.
      if (rec.depthWrite !== true) {
        gl.depthMask(true);
        rec.depthWrite = true;
        change();
      }
      if (rec.colorWrite !== true) {
        gl.colorMask(true, true, true, true);
        rec.colorWrite = true;
        change();
      }
      stencilWrite(0xff);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
      stats.clears++;
    },

    /**
     * Draw one mesh with one program.
     * @param {ProgramInfo} info
     * @param {GpuMesh} mesh
     * @param {Record<string, any>} uniforms
     * @param {Rect} rect  viewport, in the target's pixels
     * @param {DrawState} [state]
     * @param {Record<string, TextureLike>|null} [textures] sampler name -> texture; units by order
     * @param {Target|null} [target] null: the canvas
     */
    draw(info, mesh, uniforms, rect, state = DEFAULT_STATE, textures = null, target = null) {
      bindTarget(target);
      viewport(rect[0], rect[1], rect[2], rect[3]);
      applyState(state);
      useProgram(info.program);
      let unit = 0;
      if (textures) {
        for (const name in textures) {
          const sampler = info.uniforms.get(name);
          if (!sampler) continue; // the compiler removed it: nothing to bind
          bindTexture(unit, textures[name].texture, !!textures[name].cube);
          sampler.driven = true;
          sampler.set(unit);
          unit++;
        }
      }
      // A unit this draw does not bind may still hold the target it draws into (a ping-pong's
      // step after the other way round, an item with no textures after one that read this
      // target): WebGL refuses that feedback loop whenever a sampler of the program sits on that
      // unit, and skips the draw (INVALID_OPERATION). Such a unit is emptied.
      if (target) {
        const own = target.texture;
        const depth = target.depthView?.texture ?? null;
        for (let u = unit; u < MAX_UNITS; u++) {
          const held = rec.units[u];
          if (held !== null && held !== UNSET && (held === own || held === depth))
            bindTexture(u, null);
        }
      }
      setUniforms(info, uniforms);
      const parts = mesh.parts;
      for (let i = 0; i < parts.length; i++) {
        const p = parts[i];
        bindVao(p.vao);
        if (mesh.indexType !== null) gl.drawElements(mesh.mode, p.count, mesh.indexType, p.offset);
        else gl.drawArrays(mesh.mode, 0, p.count);
        stats.draws++;
        stats.primitives += mesh.mode === gl.LINES ? p.count >> 1 : (p.count / 3) | 0;
      }
    },

    /**
     * Read pixels of a target (the canvas when null) into `out`.
     * @param {Target|null} target @param {Rect} rect
     * @param {Uint8Array|Float32Array} out
     */
    read(target, rect, out) {
      bindTarget(target);
      const type = out instanceof Float32Array ? gl.FLOAT : gl.UNSIGNED_BYTE;
      gl.readPixels(rect[0], rect[1], rect[2], rect[3], gl.RGBA, type, out);
      return out;
    },

    /**
     * Draw `fn`'s canvas items into `target` instead (a probe of the page's own frame).
     * @param {Target} target @param {() => void} fn
     */
    redirect(target, fn) {
      const was = redirected;
      redirected = target;
      try {
        fn();
      } finally {
        redirected = was;
        bindTarget(null);
      }
    },

    /** Other code changed GL state: trust nothing in the record until set again. */
    forgetState() {
      rec.fb = UNSET;
      rec.vpKnown = false;
      rec.depth = UNSET;
      rec.depthWrite = UNSET;
      rec.cull = UNSET;
      rec.blend = UNSET;
      rec.stencil = UNSET;
      rec.stencilSet.fill(UNSET);
      rec.stencilWrite = UNSET;
      rec.colorWrite = UNSET;
      rec.program = UNSET;
      rec.vao = UNSET;
      rec.unit = UNSET;
      rec.units.fill(UNSET);
      rec.clearKnown = false;
    },

    /**
     * Upload a mesh (buffers.js), owned here until released.
     * @param {import('./buffers.js').Mesh} mesh @param {string[]} attributes @param {string} label
     */
    uploadMesh(mesh, attributes, label) {
      const gpu = uploadMesh(gl, mesh, { attributes });
      rec.vao = null; // uploadMesh leaves no vertex array bound
      owned.set(gpu, { kind: 'mesh', bytes: gpu.bytes, label });
      return gpu;
    },
    /**
     * A colour target with a depth attachment (framebuffers.js: colour RGBA8, RGBA16F or RGBA32F;
     * depth with stencil by default, or a sampleable depth texture), owned here until released.
     * @param {number} width @param {number} height
     * @param {import('./framebuffers.js').TargetOptions} [opts] @param {string} [label]
     */
    createTarget(width, height, opts = {}, label = 'target') {
      // A float target enables the extension that makes it renderable (framebuffers.js).
      const t = createTarget(gl, width, height, opts);
      rec.fb = null;
      textureUnbound();
      owned.set(t, { kind: 'target', bytes: t.bytes, label });
      return t;
    },
    /**
     * A float texture (RGBA32F) from data (textures.js), owned here until released.
     * @param {{ width: number, height: number, data: Float32Array }} pixels @param {string} [label]
     */
    createFloatTexture(pixels, label = 'float texture') {
      const t = createFloatTexture(gl, pixels);
      textureUnbound();
      owned.set(t, { kind: 'texture', bytes: pixels.width * pixels.height * 16, label });
      return t;
    },
    /**
     * A cube-map render target (framebuffers.js): six face targets, one cube texture.
     * @param {number} size @param {string} [label]
     */
    createCubeTarget(size, label = 'cube target') {
      const t = createCubeTarget(gl, size);
      this.forgetState();
      owned.set(t, { kind: 'target', bytes: t.bytes, label });
      return t;
    },
    /**
     * A cube map from six RGBA8 faces (textures.js), owned here until released.
     * @param {number} size @param {Uint8Array[]} faces @param {string} [label]
     */
    createCubeTexture(size, faces, label = 'cube map') {
      const t = createCubeTexture(gl, size, faces);
      this.forgetState();
      owned.set(t, { kind: 'texture', bytes: Math.round(size * size * 6 * 4 * (4 / 3)), label });
      return t;
    },
    /**
     * A texture from RGBA8 pixels (textures.js), owned here until released.
     * @param {{ width: number, height: number, data: Uint8Array }} pixels @param {string} [label]
     */
    createTexture(pixels, label = 'texture') {
      const t = createTexture(gl, pixels);
      textureUnbound();
      // Mipmapped: a third more than the base level.
      owned.set(t, {
        kind: 'texture',
        bytes: Math.round(pixels.width * pixels.height * 4 * (4 / 3)),
        label,
      });
      return t;
    },
    /**
     * Put an image into a texture made here (its size and bytes follow the image).
     * @param {ReturnType<typeof createTexture>} tex
     * @param {ImageBitmap|HTMLImageElement|HTMLCanvasElement} image
     */
    setTextureImage(tex, image) {
      setTextureImage(gl, tex, image);
      textureUnbound();
      const o = owned.get(tex);
      if (o) o.bytes = Math.round(image.width * image.height * 4 * (4 / 3));
    },
    /**
     * How a texture made here is sampled: filter and wrapping (textures.js).
     * @param {ReturnType<typeof createTexture>} tex
     * @param {Parameters<typeof setSampling>[2]} sampling
     */
    setSampling(tex, sampling) {
      try {
        setSampling(gl, tex, sampling);
      } finally {
        textureUnbound();
      }
    },
    /**
     * Free a resource made here.
     * @param {{ dispose: () => void }} r
     */
    release(r) {
      if (!owned.has(r)) return;
      owned.delete(r);
      const o = /** @type {any} */ (r);
      r.dispose();
      // Deleting a bound object unbinds it (WebGL: the binding becomes null): the record follows,
      // for exactly the bindings that held it, and keeps the rest (a mesh freed at a frame's end,
      // or uploaded again mid-frame, must not make the next frame bind or set everything again).
      for (const part of o.parts ?? []) if (rec.vao === part.vao) rec.vao = null;
      const textures = [o.texture, o.depthView?.texture].filter(Boolean);
      for (let u = 0; u < MAX_UNITS; u++) if (textures.includes(rec.units[u])) rec.units[u] = null;
      const fbos = [o.fbo, ...(o.faces ?? []).map((/** @type {any} */ f) => f.fbo)].filter(Boolean);
      if (fbos.includes(rec.fb)) rec.fb = null;
    },
    /** What exists now, for the scene report: label, kind, bytes. */
    resources() {
      return [...owned.values()];
    },
    /** The context was lost: everything made here is gone with it (nothing to delete). */
    abandon() {
      owned.clear();
      this.forgetState();
    },
    /** Free everything made here (unmount). */
    dispose() {
      for (const r of owned.keys()) /** @type {any} */ (r).dispose();
      owned.clear();
      this.forgetState();
    },
  };
}

/** @typedef {ReturnType<typeof createRenderer>} Renderer */
