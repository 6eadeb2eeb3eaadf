/**
 * Move point lights by dragging their markers in the scene: a press within a few pixels of a
 * marker picks that light (instead of orbiting), and the drag moves it in the plane facing the
 * camera, at its depth. The panel's sliders show the new position.
 */
import { mat4, vec4 } from 'gl-matrix';

const PICK_RADIUS_PX = 14;

/**
 * @param {import('../host/page.js').PageContext} ctx
 * @param {{ u: { view: mat4, projectionMatrix: mat4 } }} scene  the lit scene (its last camera)
 * @param {Array<{ enabled: boolean, position: number[] }>} lights
 * @param {() => void} changed
 * @param {() => boolean} [active]  whether the markers are shown (and so can be picked)
 */
export function bindLightDragging(ctx, scene, lights, changed, active = () => true) {
  const { canvas } = ctx;
  const vp = mat4.create();
  const inv = mat4.create();
  const p = vec4.create();
  /** @type {{ index: number, depth: number, id: number }|null} */
  let drag = null;

  /** Screen position (CSS px from the canvas' top left) and NDC depth of light i, or null. */
  const project = (/** @type {number} */ i) => {
    const l = lights[i];
    if (!l.enabled || l.position[3] === 0) return null;
    mat4.multiply(vp, scene.u.projectionMatrix, scene.u.view);
    vec4.set(p, l.position[0], l.position[1], l.position[2], 1);
    vec4.transformMat4(p, p, vp);
    if (!(p[3] > 0)) return null;
    const r = canvas.getBoundingClientRect();
    return {
      x: ((p[0] / p[3] + 1) / 2) * r.width,
      y: ((1 - p[1] / p[3]) / 2) * r.height,
      depth: p[2] / p[3],
    };
  };

  canvas.addEventListener(
    'pointerdown',
    (e) => {
      const r = canvas.getBoundingClientRect();
      const x = e.clientX - r.left;
      const y = e.clientY - r.top;
      if (!active()) return;
      let best = -1;
      let bestD = PICK_RADIUS_PX;
      let depth = 0;
      for (let i = 0; i < lights.length; i++) {
        const s = project(i);
        if (!s) continue;
        const d = Math.hypot(s.x - x, s.y - y);
        if (d < bestD) {
          bestD = d;
          best = i;
          depth = s.depth;
        }
      }
      if (best < 0) return; // not on a marker: the orbit handles it
      drag = { index: best, depth, id: e.pointerId };
      canvas.setPointerCapture(e.pointerId);
      e.stopImmediatePropagation();
      e.preventDefault();
    },
    { capture: true, signal: ctx.signal },
  );
  canvas.addEventListener(
    'pointermove',
    (e) => {
      if (!drag || e.pointerId !== drag.id) return;
      e.stopImmediatePropagation();
      const r = canvas.getBoundingClientRect();
      const nx = ((e.clientX - r.left) / r.width) * 2 - 1;
      const ny = 1 - ((e.clientY - r.top) / r.height) * 2;
      mat4.multiply(vp, scene.u.projectionMatrix, scene.u.view);
      if (!mat4.invert(inv, vp)) return;
      vec4.set(p, nx, ny, drag.depth, 1);
      vec4.transformMat4(p, p, inv);
      if (!(Math.abs(p[3]) > 1e-12)) return;
      const pos = lights[drag.index].position;
      pos[0] = p[0] / p[3];
      pos[1] = p[1] / p[3];
      pos[2] = p[2] / p[3];
      changed();
    },
    { capture: true, signal: ctx.signal },
  );
  const end = (/** @type {PointerEvent} */ e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    e.stopImmediatePropagation();
  };
  canvas.addEventListener('pointerup', end, { capture: true, signal: ctx.signal });
  canvas.addEventListener('pointercancel', end, { capture: true, signal: ctx.signal });
  return { project };
}
