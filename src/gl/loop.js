/**
 * Render on demand: `invalidate()` asks for one frame at the next animation frame; nothing draws
 * while nothing changes.
 */

/**
 * @param {() => void} draw
 * @param {{ after?: () => void }} [opts]  `after` runs after every frame (capture signalling)
 */
export function createRenderLoop(draw, { after } = {}) {
  let pending = false;
  let frames = 0;
  const tick = () => {
    pending = false;
    draw();
    frames++;
    if (after) after();
  };
  return {
    invalidate() {
      if (pending) return;
      pending = true;
      requestAnimationFrame(tick);
    },
    get frames() {
      return frames;
    },
  };
}
