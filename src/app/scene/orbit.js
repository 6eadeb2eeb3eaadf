/**
 * Orbit camera: drag (mouse or one finger) or the arrow keys to turn, wheel, pinch or +/- to zoom,
 * reset (double click, 0 or Home).
 * The state is plain numbers; `viewMatrix` writes into a caller's matrix (no allocation).
 */
import { mat4, vec3 } from 'gl-matrix';

const MIN_PITCH = -Math.PI / 2 + 0.01;
const MAX_PITCH = Math.PI / 2 - 0.01;

/**
 * @param {{ yaw?: number, pitch?: number, distance?: number, target?: [number, number, number],
 *   minDistance?: number, maxDistance?: number }} [init]
 */
export function createOrbit(init = {}) {
  const home = {
    yaw: init.yaw ?? 0.6,
    pitch: init.pitch ?? 0.35,
    distance: init.distance ?? 4,
  };
  const target = vec3.fromValues(...(init.target ?? [0, 0, 0]));
  const minDistance = init.minDistance ?? 0.5;
  const maxDistance = init.maxDistance ?? 50;
  const eye = vec3.create();
  const up = vec3.fromValues(0, 1, 0);
  const state = { ...home };
  const clampPitch = (/** @type {number} */ p) => Math.min(MAX_PITCH, Math.max(MIN_PITCH, p));
  const clampDistance = (/** @type {number} */ d) =>
    Math.min(maxDistance, Math.max(minDistance, d));
  const orbit = {
    state,
    target,
    eye,
    /** @param {number} dx radians @param {number} dy radians */
    rotate(dx, dy) {
      state.yaw -= dx;
      state.pitch = clampPitch(state.pitch + dy);
    },
    /** @param {number} factor > 1 moves away */
    zoom(factor) {
      if (!(factor > 0) || !Number.isFinite(factor)) return;
      state.distance = clampDistance(state.distance * factor);
    },
    reset() {
      Object.assign(state, home);
    },
    /**
     * Put the camera where a view link says, within the orbit's range.
     * @param {{ yaw: number, pitch: number, distance: number }} to
     */
    set(to) {
      state.yaw = to.yaw;
      state.pitch = clampPitch(to.pitch);
      state.distance = clampDistance(to.distance);
    },
    /** @param {mat4} out */
    viewMatrix(out) {
      const cp = Math.cos(state.pitch);
      eye[0] = target[0] + state.distance * cp * Math.sin(state.yaw);
      eye[1] = target[1] + state.distance * Math.sin(state.pitch);
      eye[2] = target[2] + state.distance * cp * Math.cos(state.yaw);
      return mat4.lookAt(out, eye, target, up);
    },
  };
  return orbit;
}

/**
 * Mouse, touch and pen through pointer events; two pointers pinch.
 * @param {HTMLElement} el
 * @param {ReturnType<typeof createOrbit>} orbit
 * @param {() => void} changed
 */
export function bindOrbit(el, orbit, changed) {
  /** @type {Map<number, {x: number, y: number}>} */
  const pointers = new Map();
  let pinch = 0;
  el.style.touchAction = 'none';
  const spread = () => {
    const [a, b] = [...pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  };
  el.addEventListener('pointerdown', (e) => {
    el.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) pinch = spread();
  });
  el.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p) return;
    if (pointers.size === 1) {
      const s = (2 * Math.PI) / Math.max(200, el.clientWidth);
      orbit.rotate((e.clientX - p.x) * s, (e.clientY - p.y) * s);
    }
    p.x = e.clientX;
    p.y = e.clientY;
    if (pointers.size === 2) {
      const d = spread();
      if (pinch > 0 && d > 0) orbit.zoom(pinch / d);
      pinch = d;
    }
    changed();
  });
  const up = (/** @type {PointerEvent} */ e) => {
    pointers.delete(e.pointerId);
    pinch = 0;
  };
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', up);
  el.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      orbit.zoom(Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.002))));
      changed();
    },
    { passive: false },
  );
  el.addEventListener('dblclick', () => {
    orbit.reset();
    changed();
  });
  // The keyboard does what the pointer does, on the focused canvas: arrows turn (a 15th of a
  // half turn a press), + and - zoom, 0 or Home resets.
  const STEP = Math.PI / 15;
  el.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const turn = /** @type {Record<string, [number, number]>} */ ({
      ArrowLeft: [-STEP, 0],
      ArrowRight: [STEP, 0],
      ArrowUp: [0, -STEP],
      ArrowDown: [0, STEP],
    })[e.key];
    if (turn) orbit.rotate(turn[0], turn[1]);
    else if (e.key === '+' || e.key === '=') orbit.zoom(1 / 1.1);
    else if (e.key === '-' || e.key === '_') orbit.zoom(1.1);
    else if (e.key === '0' || e.key === 'Home') orbit.reset();
    else return;
    e.preventDefault();
    changed();
  });
}
