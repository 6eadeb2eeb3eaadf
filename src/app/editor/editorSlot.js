/**
 * "Edit shaders": the header's button, and the editor it opens (loaded on first use, so a page
 * that is only looked at never downloads CodeMirror). One editor for the page shown; a page
 * shown in place gets a new one.
 */
import { bindText } from '../ui/i18n.js';
import { el } from '../ui/dom.js';

/**
 * @typedef {{ open: () => void, refresh: () => void, destroy: () => void,
 *   notice: (m: import('../ui/i18n.js').Msg|string|null, level?: string) => void }} Editor
 */

/**
 * @param {{ gl: WebGL2RenderingContext, header: HTMLElement, parent: HTMLElement,
 *   store: Storage|undefined, invalidate: () => void, page: () => string, shared: () => boolean,
 *   takeHeld: () => Record<string, string>|null, lesson: () => string|null,
 *   applied: () => void, opened: (editor: Editor|null) => void }} host
 *   takeHeld: the held-back edits, handed over once; applied: a new program draws next;
 *   opened: the editor made (or null when it goes)
 */
export function createEditorSlot(host) {
  /** @type {Editor|null} */
  let editor = null;
  const button = el(
    'button',
    { type: 'button', class: 'edit', 'data-testid': 'edit' },
    host.header,
  );
  bindText(button, { pt: 'Editar shaders', en: 'Edit shaders' });
  button.addEventListener('click', async () => {
    if (!editor) {
      const { createEditor } = await import('./editor.js');
      editor ??= createEditor({
        gl: host.gl,
        page: host.page(),
        store: host.store,
        invalidate: host.invalidate,
        parent: host.parent,
        shared: host.shared(),
        held: host.takeHeld(),
        lesson: host.lesson,
        applied: host.applied,
      });
      host.opened(editor);
    }
    editor.open();
  });
  return {
    button,
    /** The editor's notice line, when there is an editor. @type {Editor['notice']} */
    notice: (m, level) => editor?.notice(m, level),
    /** After a remount: files and pipeline afresh. */
    refresh: () => editor?.refresh(),
    /** Gone with its page. */
    destroy() {
      editor?.destroy();
      editor = null;
      host.opened(null);
    },
  };
}
