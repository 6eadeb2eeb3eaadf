/**
 * Parameter descriptions shared by the pages (params.js): an RGBA term (colour + alpha), a light,
 * a material. Values live in the page's params (plain arrays); the panel edits them in place.
 */

/**
 * @typedef {import('./params.js').Param} Param
 * @typedef {import('./params.js').Folder} Folder
 * @typedef {import('../ui/i18n.js').Msg} Msg
 */

/**
 * An RGBA term: its colour and its alpha, edited in place.
 * @param {import('../../shading/blinnPhong.js').RGBA} rgba @param {Msg} name
 * @param {Folder[]} folder
 * @returns {Param[]}
 */
function rgbaParams(rgba, name, folder) {
  return [
    // (Named 'rgba' in the panel's settings, as view links have always carried it.)
    { key: 'rgba', type: 'color', rgba, label: name, folder },
    {
      key: '3',
      type: 'number',
      value: rgba[3],
      object: rgba,
      min: 0,
      max: 1,
      step: 0.01,
      label: { pt: `${name.pt} α`, en: `${name.en} α` },
      folder,
    },
  ];
}

/**
 * A light's parameters (on, position, directional, its three terms, attenuation), edited in the
 * light's own arrays, in a folder of its own.
 * @param {import('../../shading/blinnPhong.js').Light & { enabled?: boolean }} light
 * @param {Folder} title
 * @returns {{ params: Param[], sync: () => void }} sync: after the light changed from outside
 */
export function lightParams(light, title) {
  const folder = [title];
  const pos = light.position;
  const w = { directional: pos[3] === 0 };
  /** @type {Param[]} */
  const params = [];
  if ('enabled' in light)
    params.push({
      key: 'enabled',
      type: 'boolean',
      value: !!light.enabled,
      object: light,
      label: { pt: 'ligada', en: 'on' },
      folder,
    });
  ['x', 'y', 'z'].forEach((axis, i) =>
    params.push({
      key: String(i),
      type: 'number',
      value: pos[i],
      object: pos,
      min: -10,
      max: 10,
      step: 0.05,
      label: { pt: axis, en: axis },
      folder,
    }),
  );
  params.push(
    {
      key: 'directional',
      type: 'boolean',
      value: w.directional,
      object: w,
      label: { pt: 'direcional (w = 0)', en: 'directional (w = 0)' },
      change: (v) => (pos[3] = v ? 0 : 1),
      folder,
    },
    ...rgbaParams(light.ambient, { pt: 'ambiente', en: 'ambient' }, folder),
    ...rgbaParams(light.diffuse, { pt: 'difusa', en: 'diffuse' }, folder),
    ...rgbaParams(light.specular, { pt: 'especular', en: 'specular' }, folder),
  );
  const att = [title, { pt: 'atenuação 1/(a + b d + c d²)', en: 'attenuation 1/(a + b d + c d²)' }];
  ['a', 'b', 'c'].forEach((k, i) =>
    params.push({
      key: String(i),
      type: 'number',
      value: light.attenuation[i],
      object: light.attenuation,
      min: 0,
      max: 2,
      step: 0.01,
      label: { pt: k, en: k },
      folder: att,
    }),
  );
  return { params, sync: () => (w.directional = pos[3] === 0) };
}

/**
 * The sphere pages' panel: one light, the material (both folded at first) and the sphere's
 * divisions (the lecture's sphere, shaded by the lecture's own shaders).
 * @param {{ light: import('../../shading/blinnPhong.js').Light,
 *   material: import('../../shading/blinnPhong.js').Material }} params
 * @param {{ segments: number, maxSegments: number }} sphere  the default and the largest
 * @returns {{ params: Param[], sync: () => void }}
 */
export function sphereLightParams(params, { segments, maxSegments }) {
  // Folded at first: the light's and the material's generic values would push the page's own
  // explanation and formula off the first screen (issue 35); a click on the title opens them.
  const light = lightParams(params.light, { pt: 'Luz', en: 'Light', closed: true });
  return {
    params: [
      ...light.params,
      ...materialParams(params.material, { closed: true }),
      {
        key: 'segments',
        type: 'number',
        value: segments,
        min: 4,
        max: maxSegments,
        integer: true,
        url: false,
        label: { pt: 'divisões da esfera', en: 'sphere divisions' },
      },
    ],
    sync: light.sync,
  };
}

/**
 * A material's parameters (its three terms and the shininess), edited in place.
 * @param {import('../../shading/blinnPhong.js').Material} m @param {{ closed?: boolean }} [opts]
 * @returns {Param[]}
 */
export function materialParams(m, { closed = false } = {}) {
  const folder = [{ pt: 'Material', en: 'Material', closed }];
  return [
    ...rgbaParams(m.ambient, { pt: 'ambiente', en: 'ambient' }, folder),
    ...rgbaParams(m.diffuse, { pt: 'difuso', en: 'diffuse' }, folder),
    ...rgbaParams(m.specular, { pt: 'especular', en: 'specular' }, folder),
    {
      key: 'shininess',
      type: 'number',
      value: m.shininess,
      object: m,
      // To 10⁶: the model and its shaders hold there (the reference test's shininess 10⁴ and
      // 10⁶ cases; the highlight shrinks to the mirror direction, never NaN).
      min: 0,
      max: 1e6,
      step: 1,
      label: { pt: 'brilho (β)', en: 'shininess (β)' },
      folder,
    },
  ];
}

const SHININESS_ADJUSTED = Object.freeze({
  pt: 'O brilho deve ser ≥ 0 e finito; ajustado.',
  en: 'Shininess must be finite and ≥ 0; adjusted.',
});
const ATTENUATION_ADJUSTED = Object.freeze({
  pt: 'Coeficientes de atenuação devem ser ≥ 0; ajustados.',
  en: 'Attenuation coefficients must be ≥ 0; adjusted.',
});

/**
 * Clamp the model's inputs to their domain (shininess >= 0, attenuation coefficients >= 0),
 * returning a message when something was out of range (null otherwise). Called every frame: it
 * allocates nothing (an index loop, not an iterator; the messages made once).
 * @param {import('../../shading/blinnPhong.js').Light[]} lights
 * @param {import('../../shading/blinnPhong.js').Material} m
 * @returns {import('../ui/i18n.js').Msg|null}
 */
export function clampModel(lights, m) {
  let msg = null;
  if (!(m.shininess >= 0) || !Number.isFinite(m.shininess)) {
    m.shininess = Number.isFinite(m.shininess) && m.shininess > 0 ? m.shininess : 0;
    msg = SHININESS_ADJUSTED;
  }
  for (let k = 0; k < lights.length; k++) {
    const a = lights[k].attenuation;
    for (let i = 0; i < 3; i++) {
      if (!(a[i] >= 0)) {
        a[i] = 0;
        msg = ATTENUATION_ADJUSTED;
      }
    }
  }
  return msg;
}

/**
 * Copy src's values into dst in place (arrays element by element), keeping dst's arrays: the
 * control panel holds references to them.
 * @param {any} dst @param {any} src
 */
export function assignInPlace(dst, src) {
  for (const [k, v] of Object.entries(src)) {
    if (Array.isArray(v) && Array.isArray(dst[k])) v.forEach((x, i) => (dst[k][i] = x));
    else dst[k] = v;
  }
}
