/**
 * The panels' number boxes in the page's language. lil-gui writes a number box with a decimal
 * point and reads it with parseFloat, which stops at a comma: a Portuguese student who typed
 * 0,25 silently got 0. On a Portuguese page a box shows the decimal comma, and a comma the
 * student types (or one already shown, for the arrow keys and the wheel, which read the box too)
 * becomes a point just before lil-gui reads the box: the listeners run first, in the capture
 * phase, on the document. While the box has the focus it shows what lil-gui reads. On a touch
 * screen lil-gui makes a browser number box, which writes the number in the browser's locale
 * (a phone showed 0.15 on the Portuguese page whose desktop showed 0,15) and would refuse a
 * comma: it becomes a text box too, in the page's language like the others, with a decimal
 * keypad (inputmode) where the range has no negative numbers and the full keyboard where it does
 * (a decimal keypad has no minus sign on some phones).
 */
import { NumberController } from 'lil-gui';
import { lang, onLang } from '../ui/i18n.js';

let installed = false;

/** Whether `e` is a lil-gui text number box. @param {EventTarget|null} e @returns {e is HTMLInputElement} */
function isBox(e) {
  return e instanceof HTMLInputElement && e.type === 'text' && !!e.closest('.lil-number');
}

/** The box as lil-gui reads it: commas as points, the caret kept. @param {HTMLInputElement} box */
function toPoint(box) {
  if (!box.value.includes(',')) return;
  const at = box.selectionStart;
  box.value = box.value.replace(/,/g, '.');
  if (at !== null && document.activeElement === box) box.setSelectionRange(at, at);
}

/** @param {() => Iterable<{ updateDisplay: () => unknown }>} controllers  redrawn on a switch */
export function localNumberBoxes(controllers) {
  onLang(() => {
    for (const c of controllers()) c.updateDisplay();
  });
  if (installed) return;
  installed = true;
  const show = NumberController.prototype.updateDisplay;
  NumberController.prototype.updateDisplay = function () {
    const box = this.$input;
    if (box.type === 'number') {
      box.type = 'text';
      box.removeAttribute('step');
      box.dataset.touch = '';
    }
    if (box.dataset.touch !== undefined) {
      const mode = this._min >= 0 ? 'decimal' : 'text';
      if (box.inputMode !== mode) box.inputMode = mode;
    }
    show.call(this);
    if (lang() === 'pt' && box.type === 'text' && document.activeElement !== box) {
      box.value = box.value.replace('.', ',');
    }
    return this;
  };
  const before = (/** @type {Event} */ e) => {
    if (lang() === 'pt' && isBox(e.target)) toPoint(e.target);
  };
  document.addEventListener('input', before, true);
  document.addEventListener('wheel', before, { capture: true, passive: true });
  document.addEventListener(
    'keydown',
    (e) => {
      if (e.code === 'ArrowUp' || e.code === 'ArrowDown') before(e);
    },
    true,
  );
}
