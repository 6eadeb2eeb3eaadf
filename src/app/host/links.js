/**
 * The header's two ways to take a frame away: "Save image (PNG)" (the canvas as drawn, at its
 * real size, named after the page) and "Link to this view" (the camera, the panel and any shader
 * edits, in one URL to open later).
 */
import { bindText } from '../ui/i18n.js';
import { el } from '../ui/dom.js';
import { currentEdits } from '../scene/programs.js';
import { encodeShareLink } from '../editor/edits.js';
import { encodeView } from './viewLink.js';

/**
 * @param {{ header: HTMLElement, canvas: HTMLCanvasElement, page: () => string,
 *   view: () => import('./viewLink.js').View, askFrame: () => void,
 *   status: import('../ui/statusLine.js').Channel, saved: (bytes: number) => void }} parts
 *   askFrame: draw a frame, after which `afterFrame()` saves it; saved: the PNG's size (tests)
 */
export function addLinks({ header, canvas, page, view, askFrame, status, saved }) {
  let saveNext = false;
  const saveButton = el(
    'button',
    { type: 'button', class: 'save', 'data-testid': 'save-png' },
    header,
  );
  bindText(saveButton, { pt: 'Salvar imagem (PNG)', en: 'Save image (PNG)' });
  saveButton.addEventListener('click', () => {
    saveNext = true;
    askFrame();
  });
  // In the task that drew the frame: the drawing buffer is still there (no preserveDrawingBuffer).
  const savePng = () =>
    canvas.toBlob((blob) => {
      if (!blob) {
        status(
          { pt: 'A imagem não pôde ser salva.', en: 'The image could not be saved.' },
          'error',
        );
        return;
      }
      const a = /** @type {HTMLAnchorElement} */ (
        el('a', { href: URL.createObjectURL(blob), download: `shading-lab-${page()}.png` })
      );
      a.click();
      saved(blob.size);
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    }, 'image/png');

  const viewButton = el(
    'button',
    { type: 'button', class: 'view-link', id: 'view-link', 'data-testid': 'view-link' },
    header,
  );
  bindText(viewButton, { pt: 'Link para esta vista', en: 'Link to this view' });
  const viewOut = /** @type {HTMLInputElement} */ (
    el(
      'input',
      // Named by the button beside it, in the language shown.
      {
        type: 'text',
        readonly: '',
        class: 'view-url',
        'aria-labelledby': 'view-link',
        'data-testid': 'view-url',
      },
      header,
    )
  );
  viewOut.hidden = true;
  viewButton.addEventListener('click', () => {
    const edits = currentEdits();
    const parts = [encodeView(view())];
    if (Object.keys(edits).length) parts.push(encodeShareLink(edits));
    const url = `${location.origin}${location.pathname}${location.search}#${parts.join('&')}`;
    viewOut.hidden = false;
    viewOut.value = url;
    viewOut.select();
    navigator.clipboard?.writeText(url).catch(() => {});
  });
  return {
    /** After each frame: save it if "Save image" asked for it. */
    afterFrame() {
      if (!saveNext) return;
      saveNext = false;
      savePng();
    },
  };
}
