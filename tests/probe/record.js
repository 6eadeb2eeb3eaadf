/**
 * Test scene for the renderer's record (gl/renderer.js): what it believes bound must be what is
 * bound, whoever writes a uniform, and an item's features are found by value (app/scene.js).
 * A 32 × 16 canvas, two 16 × 16 views side by side, each drawn by the full-view quad below.
 */
import { mat3, mat4 } from 'gl-matrix';
import { createContext } from '/src/gl/context.js';
import { createScene } from '/src/app/scene/scene.js';
import { liveHandles, setUserUniform } from '/src/app/scene/programs.js';
import { NO_CULL, FULL_SCREEN } from '/src/gl/renderer.js';
import { FULL_SCREEN_QUAD } from '/src/geometry/quad.js';

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('c'));
const gl = createContext(canvas, { preserveDrawingBuffer: true });
const identity = mat4.create();

/** A quad over the whole view at z = 0, wound counter-clockwise (front) or clockwise (back). */
const quad = (/** @type {boolean} */ back) => ({
  positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
  normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
  indices: back ? new Uint16Array([0, 2, 1, 0, 3, 2]) : new Uint16Array([0, 1, 2, 0, 2, 3]),
});
/** @type {[number, number, number, number]} */
const LEFT = [0, 0, 16, 16];
/** @type {[number, number, number, number]} */
const RIGHT = [16, 0, 16, 16];

/** The centre pixel of each view, RGBA bytes. @param {ReturnType<typeof createScene>} scene */
function centres(scene) {
  const px = new Uint8Array(4);
  const out = [];
  for (const x of [8, 24]) {
    scene.read(null, [x, 8, 1, 1], px);
    out.push(Array.from(px));
  }
  return out;
}

/**
 * Two views, two programs (unlit, and unlit as a second variant); the left one's colour is a
 * value the student set (setUserUniform), never driven by the page. Frame 1 draws left then
 * right; the student sets the left program's colour; frame 2 draws right then left. Returns
 * each frame's centre pixels and GL's error.
 */
window.runUserUniform = () => {
  const scene = createScene(gl);
  const left = scene.programFiles('unlit.vert', 'unlit.frag');
  const right = scene.programFiles('unlit.vert', 'unlit.frag', { RECORD_PROBE: true });
  const handle = liveHandles(gl).find((h) => h.info === left);
  if (!handle) throw new Error('no live handle for the left program');
  const mesh = quad(false);
  const leftItem = {
    mesh,
    program: left,
    uniforms: { modelViewMatrix: identity, projectionMatrix: identity },
    viewport: LEFT,
  };
  const rightItem = {
    mesh,
    program: right,
    uniforms: {
      modelViewMatrix: identity,
      projectionMatrix: identity,
      color: new Float32Array([0, 1, 0, 1]),
    },
    viewport: RIGHT,
  };
  setUserUniform(gl, handle, 'color', new Float32Array([0, 0, 1, 1]));
  scene.begin();
  scene.clear();
  scene.draw(leftItem);
  scene.draw(rightItem);
  scene.end();
  const first = centres(scene);
  // The student changes the left program's colour (the program drawn last is the right one).
  setUserUniform(gl, handle, 'color', new Float32Array([1, 0, 0, 1]));
  scene.begin();
  scene.clear();
  scene.draw(rightItem);
  scene.draw(leftItem);
  scene.end();
  const second = centres(scene);
  const error = gl.getError();
  scene.dispose();
  return { first, second, error };
};

/**
 * One item whose features record is changed in place between frames: the surface shading's
 * back face (a clockwise quad, both faces drawn) without, then with, TWO_TONE (its own blue),
 * then without again. Returns each frame's left centre pixel and the programs the scene drew.
 */
window.runMutatedFeatures = () => {
  const scene = createScene(gl);
  /** @type {import('/src/shading/features.js').Features} */
  const features = { shading: 'surface', twoTone: false };
  const item = {
    mesh: quad(true),
    features,
    uniforms: {
      modelViewMatrix: identity,
      projectionMatrix: identity,
      normalMatrix: mat3.create(),
      lightPosition: new Float32Array([0, 0, 1, 0]),
      ambientProduct: new Float32Array([0.2, 0.1, 0.05, 1]),
      diffuseProduct: new Float32Array([0.8, 0.4, 0.1, 1]),
      specularProduct: new Float32Array([0, 0, 0, 1]),
      shininess: 10,
      attenuation: new Float32Array([1, 0, 0]),
      backAmbientProduct: new Float32Array([0, 0, 0.3, 1]),
      backDiffuseProduct: new Float32Array([0, 0, 0.9, 1]),
    },
    state: NO_CULL,
    viewport: LEFT,
  };
  const frames = [];
  for (const twoTone of [false, true, false]) {
    features.twoTone = twoTone;
    scene.begin();
    scene.clear();
    scene.draw(item);
    const px = centres(scene)[0];
    scene.end();
    frames.push({ twoTone, pixel: px, programs: scene.report().programs.map((p) => p.key) });
  }
  const error = gl.getError();
  scene.dispose();
  return { frames, error };
};
window.probeReady = true;

/**
 * A ping-pong's step run again: draw into A, then into B reading A (A is left on unit 0), then
 * into A again with no texture given. The program's sampler sits on unit 0, which still holds
 * A: WebGL refuses the feedback loop and skips the draw unless the renderer empties the unit.
 * Returns A's centre pixel after A was cleared red and drawn white, and GL's error.
 */
window.runFeedback = () => {
  const scene = createScene(gl);
  const a = scene.target('feedback a', 16, 16, { depth: 'none' });
  const b = scene.target('feedback b', 16, 16, { depth: 'none' });
  const values = {
    resolution: new Float32Array([16, 16]),
    jitter: new Float32Array([0.5, 0.5]),
    radius: 0.9,
    lightDirection: new Float32Array([0, 0, 1]),
    color: new Float32Array([1, 1, 1]),
    terms: new Float32Array([1, 0, 0, 1]),
    shininess: 1,
    count: 0,
  };
  const item = {
    mesh: FULL_SCREEN_QUAD,
    program: scene.programFiles('fullscreen3.vert', 'float/sphere.frag'),
    uniforms: values,
    state: FULL_SCREEN,
    /** @type {Record<string, any>|null} */ textures: null,
    viewport: /** @type {[number, number, number, number]} */ ([0, 0, 16, 16]),
    /** @type {any} */ target: a,
  };
  scene.draw(item);
  item.target = b;
  item.textures = { previous: a };
  values.count = 2;
  scene.draw(item);
  scene.clear(a, [1, 0, 0, 1]);
  item.target = a;
  item.textures = null;
  values.count = 0;
  scene.draw(item);
  const px = new Uint8Array(4);
  scene.read(a, [8, 8, 1, 1], px);
  const error = gl.getError();
  scene.dispose();
  return { pixel: Array.from(px), error };
};
