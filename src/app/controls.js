/**
 * Control-panel builders shared by the pages: an RGBA term (colour + alpha), a light, a material.
 * Values live in the page's params (plain arrays); the panel edits them in place.
 */

/**
 * @param {import('./page.js').PageContext} ctx
 * @param {any} folder lil-gui folder
 * @param {import('../shading/blinnPhong.js').RGBA} rgba
 * @param {import('./i18n.js').Msg} name
 * @param {() => void} changed
 */
export function addRgba(ctx, folder, rgba, name, changed) {
  // lil-gui edits a colour held in a property; the array itself is written in place.
  ctx.label(folder.addColor({ rgba }, 'rgba').onChange(changed), name);
  ctx.label(folder.add(rgba, '3', 0, 1, 0.01).onChange(changed), {
    pt: `${name.pt} α`,
    en: `${name.en} α`,
  });
}

/**
 * @param {import('./page.js').PageContext} ctx
 * @param {any} gui
 * @param {import('../shading/blinnPhong.js').Light} light
 * @param {import('./i18n.js').Msg} title
 * @param {() => void} changed
 */
export function addLightControls(ctx, gui, light, title, changed) {
  const f = ctx.label(gui.addFolder(''), title);
  if ('enabled' in light)
    ctx.label(f.add(light, 'enabled').onChange(changed), { pt: 'ligada', en: 'on' });
  const pos = light.position;
  for (const [i, axis] of ['x', 'y', 'z'].entries()) {
    ctx.label(f.add(pos, String(i), -10, 10, 0.05).onChange(changed), { pt: axis, en: axis });
  }
  const w = { directional: pos[3] === 0 };
  ctx.label(
    f.add(w, 'directional').onChange((/** @type {boolean} */ v) => {
      pos[3] = v ? 0 : 1;
      changed();
    }),
    { pt: 'direcional (w = 0)', en: 'directional (w = 0)' },
  );
  addRgba(ctx, f, light.ambient, { pt: 'ambiente', en: 'ambient' }, changed);
  addRgba(ctx, f, light.diffuse, { pt: 'difusa', en: 'diffuse' }, changed);
  addRgba(ctx, f, light.specular, { pt: 'especular', en: 'specular' }, changed);
  const att = ctx.label(f.addFolder(''), {
    pt: 'atenuação 1/(a + b d + c d²)',
    en: 'attenuation 1/(a + b d + c d²)',
  });
  for (const [i, k] of ['a', 'b', 'c'].entries()) {
    ctx.label(att.add(light.attenuation, String(i), 0, 2, 0.01).onChange(changed), {
      pt: k,
      en: k,
    });
  }
  return {
    folder: f,
    /** Keep the checkbox in step when params change from outside. */
    sync() {
      w.directional = pos[3] === 0;
    },
  };
}

/**
 * @param {import('./page.js').PageContext} ctx
 * @param {any} gui
 * @param {import('../shading/blinnPhong.js').Material} m
 * @param {() => void} changed
 */
export function addMaterialControls(ctx, gui, m, changed) {
  const f = ctx.label(gui.addFolder(''), { pt: 'Material', en: 'Material' });
  addRgba(ctx, f, m.ambient, { pt: 'ambiente', en: 'ambient' }, changed);
  addRgba(ctx, f, m.diffuse, { pt: 'difuso', en: 'diffuse' }, changed);
  addRgba(ctx, f, m.specular, { pt: 'especular', en: 'specular' }, changed);
  ctx.label(f.add(m, 'shininess', 0, 2000, 1).onChange(changed), {
    pt: 'brilho (β)',
    en: 'shininess (β)',
  });
  return f;
}

/**
 * Clamp the model's inputs to their domain (shininess >= 0, attenuation coefficients >= 0),
 * returning a message when something was out of range (null otherwise).
 * @param {import('../shading/blinnPhong.js').Light[]} lights
 * @param {import('../shading/blinnPhong.js').Material} m
 * @returns {import('./i18n.js').Msg|null}
 */
export function clampModel(lights, m) {
  let msg = null;
  if (!(m.shininess >= 0) || !Number.isFinite(m.shininess)) {
    m.shininess = Number.isFinite(m.shininess) && m.shininess > 0 ? m.shininess : 0;
    msg = {
      pt: 'O brilho deve ser ≥ 0 e finito; ajustado.',
      en: 'Shininess must be finite and ≥ 0; adjusted.',
    };
  }
  for (const l of lights) {
    for (let i = 0; i < 3; i++) {
      if (!(l.attenuation[i] >= 0)) {
        l.attenuation[i] = 0;
        msg = {
          pt: 'Coeficientes de atenuação devem ser ≥ 0; ajustados.',
          en: 'Attenuation coefficients must be ≥ 0; adjusted.',
        };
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
