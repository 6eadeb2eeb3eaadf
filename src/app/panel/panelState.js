/**
 * The panel's settings, kept across a remount (a context loss) and carried by a view link:
 * controller by controller in build order, in lil-gui's own save format (numbers as they are,
 * colours as hex).
 */

/**
 * @param {import('lil-gui').default} gui
 */
export function createPanelState(gui) {
  /** The controllers that hold a setting (not buttons), in build order. */
  const settingControllers = () =>
    gui.controllersRecursive().filter((c) => typeof c.save() !== 'function');
  return {
    /** @returns {import('../host/viewLink.js').Setting[]} */
    save: () =>
      settingControllers().map((c) => ({
        property: c.property,
        value: /** @type {any} */ (c.save()),
      })),
    /**
     * After a remount, give each controller that the student had changed its value back, through
     * the controller (so the page rebuilds what depends on it). A panel of another shape (the
     * page built different controllers) is left as mounted. A view link is text anyone can edit:
     * a number that is not finite keeps the page's value, one outside the control's range is
     * clamped to it (lil-gui's load does neither), each said in `messages`.
     * @param {{ property: string, value: unknown }[]} saved
     * @param {import('../ui/i18n.js').Msg[]} [messages]  receives what was not used as given
     * @returns {boolean} false when the panel is of another shape (nothing was changed)
     */
    restore(saved, messages = []) {
      const now = settingControllers();
      if (now.length !== saved.length) return false;
      now.forEach((c, i) => {
        const s = saved[i];
        if (s.property !== c.property) return;
        let value = s.value;
        const name = c._name ?? c.property;
        if (typeof c.getValue() === 'number') {
          const { _min: min = -Infinity, _max: max = Infinity } = /** @type {any} */ (c);
          const v = typeof value === 'number' ? value : Number.NaN;
          if (!Number.isFinite(v)) {
            messages.push({
              pt: `Link: ${name} = ${String(value).slice(0, 20)} não é um número finito; usando ${c.getValue()}.`,
              en: `Link: ${name} = ${String(value).slice(0, 20)} is not a finite number; using ${c.getValue()}.`,
            });
            return;
          }
          value = Math.min(max, Math.max(min, v));
          if (value !== v)
            messages.push({
              pt: `Link: ${name} = ${v} fora do intervalo [${min}, ${max}]; usando ${value}.`,
              en: `Link: ${name} = ${v} is outside [${min}, ${max}]; using ${value}.`,
            });
        }
        if (JSON.stringify(c.save()) === JSON.stringify(value)) return;
        try {
          c.load(value);
        } catch {
          // A controller an earlier one's change rebuilt away: the page's own value stands.
        }
      });
      return true;
    },
  };
}
