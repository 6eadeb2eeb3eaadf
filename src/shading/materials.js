/**
 * Classic materials for the Blinn-Phong model (RGBA, shininess as the exponent).
 * Source: the "common materials" table of McReynolds & Blythe, Advanced Graphics Programming Using
 * OpenGL (Morgan Kaufmann, 2005), the same numbers as Mark Kilgard's teapots.c for OpenGL
 * (shininess there is a fraction of 128; multiplied out here). "lecture" is the slide's material.
 */
export const MATERIALS = Object.freeze({
  lecture: {
    ambient: [1, 0, 1, 1],
    diffuse: [1, 0.8, 0, 1],
    specular: [1, 0.8, 0, 1],
    shininess: 100,
  },
  gold: {
    ambient: [0.24725, 0.1995, 0.0745, 1],
    diffuse: [0.75164, 0.60648, 0.22648, 1],
    specular: [0.628281, 0.555802, 0.366065, 1],
    shininess: 51.2,
  },
  chrome: {
    ambient: [0.25, 0.25, 0.25, 1],
    diffuse: [0.4, 0.4, 0.4, 1],
    specular: [0.774597, 0.774597, 0.774597, 1],
    shininess: 76.8,
  },
  'red plastic': {
    ambient: [0, 0, 0, 1],
    diffuse: [0.5, 0, 0, 1],
    specular: [0.7, 0.6, 0.6, 1],
    shininess: 32,
  },
  jade: {
    ambient: [0.135, 0.2225, 0.1575, 1],
    diffuse: [0.54, 0.89, 0.63, 1],
    specular: [0.316228, 0.316228, 0.316228, 1],
    shininess: 12.8,
  },
  brass: {
    ambient: [0.329412, 0.223529, 0.027451, 1],
    diffuse: [0.780392, 0.568627, 0.113725, 1],
    specular: [0.992157, 0.941176, 0.807843, 1],
    shininess: 27.89743616,
  },
});

/** @typedef {keyof typeof MATERIALS} MaterialName */

/** A mutable copy. @param {MaterialName} name */
export function material(name) {
  return JSON.parse(JSON.stringify(MATERIALS[name]));
}

/**
 * Light presets: up to four lights, world coordinates, the point lights placed where the default
 * camera sees their markers. "lecture" is the slide's single red light.
 */
export const LIGHT_RIGS = Object.freeze({
  lecture: [
    {
      position: [1, 2, 3, 1],
      ambient: [1, 0, 0, 1],
      diffuse: [1, 0, 0, 1],
      specular: [1, 0, 0, 1],
      attenuation: [1, 0, 0],
    },
  ],
  studio: [
    {
      position: [1.6, 1.2, 1.0, 1],
      ambient: [0.15, 0.15, 0.15, 1],
      diffuse: [0.9, 0.9, 0.85, 1],
      specular: [1, 1, 1, 1],
      attenuation: [1, 0, 0],
    },
    {
      position: [-1.9, 0.8, 1.4, 1],
      ambient: [0, 0, 0, 1],
      diffuse: [0.25, 0.3, 0.45, 1],
      specular: [0.3, 0.3, 0.4, 1],
      attenuation: [1, 0, 0],
    },
    {
      position: [0, 2, -5, 0],
      ambient: [0, 0, 0, 1],
      diffuse: [0.35, 0.3, 0.25, 1],
      specular: [0.5, 0.5, 0.5, 1],
      attenuation: [1, 0, 0],
    },
  ],
  'four colours': [
    {
      position: [1.6, 1.2, 1.0, 1],
      ambient: [0.05, 0.05, 0.05, 1],
      diffuse: [0.8, 0.2, 0.2, 1],
      specular: [1, 0.6, 0.6, 1],
      attenuation: [1, 0, 0.02],
    },
    {
      position: [-1.4, 1.1, 1.3, 1],
      ambient: [0.05, 0.05, 0.05, 1],
      diffuse: [0.2, 0.8, 0.2, 1],
      specular: [0.6, 1, 0.6, 1],
      attenuation: [1, 0, 0.02],
    },
    {
      position: [0.2, 1.3, -1.4, 1],
      ambient: [0.05, 0.05, 0.05, 1],
      diffuse: [0.2, 0.2, 0.8, 1],
      specular: [0.6, 0.6, 1, 1],
      attenuation: [1, 0, 0.02],
    },
    {
      position: [0, -3, 1, 0],
      ambient: [0, 0, 0, 1],
      diffuse: [0.3, 0.3, 0.3, 1],
      specular: [0.3, 0.3, 0.3, 1],
      attenuation: [1, 0, 0],
    },
  ],
});

/** @typedef {keyof typeof LIGHT_RIGS} RigName */

/** Four mutable lights (the rig's, then disabled spares). @param {RigName} name */
export function lightRig(name) {
  const rig = JSON.parse(JSON.stringify(LIGHT_RIGS[name]));
  const spare = {
    position: [0, 4, 0, 1],
    ambient: [0, 0, 0, 1],
    diffuse: [0.5, 0.5, 0.5, 1],
    specular: [0.5, 0.5, 0.5, 1],
    attenuation: [1, 0, 0],
  };
  const lights = [];
  for (let i = 0; i < 4; i++)
    lights.push({ enabled: i < rig.length, ...(rig[i] ?? JSON.parse(JSON.stringify(spare))) });
  return lights;
}

/** What the panel calls each material, in both languages. */
export const MATERIAL_LABELS = Object.freeze({
  lecture: { pt: 'da aula', en: 'lecture' },
  gold: { pt: 'ouro', en: 'gold' },
  chrome: { pt: 'cromo', en: 'chrome' },
  'red plastic': { pt: 'plástico vermelho', en: 'red plastic' },
  jade: { pt: 'jade', en: 'jade' },
  brass: { pt: 'latão', en: 'brass' },
});

/** What the panel calls each light rig, in both languages. */
export const RIG_LABELS = Object.freeze({
  lecture: { pt: 'da aula', en: 'lecture' },
  studio: { pt: 'estúdio', en: 'studio' },
  'four colours': { pt: 'quatro cores', en: 'four colours' },
});
