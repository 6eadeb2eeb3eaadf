/**
 * The canvas's size, and full screen for the projector: the stage (the canvas and its labels)
 * fills the screen, with the control panel floating over it, folded until opened. The button or
 * the F key (outside text fields) toggles it; Esc leaves it too.
 *
 * Capture mode: a fixed size at device pixel ratio 1. Otherwise the column's width (at most 2
 * device pixels per CSS pixel), or in full screen the largest canvas of the page's shape that
 * fits the screen (letterboxed).
 *
 * `?scale=` (0.1 to 1) renders at that fraction of those pixels, shown at the same size: a slow
 * laptop keeps a fluid picture, and tests that read no pixels (the page's text, focus, links)
 * do not pay for a full-size frame. It changes no layout.
 */
import { onLang, t } from '../ui/i18n.js';
import { el } from '../ui/dom.js';

const CAPTURE_SIZE = { width: 800, height: 450 };

/**
 * @param {{ canvas: HTMLCanvasElement, stage: HTMLElement, capture: boolean, scale?: number }} parts
 *   scale: the render scale (1: every device pixel)
 */
export function createSizing({ canvas, stage, capture, scale = 1 }) {
  const isFull = () => document.fullscreenElement === stage;
  const size = () => {
    if (capture) {
      canvas.style.width = `${CAPTURE_SIZE.width}px`;
      canvas.style.height = `${CAPTURE_SIZE.height}px`;
      canvas.width = Math.round(CAPTURE_SIZE.width * scale);
      canvas.height = Math.round(CAPTURE_SIZE.height * scale);
      return;
    }
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const aspect = CAPTURE_SIZE.width / CAPTURE_SIZE.height;
    const w = isFull()
      ? Math.floor(Math.min(stage.clientWidth, stage.clientHeight * aspect))
      : Math.max(320, stage.clientWidth);
    const h = Math.round(w / aspect);
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    canvas.width = Math.max(1, Math.round(w * dpr * scale));
    canvas.height = Math.max(1, Math.round(h * dpr * scale));
  };
  return { isFull, size };
}

/**
 * The render scale a `?scale=` asks for: clamped to [0.1, 1] (1 when absent or not a number),
 * telling `outside` what was given and what is used when it had to be.
 * @param {string|null} raw @param {(shown: string, used: number) => void} outside
 */
export function renderScale(raw, outside) {
  const asked = raw === null ? 1 : Number(raw);
  const scale = Number.isFinite(asked) ? Math.min(1, Math.max(0.1, asked)) : 1;
  if (scale !== asked) outside(String(raw).slice(0, 20), scale);
  return scale;
}

/**
 * The full-screen button and key.
 * @param {{ header: HTMLElement, stage: HTMLElement, aside: HTMLElement, guiHost: HTMLElement,
 *   gui: any, isFull: () => boolean, resized: () => void,
 *   status: import('../ui/statusLine.js').Channel }} parts  resized: after entering or leaving
 */
export function addFullScreen({ header, stage, aside, guiHost, gui, isFull, resized, status }) {
  const fullButton = el(
    'button',
    { type: 'button', class: 'full', 'data-testid': 'fullscreen' },
    header,
  );
  const showFull = () =>
    (fullButton.textContent = t(
      isFull()
        ? { pt: 'Sair da tela cheia', en: 'Exit full screen' }
        : { pt: 'Tela cheia (F)', en: 'Full screen (F)' },
    ));
  onLang(showFull);
  const toggleFull = () => {
    const done = isFull() ? document.exitFullscreen() : stage.requestFullscreen();
    done.catch((/** @type {Error} */ e) =>
      status(
        { pt: `Tela cheia recusada: ${e.message}`, en: `Full screen refused: ${e.message}` },
        'warn',
      ),
    );
  };
  fullButton.addEventListener('click', toggleFull);
  document.addEventListener('keydown', (e) => {
    const target = /** @type {HTMLElement|null} */ (e.target);
    if (e.key !== 'f' && e.key !== 'F') return;
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (target?.closest('input, textarea, select, [contenteditable], .cm-editor')) return;
    e.preventDefault();
    toggleFull();
  });
  let panelWasOpen = true;
  document.addEventListener('fullscreenchange', () => {
    const full = isFull();
    if (full && guiHost.parentElement !== stage) {
      panelWasOpen = !gui._closed;
      stage.appendChild(guiHost);
      gui.close();
    } else if (!full && guiHost.parentElement === stage) {
      aside.prepend(guiHost);
      gui.open(panelWasOpen);
    }
    showFull();
    resized();
  });
}
