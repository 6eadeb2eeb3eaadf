/**
 * An independent witness of what a page asks of WebGL: installed before the page's scripts, it
 * wraps WebGL2RenderingContext's methods and keeps its own shadow of the bound state, so tests
 * can count, per frame, the state calls made, those that set what was already set (redundant),
 * the uniform uploads, the programs linked (by their shader sources) and the live GL objects.
 * It relies on nothing in the site: a renderer bug that forgets or repeats state shows here.
 *
 * window.__glTrace: { stateCalls, redundant, uniforms, links: Map<source, count>, live(): {...}, reset() }
 */
export function installGlTrace() {
  const proto = WebGL2RenderingContext.prototype;
  const trace = {
    stateCalls: 0,
    redundant: 0,
    uniforms: 0,
    /** uniform uploads of the value the program already holds at that location */
    uniformRedundant: 0,
    /** @type {Record<string, number>} per state call name */
    byName: {},
    /** @type {Map<string, number>} link count by the program's shader sources */
    links: new Map(),
    /** @type {Record<string, Set<object>>} live objects by kind */
    objects: {
      buffer: new Set(),
      texture: new Set(),
      program: new Set(),
      framebuffer: new Set(),
      renderbuffer: new Set(),
      vertexArray: new Set(),
      shader: new Set(),
    },
    live() {
      /** @type {Record<string, number>} */
      const out = {};
      for (const [k, s] of Object.entries(trace.objects)) out[k] = s.size;
      return out;
    },
    reset() {
      trace.stateCalls = 0;
      trace.redundant = 0;
      trace.uniforms = 0;
      trace.uniformRedundant = 0;
      trace.byName = {};
    },
  };
  /** Shadow state per context. @type {WeakMap<object, Map<string, string>>} */
  const shadows = new WeakMap();
  const shadow = (/** @type {object} */ gl) => {
    let s = shadows.get(gl);
    if (!s) shadows.set(gl, (s = new Map()));
    return s;
  };
  const ids = new WeakMap();
  let nextId = 1;
  const id = (/** @type {any} */ o) => {
    if (o === null || o === undefined) return 'null';
    if (typeof o !== 'object') return String(o);
    if (!ids.has(o)) ids.set(o, nextId++);
    return `#${ids.get(o)}`;
  };
  /**
   * @param {string} name
   * @param {(gl: any, args: any[]) => [string, string]} keyOf  the state slot and its new value
   */
  const stateful = (name, keyOf) => {
    const orig = /** @type {any} */ (proto)[name];
    /** @type {any} */ (proto)[name] = function (/** @type {any[]} */ ...args) {
      const [slot, value] = keyOf(this, args);
      const s = shadow(this);
      trace.stateCalls++;
      trace.byName[name] = (trace.byName[name] ?? 0) + 1;
      if (s.get(slot) === value) trace.redundant++;
      s.set(slot, value);
      return orig.apply(this, args);
    };
  };
  stateful('enable', (gl, [cap]) => [`cap${cap}`, 'on']);
  stateful('disable', (gl, [cap]) => [`cap${cap}`, 'off']);
  stateful('useProgram', (gl, [p]) => ['program', id(p)]);
  stateful('bindVertexArray', (gl, [v]) => ['vao', id(v)]);
  stateful('bindFramebuffer', (gl, [, f]) => ['fb', id(f)]);
  stateful('viewport', (gl, a) => ['viewport', a.join(',')]);
  stateful('activeTexture', (gl, [u]) => ['unit', String(u)]);
  stateful('bindTexture', (gl, [target, t]) => [
    `tex${shadow(gl).get('unit') ?? gl.TEXTURE0}:${target}`,
    id(t),
  ]);
  stateful('depthMask', (gl, [m]) => ['depthMask', String(m)]);
  stateful('colorMask', (gl, a) => ['colorMask', a.join(',')]);
  stateful('clearColor', (gl, a) => ['clearColor', a.join(',')]);
  stateful('stencilMask', (gl, [m]) => ['stencilMask', String(m)]);
  stateful('blendFunc', (gl, a) => ['blendFunc', a.join(',')]);
  stateful('stencilFunc', (gl, a) => ['stencilFunc', a.join(',')]);
  stateful('stencilOp', (gl, a) => ['stencilOp', a.join(',')]);
  for (const name of Object.getOwnPropertyNames(proto)) {
    if (!/^uniform(Matrix)?[1-4]/.test(name)) continue;
    const orig = /** @type {any} */ (proto)[name];
    /** @type {any} */ (proto)[name] = function (/** @type {any[]} */ ...args) {
      trace.uniforms++;
      const s = shadow(this);
      const slot = `u${s.get('program')}:${id(args[0])}`;
      const value = args
        .slice(1)
        .map((a) =>
          ArrayBuffer.isView(a) ? Array.from(/** @type {any} */ (a)).join(',') : String(a),
        )
        .join('|');
      if (s.get(slot) === value) trace.uniformRedundant++;
      s.set(slot, value);
      return orig.apply(this, args);
    };
  }
  const kinds = /** @type {const} */ ([
    ['Buffer', 'buffer'],
    ['Texture', 'texture'],
    ['Program', 'program'],
    ['Framebuffer', 'framebuffer'],
    ['Renderbuffer', 'renderbuffer'],
    ['VertexArray', 'vertexArray'],
    ['Shader', 'shader'],
  ]);
  for (const [Kind, kind] of kinds) {
    const create = /** @type {any} */ (proto)[`create${Kind}`];
    const del = /** @type {any} */ (proto)[`delete${Kind}`];
    /** @type {any} */ (proto)[`create${Kind}`] = function (/** @type {any[]} */ ...args) {
      const o = create.apply(this, args);
      if (o) trace.objects[kind].add(o);
      return o;
    };
    /** @type {any} */ (proto)[`delete${Kind}`] = function (/** @type {any} */ o) {
      trace.objects[kind].delete(o);
      return del.call(this, o);
    };
  }
  const link = proto.linkProgram;
  proto.linkProgram = function (p) {
    const src = (this.getAttachedShaders(p) ?? [])
      .map((s) => this.getShaderSource(s))
      .join('\n//--\n');
    trace.links.set(src, (trace.links.get(src) ?? 0) + 1);
    return link.call(this, p);
  };
  // A lost context takes every object with it (and the shadow state: a restored context starts
  // from the defaults).
  addEventListener(
    'webglcontextlost',
    (e) => {
      for (const s of Object.values(trace.objects)) s.clear();
      const gl = /** @type {HTMLCanvasElement} */ (e.target).getContext('webgl2');
      if (gl) shadows.delete(gl);
    },
    true,
  );
  /** @type {any} */ (window).__glTrace = trace;
}
