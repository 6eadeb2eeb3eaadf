/**
 * The names of the models and surfaces the pages offer, in both languages, in one place (the
 * same surface is called the same on every page), and a dropdown option from one.
 */

/** @type {Readonly<Record<string, import('./i18n.js').Msg>>} */
export const NAMES = Object.freeze({
  sphere: { pt: 'esfera', en: 'sphere' },
  ellipsoid: { pt: 'elipsóide', en: 'ellipsoid' },
  torus: { pt: 'toro', en: 'torus' },
  cube: { pt: 'cubo', en: 'cube' },
  mobius: { pt: 'Möbius', en: 'Möbius' },
  klein: { pt: 'garrafa de Klein', en: 'Klein bottle' },
  supertoroid: { pt: 'supertoróide', en: 'supertoroid' },
  superquadric: { pt: 'superquádrica', en: 'superquadric' },
  glyphs: { pt: 'glifos (campo tensorial)', en: 'glyphs (tensor field)' },
});

/** Dropdown options for these models, by their names. @param {string[]} values */
export const modelOptions = (values) => values.map((value) => ({ value, label: NAMES[value] }));
