/**
 * A page's scene: draw items as plain data, drawn by the one renderer (gl/renderer.js).
 *
 * An item is `{ mesh, features | program, uniforms, state?, textures?, target?, viewport }`:
 * - `mesh` is a CPU mesh (geometry/ typed arrays). It is uploaded the first time it is drawn,
 *   with only the attributes its programs read (derived from the linked program), and freed at
 *   the end of the first frame that no longer draws it: a page that rebuilds its geometry just
 *   draws the new mesh.
 * - `features` name one of the app's own shader variants through the feature table
 *   (shading/features.js), found by value: a record changed in place draws its new variant;
 *   `program` is any other linked program (the lecture's listings, the playground, full-screen
 *   passes). Programs compile once per session (app/programs.js).
 * - `state`, `textures`, `target`, `viewport` as the renderer takes them.
 * Items are made once and updated in place: drawing allocates nothing.
 */
import { createRenderer, BACKGROUND, FULL_SCREEN } from '../../gl/renderer.js';
import { programFor, featureCode, meshAttributes } from '../../shading/features.js';
import { requireProgram, compileLog, getProgram } from './programs.js';
import { colorFormatOf } from '../../gl/framebuffers.js';
import { canvasBuffers, formatSupport } from '../../gl/caps.js';
import { createDepthProbe } from '../../gl/depthProbe.js';
import { createFrameTimer } from '../../gl/frameTimer.js';

/**
 * @typedef {import('../../gl/buffers.js').Mesh} Mesh
 * @typedef {import('../../gl/buffers.js').GpuMesh} GpuMesh
 * @typedef {import('../../gl/program.js').ProgramInfo} ProgramInfo
 * @typedef {import('../../shading/features.js').Features} Features
 * @typedef {import('../../gl/renderer.js').DrawState} DrawState
 * @typedef {import('../../gl/renderer.js').Target} Target
 * @typedef {import('../../gl/renderer.js').Rect} Rect
 * @typedef {{ mesh: Mesh, features?: Features, program?: ProgramInfo, uniforms: Record<string, any>,
 *   state?: DrawState, textures?: Record<string, import('../../gl/renderer.js').TextureLike>|null,
 *   target?: Target|null, viewport: Rect, label?: string }} Item
 */

export { BACKGROUND, FULL_SCREEN };

/** A target's options when none are given (shared: no allocation per call). */
const NO_OPTIONS = Object.freeze({});

/**
 * @param {WebGL2RenderingContext} gl
 */
export function createScene(gl) {
  const renderer = createRenderer(gl);
  /** Uploaded meshes by their CPU mesh: the GPU copy and the last frame that drew it. */
  /** @type {Map<Mesh, { gpu: GpuMesh, used: number, label: string, vertices: number,
   *   checked: Map<ProgramInfo, Map<string, any>> }>} */
  const meshes = new Map();
  /**
   * Programs by the features' value (featureCode): a record changed in place after its first
   * draw draws the variant it now asks for.
   * @type {Map<number, { info: ProgramInfo, spec: ReturnType<typeof programFor> }>}
   */
  const byFeatures = new Map();
  /** Programs drawn in the last frame (and since), with how they were made (the report). */
  /** @type {Map<ProgramInfo, { defines: Record<string, any>|null, frame: number }>} */
  const programs = new Map();
  /** Programs compiled once for this scene (compileOnce), deleted with it. @type {Set<ProgramInfo>} */
  const once = new Set();
  /** Named render targets (their size follows what the page asks for). @type {Map<string, Target>} */
  const targets = new Map();
  let frame = 0;
  let sweeping = true;
  /** The z-fighting probe, made on first use. @type {ReturnType<typeof createDepthProbe>|null} */
  let depthProbe = null;
  /** @type {ReturnType<typeof createFrameTimer>|null} */
  let frameTimer = null;
  /** The scene went (abandoned or disposed): a measurement still running on it stops. */
  let gone = false;
  /** What the format table found (it does not change within a context). @type {ReturnType<typeof formatSupport>|null} */
  let formats = null;
  /**
   * Run an instrument of src/gl/ (it sets its own GL state): the renderer's record is not
   * trusted after. @template T @param {() => T} fn @returns {T}
   */
  const instrument = (fn) => {
    try {
      return fn();
    } finally {
      renderer.forgetState();
    }
  };

  /** @param {Features} f */
  function programOf(f) {
    const code = featureCode(f);
    let p = byFeatures.get(code);
    if (!p) {
      const spec = programFor(f); // (throws for what featureCode numbers -1)
      const info = requireProgram(gl, spec.vertex, spec.fragment, { defines: spec.defines });
      p = { info, spec };
      byFeatures.set(code, p);
    }
    return p;
  }

  /**
   * The GPU copy of `mesh` with the attributes `info` reads (uploaded again, with the union, when
   * a program reads one the copy lacks). Checked once per program (and again after a recompile,
   * which replaces its attribute table).
   * @param {Mesh} mesh @param {ProgramInfo} info @param {string} label
   */
  function gpuOf(mesh, info, label) {
    let m = meshes.get(mesh);
    if (m && m.checked.get(info) === info.attributes) {
      m.used = frame;
      return m.gpu;
    }
    if (!m) {
      const gpu = renderer.uploadMesh(mesh, meshAttributes(info.attributes.keys()), label);
      m = { gpu, used: frame, label, vertices: mesh.positions.length / 3, checked: new Map() };
      meshes.set(mesh, m);
    } else {
      m.used = frame;
      const have = m.gpu.attributes;
      // The union of what is uploaded and what this program reads, of what the mesh has
      // (the interleaved layout fixes the order, buffers.js).
      const want = [...new Set([...have, ...meshAttributes(info.attributes.keys())])].filter(
        (a) => mesh[/** @type {'normals'} */ (a)],
      );
      if (want.some((a) => !have.includes(a))) {
        renderer.release(m.gpu);
        m.gpu = renderer.uploadMesh(mesh, want, label);
      }
    }
    m.checked.set(info, info.attributes);
    return m.gpu;
  }

  return {
    renderer,
    get width() {
      return renderer.width;
    },
    get height() {
      return renderer.height;
    },
    /**
     * A program from shader files that the feature table does not describe (the lecture's
     * listings, full-screen passes, the playground): compiled once per session.
     * @param {string} vertex @param {string} fragment @param {Record<string, string|number|boolean>} [defines]
     */
    programFiles(vertex, fragment, defines = {}) {
      return requireProgram(gl, vertex, fragment, { defines });
    },
    /**
     * What the compiler says about a listing that need not compile (the lecture's as printed).
     * @param {string} vertex @param {string} fragment
     */
    compileLog(vertex, fragment) {
      return compileLog(gl, vertex, fragment);
    },
    /**
     * A program of these files, `texts` standing for some of them, that is not a live handle:
     * the student's edits do not reach it and the editor does not list it (an exercise's solution,
     * a text being graded). Never throws for bad GLSL: the result says. Deleted with the scene,
     * or by dropProgram.
     * `probe`: the variant that draws where a guarded loop hit its cap (programs.js getProgram).
     * @param {string} vertex @param {string} fragment @param {Record<string, string>} [texts]
     * @param {{ probe?: boolean }} [opts]
     */
    compileOnce(vertex, fragment, texts = {}, { probe = false } = {}) {
      const r = getProgram(gl, vertex, fragment, { texts, probe });
      if (r.ok) once.add(r.info);
      return r;
    },
    /** Delete a program compileOnce made. @param {ProgramInfo} info */
    dropProgram(info) {
      if (!once.delete(info)) return;
      programs.delete(info);
      if (!gl.isContextLost()) gl.deleteProgram(info.program);
    },
    /**
     * A texture from RGBA8 pixels, freed with the scene. @param {{ width: number, height: number,
     * data: Uint8Array }} pixels @param {string} [label]
     */
    texture(pixels, label) {
      return renderer.createTexture(pixels, label);
    },
    /**
     * Put an image into a texture of this scene. @param {ReturnType<typeof renderer.createTexture>} tex
     * @param {ImageBitmap|HTMLImageElement|HTMLCanvasElement} image
     */
    setTextureImage(tex, image) {
      renderer.setTextureImage(tex, image);
    },
    /**
     * How a texture of this scene is sampled (filter, wrapping). Throws when an anisotropic
     * filter is asked for and the extension is missing.
     * @param {ReturnType<typeof renderer.createTexture>} tex
     * @param {Parameters<typeof renderer.setSampling>[1]} sampling
     */
    setSampling(tex, sampling) {
      renderer.setSampling(tex, sampling);
    },
    /** Whether anisotropic filtering exists here, and up to how many samples (0: none). */
    get maxAnisotropy() {
      const ext = gl.getExtension('EXT_texture_filter_anisotropic');
      return ext ? gl.getParameter(ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT) : 0;
    },
    /** The program an item's features compile to (once per session). @param {Features} f */
    program(f) {
      return programOf(f).info;
    },
    /** @param {Item} item */
    draw(item) {
      let info = item.program;
      let defines = null;
      if (!info) {
        const p = programOf(/** @type {Features} */ (item.features));
        info = p.info;
        defines = p.spec.defines;
      }
      const label = item.label ?? 'mesh';
      const gpu = gpuOf(item.mesh, info, label);
      const seen = programs.get(info);
      if (seen) seen.frame = frame;
      else programs.set(info, { defines, frame });
      renderer.draw(
        info,
        gpu,
        item.uniforms,
        item.viewport,
        item.state,
        item.textures,
        item.target,
      );
    },
    /** Keep a mesh that this frame does not draw (its GPU copy stays). @param {Mesh} mesh */
    keep(mesh) {
      const m = meshes.get(mesh);
      if (m) m.used = frame;
    },
    /** @param {Target|null} [target] @param {ArrayLike<number>} [color] */
    clear(target = null, color = BACKGROUND) {
      renderer.clear(target, color);
    },
    /**
     * The target named `name`, of this size and format (made again when they change).
     * @param {string} name @param {number} width @param {number} height
     * @param {import('../../gl/framebuffers.js').TargetOptions} [opts]
     */
    target(name, width, height, opts = NO_OPTIONS) {
      // A view squeezed to nothing (a layout in motion) still gets a complete framebuffer.
      width = Math.max(1, width);
      height = Math.max(1, height);
      const t = targets.get(name);
      if (
        t &&
        t.width === width &&
        t.height === height &&
        t.color === colorFormatOf(opts) &&
        t.depth === (opts.depth ?? 'd24s8') &&
        t.linear === !!opts.linear
      )
        return t;
      if (t) {
        renderer.release(t);
        targets.delete(name);
      }
      // Throws (a format or size this browser lacks) with nothing left behind.
      const made = renderer.createTarget(width, height, opts, name);
      targets.set(name, made);
      return made;
    },
    /**
     * A cube-map render target of `size` (made again when the size changes; freed with the scene).
     * @param {string} name @param {number} size
     */
    cubeTarget(name, size) {
      const t = /** @type {any} */ (targets.get(name));
      if (t && t.cube && t.width === size)
        return /** @type {ReturnType<typeof renderer.createCubeTarget>} */ (t);
      if (t) {
        renderer.release(t);
        targets.delete(name);
      }
      const made = renderer.createCubeTarget(size, name);
      targets.set(name, /** @type {any} */ (made));
      return made;
    },
    /**
     * A float texture (RGBA32F) from data, freed with the scene.
     * @param {{ width: number, height: number, data: Float32Array }} pixels @param {string} [label]
     */
    floatTexture(pixels, label) {
      return renderer.createFloatTexture(pixels, label);
    },
    /** Free a texture of this scene before the scene goes (one replaced by another). @param {{ dispose: () => void }} r */
    release(r) {
      renderer.release(r);
    },
    /** A cube map from six RGBA8 faces, freed with the scene. @param {number} size @param {Uint8Array[]} faces @param {string} [label] */
    cubeTexture(size, faces, label) {
      return renderer.createCubeTexture(size, faces, label);
    },
    /** Free a named target. @param {string} name */
    dropTarget(name) {
      const t = targets.get(name);
      if (t) renderer.release(t);
      targets.delete(name);
    },
    /**
     * The whole of a target read back as values in [0, 1] (float64): an RGBA8 target's levels
     * over 255, a float target's values as stored. For comparisons with a JS reference.
     * @param {Target} t
     */
    readUnit(t) {
      const rect = /** @type {Rect} */ ([0, 0, t.width, t.height]);
      if (t.color === 'rgba8')
        return Float64Array.from(
          renderer.read(t, rect, new Uint8Array(t.width * t.height * 4)),
          (v) => v / 255,
        );
      return Float64Array.from(renderer.read(t, rect, new Float32Array(t.width * t.height * 4)));
    },
    /** @param {Target|null} target @param {Rect} rect @param {Uint8Array|Float32Array} out */
    read(target, rect, out) {
      return renderer.read(target, rect, out);
    },
    /** Start a frame (the page host calls it). */
    begin() {
      frame++;
      renderer.beginFrame();
    },
    /** End a frame: free the meshes it did not draw. */
    end() {
      renderer.endFrame();
      if (!sweeping) return;
      for (const [mesh, m] of meshes) {
        if (m.used >= frame) continue;
        renderer.release(m.gpu);
        meshes.delete(mesh);
      }
      for (const [info, p] of programs) if (p.frame < frame) programs.delete(info);
    },
    /**
     * Draw `fn` (the page's frame) into `target` in place of the canvas, without freeing what it
     * does not draw (a probe of the page's frame, not a frame).
     * @param {Target} target @param {() => void} fn
     */
    probe(target, fn) {
      sweeping = false;
      try {
        renderer.forgetState();
        renderer.redirect(target, fn);
      } finally {
        sweeping = true;
        renderer.forgetState();
      }
    },
    /** The canvas's buffers as this context has them (gl/caps.js). */
    canvasBuffers() {
      return instrument(() => canvasBuffers(gl));
    },
    /** Which colour formats render, filter and blend here, each tried (gl/caps.js). */
    formatSupport() {
      formats ??= instrument(() => formatSupport(gl));
      return formats;
    },
    /** Whether the context is lost (a page switch drops it on purpose; a GPU reset does too). */
    get lost() {
      return gl.isContextLost();
    },
    /** Whether reversed Z can be measured here (EXT_clip_control). */
    get reversedZ() {
      return !!gl.getExtension('EXT_clip_control');
    },
    /**
     * The smallest separation this browser's depth buffer resolves (gl/depthProbe.js).
     * @param {Parameters<ReturnType<typeof createDepthProbe>['measure']>[0]} q
     */
    measureDepth(q) {
      return instrument(() => {
        depthProbe ??= createDepthProbe(gl);
        return depthProbe.measure(q);
      });
    },
    /**
     * The frame-time harness (gl/frameTimer.js): timer queries where they exist, read-back
     * forced frames always. Its draws go through this scene; its queries bind no state.
     */
    frameTimer() {
      frameTimer ??= createFrameTimer(gl, { stop: () => gone });
      return frameTimer;
    },
    /**
     * Resolves when the GPU has done everything given it so far, found by a fence polled between
     * tasks (as gl/frameWatch.js does): a read-back after it copies instead of waiting, so that a
     * long frame (a supersampled reference, a first draw with a new program) does not hold the
     * page. Resolves at once on a lost context, and when the context is lost meanwhile.
     * @returns {Promise<void>}
     */
    gpuIdle() {
      const sync = gl.isContextLost() ? null : gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      if (!sync) return Promise.resolve();
      gl.flush();
      return new Promise((resolve) => {
        const poll = () => {
          if (gl.isContextLost()) return resolve();
          if (gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED) return setTimeout(poll, 4);
          gl.deleteSync(sync);
          resolve();
        };
        setTimeout(poll, 0);
      });
    },
    /** What this scene built, for the report. */
    report() {
      return {
        programs: [...programs].map(([info, p]) => ({
          key: info.key,
          defines: p.defines,
          attributes: [...info.attributes.keys()],
        })),
        meshes: [...meshes].map(([mesh, m]) => ({
          label: m.label,
          attributes: m.gpu.attributes,
          // What the programs that draw it read, of what the mesh has: the upload must be this.
          needs: meshAttributes(
            [...m.checked.keys()].flatMap((info) => [...info.attributes.keys()]),
          ).filter((a) => mesh[/** @type {'normals'} */ (a)]),
          programs: [...m.checked.keys()].map((info) => info.key),
          bytes: m.gpu.bytes,
          vertices: m.vertices,
          primitives: m.gpu.mode === gl.LINES ? m.gpu.count >> 1 : m.gpu.count / 3,
          lines: m.gpu.mode === gl.LINES,
        })),
        resources: renderer.resources().filter((r) => r.kind !== 'mesh'),
        frame: { ...renderer.lastFrame },
      };
    },
    /** After a context loss: forget every GPU resource (they went with the context). */
    abandon() {
      gone = true;
      depthProbe = null;
      formats = null;
      renderer.abandon();
      meshes.clear();
      targets.clear();
      programs.clear();
      byFeatures.clear();
      once.clear();
    },
    /** Free every GPU resource of the scene (unmount). */
    dispose() {
      gone = true;
      depthProbe?.dispose();
      depthProbe = null;
      for (const info of once) gl.deleteProgram(info.program);
      once.clear();
      renderer.dispose();
      meshes.clear();
      targets.clear();
      programs.clear();
    },
  };
}

/** @typedef {ReturnType<typeof createScene>} Scene */
