/**
 * The checks of an exercise, written short: a camera (yaw, pitch, distance), a light (world
 * position, w = 0 a direction), its attenuation, a material and its shininess. The first three are
 * shown to the student; the rest are graded and not shown, so that a shader tuned to the views it
 * sees does not pass. Pure data.
 */

/** A white light: a dim ambient, full diffuse and specular. */
const LIGHT_WHITE = Object.freeze({
  ambient: [0.25, 0.25, 0.25, 1],
  diffuse: [1, 1, 1, 1],
  specular: [1, 1, 1, 1],
});

/** Plastics: a coloured diffuse and a white-ish highlight. @type {Record<string, any>} */
const PLASTIC = Object.freeze({
  orange: {
    ambient: [1, 0.55, 0.2, 1],
    diffuse: [0.8, 0.42, 0.12, 1],
    specular: [0.6, 0.6, 0.6, 1],
  },
  blue: { ambient: [0.3, 0.45, 1, 1], diffuse: [0.15, 0.3, 0.8, 1], specular: [0.7, 0.7, 0.7, 1] },
  green: {
    ambient: [0.35, 1, 0.4, 1],
    diffuse: [0.2, 0.65, 0.25, 1],
    specular: [0.5, 0.5, 0.5, 1],
  },
});

/**
 * @typedef {{ view: [number, number, number], light: [number, number, number, number],
 *   attenuation?: [number, number, number], shininess: number, material?: string,
 *   shown?: boolean, bumpHeight?: number }} ShortCheck
 */

/**
 * @param {ShortCheck[]} list
 * @param {{ shown?: number }} [opts] how many of the first are shown (3)
 * @returns {import('./catalog.js').Check[]}
 */
export function checks(list, { shown = 3 } = {}) {
  return list.map((c, i) => {
    const m = PLASTIC[c.material ?? 'orange'];
    if (!m) throw new Error(`no material "${c.material}"`);
    const isShown = c.shown ?? i < shown;
    return {
      id: `c${i + 1}`,
      shown: isShown,
      label: isShown
        ? { pt: `verificação ${i + 1}`, en: `check ${i + 1}` }
        : { pt: `verificação ${i + 1} (oculta)`, en: `check ${i + 1} (hidden)` },
      view: { yaw: c.view[0], pitch: c.view[1], distance: c.view[2] },
      light: {
        position: [...c.light],
        ...LIGHT_WHITE,
        attenuation: c.attenuation ? [...c.attenuation] : [1, 0, 0],
      },
      material: { ...m, shininess: c.shininess },
      ...(c.bumpHeight === undefined ? {} : { bumpHeight: c.bumpHeight }),
    };
  });
}
