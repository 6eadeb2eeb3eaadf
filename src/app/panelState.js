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
    /** @returns {import('./viewLink.js').Setting[]} */
    save: () =>
      settingControllers().map((c) => ({
        property: c.property,
        value: /** @type {any} */ (c.save()),
      })),
    /**
     * After a remount, give each controller that the student had changed its value back, through
     * the controller (so the page rebuilds what depends on it). A panel of another shape (the
     * page built different controllers) is left as mounted.
     * @param {{ property: string, value: unknown }[]} saved
     * @returns {boolean} false when the panel is of another shape (nothing was changed)
     */
    restore(saved) {
      const now = settingControllers();
      if (now.length !== saved.length) return false;
      now.forEach((c, i) => {
        const s = saved[i];
        if (s.property !== c.property) return;
        if (JSON.stringify(c.save()) === JSON.stringify(s.value)) return;
        try {
          c.load(s.value);
        } catch {
          // A controller an earlier one's change rebuilt away: the page's own value stands.
        }
      });
      return true;
    },
  };
}
