/**
 * One light and one material for the one-light pages, as plain data (RGBA arrays, world
 * coordinates). The slide's values themselves live in materials.js.
 */
import { LIGHT_RIGS, MATERIALS } from './materials.js';

/**
 * The lecture's values (slides "Especificando fontes de luz" and "Especificando materiais").
 * With them the ambient product La * Ka = (1, 0, 0) alone already saturates the red channel, and
 * green and blue stay 0 everywhere (the light has none): the sphere is a flat red disc. That is
 * what the slide's numbers give; the "studio" preset shows the model's terms.
 */
export const LECTURE = Object.freeze({
  light: LIGHT_RIGS.lecture[0],
  material: MATERIALS.lecture,
});

/** A white point light on orange plastic: every term of the model visible and unsaturated. */
export const STUDIO = Object.freeze({
  light: {
    position: [2, 3, 4, 1],
    ambient: [0.2, 0.2, 0.2, 1],
    diffuse: [0.9, 0.9, 0.9, 1],
    specular: [1, 1, 1, 1],
    attenuation: [1, 0, 0],
  },
  material: {
    ambient: [1, 0.45, 0.1, 1],
    diffuse: [0.85, 0.38, 0.08, 1],
    specular: [0.6, 0.6, 0.6, 1],
    shininess: 40,
  },
});

/** @param {any} v */
const clone = (v) => JSON.parse(JSON.stringify(v));

/** A mutable copy of a preset. @param {typeof LECTURE} p */
export function copyPreset(p) {
  return clone(p);
}
