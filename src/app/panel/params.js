/**
 * Declared controls: a page describes its parameters once (key, type, range or options, labels
 * and option labels in both languages, URL name, whether a change rebuilds geometry, when it
 * applies) and everything else comes from that description: the values read from the URL
 * (clamped, with a message saying what was used), the panel, the labels in the current language,
 * the controls hidden where they do not apply, and the rebuild or redraw on a change.
 *
 * `readParams` is pure (tested in Node); `buildPanel` is the lil-gui side.
 */

/**
 * @typedef {import('../ui/i18n.js').Msg} Msg
 * @typedef {{ value: string|number, label: Msg }} Option
 * @typedef {Msg & { closed?: boolean }} Folder  a panel folder's title (closed: folded at first)
 * @typedef {{ key: string, label: Msg, url?: string|false, rebuild?: boolean,
 *   folder?: Folder|Folder[], object?: Record<string, any>,
 *   applies?: (values: Record<string, any>) => boolean, change?: (value: any) => void }} Common
 *   url: the URL parameter's name (the key by default; false: not read from the URL);
 *   rebuild: a change rebuilds geometry (else the frame is only redrawn);
 *   folder: the panel folder it goes in (a path for a folder inside a folder);
 *   object: where the value lives when it is not one of the page's values (a light's position,
 *   a material's colour: edited in place; never read from the URL);
 *   applies: shown only when it returns true;
 *   change: what else a change does (a preset copied into the page's state), before the redraw
 * @typedef {Common & { type: 'number', value: number, min: number, max: number, step?: number,
 *   integer?: boolean }} NumberParam
 * @typedef {Common & { type: 'choice', value: string|number, options: Option[] }} ChoiceParam
 * @typedef {Common & { type: 'boolean', value: boolean }} BooleanParam
 * @typedef {Common & { type: 'color', rgba: ArrayLike<number> }} ColorParam  the rgb of an rgba array, in place
 * @typedef {Common & { type: 'action', run: () => void }} ActionParam
 * @typedef {NumberParam|ChoiceParam|BooleanParam|ColorParam|ActionParam} Param
 */

/**
 * The parameters' values from the URL, each checked against its description: a number outside
 * its range is clamped to it, one that is not a number takes the default, a choice that is not
 * one of the options takes the default; each with a message in both languages.
 * @param {ReadonlyArray<Param>} specs
 * @param {URLSearchParams} query
 * @returns {{ values: Record<string, any>, messages: Msg[] }}
 */
export function readParams(specs, query) {
  /** @type {Record<string, any>} */
  const values = {};
  /** @type {Msg[]} */
  const messages = [];
  for (const s of specs) {
    if (s.type === 'action' || s.type === 'color' || s.object) continue;
    values[s.key] = s.value;
    if (s.url === false) continue;
    const name = s.url ?? s.key;
    const raw = query.get(name);
    if (raw === null) continue;
    const shown = raw.slice(0, 20);
    if (s.type === 'number') {
      const v = Number(raw);
      if (raw.trim() === '' || !Number.isFinite(v)) {
        messages.push(outside(name, shown, `[${s.min}, ${s.max}]`, s.value));
        continue;
      }
      const clamped = Math.min(s.max, Math.max(s.min, s.integer ? Math.round(v) : v));
      if (clamped !== v) messages.push(outside(name, shown, `[${s.min}, ${s.max}]`, clamped));
      values[s.key] = clamped;
    } else if (s.type === 'choice') {
      const o = s.options.find((x) => String(x.value) === raw);
      if (o) values[s.key] = o.value;
      else
        messages.push({
          pt: `Parâmetro ${name}=${shown} não é uma das opções (${s.options.map((o) => o.value).join(', ')}); usando ${s.value}.`,
          en: `Parameter ${name}=${shown} is not one of the options (${s.options.map((o) => o.value).join(', ')}); using ${s.value}.`,
        });
    } else if (s.type === 'boolean') {
      // Present with no value, 1 or true: on; 0 or false: off; anything else: the default.
      if (raw === '' || raw === '1' || raw === 'true') values[s.key] = true;
      else if (raw === '0' || raw === 'false') values[s.key] = false;
      else
        messages.push({
          pt: `Parâmetro ${name}=${shown} deve ser 0 ou 1; usando ${s.value ? 1 : 0}.`,
          en: `Parameter ${name}=${shown} must be 0 or 1; using ${s.value ? 1 : 0}.`,
        });
    }
  }
  return { values, messages };
}

/** @param {string} name @param {string} shown @param {string} range @param {number} used */
function outside(name, shown, range, used) {
  return {
    pt: `Parâmetro ${name}=${shown} fora do intervalo ${range}; usando ${used}.`,
    en: `Parameter ${name}=${shown} is outside ${range}; using ${used}.`,
  };
}

/**
 * The panel from the description: one controller per parameter (in folders where asked), labels
 * and option labels in the current language, hidden where `applies` says no; a change calls
 * `rebuild` (for `rebuild: true`) or `changed`, then shows or hides what now applies.
 * @param {import('../host/page.js').PageContext} ctx
 * @param {ReadonlyArray<Param>} specs
 * @param {Record<string, any>} values  readParams' values (controllers write into it)
 * @param {{ rebuild?: () => void, changed?: () => void }} [on]
 */
export function buildPanel(ctx, specs, values, on = {}) {
  const changed = on.changed ?? (() => ctx.invalidate());
  const rebuild = on.rebuild ?? changed;
  /** @type {Map<string, any>} folders by their path of English titles */
  const folders = new Map();
  /** The folder at `path` (made, titled and folded as asked, on first use). @param {Folder[]} path */
  const folderAt = (path) => {
    let parent = ctx.gui;
    let key = '';
    for (const f of path) {
      key += `/${f.en}`;
      if (!folders.has(key)) {
        const made = ctx.label(parent.addFolder(f.en), f);
        if (f.closed) made.close();
        folders.set(key, made);
      }
      parent = folders.get(key);
    }
    return parent;
  };
  /** @type {{ spec: Param, ctrl: any }[]} */
  const made = [];
  /** @type {Record<string, () => void>} */
  const actions = {};
  const refresh = () => {
    for (const { spec, ctrl } of made) ctrl.show(spec.applies ? spec.applies(values) : true);
    // Innermost first: a folder shows when something in it (a control, a folder) does.
    for (const f of [...folders.values()].reverse())
      f.show(
        f.controllers.some((/** @type {any} */ c) => !c._hidden) ||
          f.folders.some((/** @type {any} */ c) => !c._hidden),
      );
  };
  for (const spec of specs) {
    const parent = spec.folder
      ? folderAt(Array.isArray(spec.folder) ? spec.folder : [spec.folder])
      : ctx.gui;
    const holder = spec.object ?? values;
    /** @type {any} */
    let ctrl;
    if (spec.type === 'action') {
      actions[spec.key] = spec.run;
      ctrl = parent.add(actions, spec.key);
    } else if (spec.type === 'number') {
      ctrl = parent.add(
        holder,
        spec.key,
        spec.min,
        spec.max,
        spec.step ?? (spec.integer ? 1 : undefined),
      );
    } else if (spec.type === 'choice') {
      ctrl = parent.add(holder, spec.key, optionsIn(spec.options, 'en'));
      const opts = spec.options;
      ctx.onLang((lang) => ctrl.options(optionsIn(opts, lang)));
    } else if (spec.type === 'color') {
      // lil-gui edits a colour held in a property; the array itself is written in place.
      ctrl = parent.addColor({ [spec.key]: spec.rgba }, spec.key);
    } else {
      ctrl = parent.add(holder, spec.key);
    }
    ctx.label(ctrl, spec.label);
    if (spec.type !== 'action') {
      const after = spec.rebuild ? rebuild : changed;
      ctrl.onChange((/** @type {any} */ v) => {
        spec.change?.(v);
        after();
        refresh();
      });
    }
    made.push({ spec, ctrl });
  }
  refresh();
}

/**
 * lil-gui's options record (label -> value) in one language.
 * @param {ReadonlyArray<Option>} options @param {'pt'|'en'} lang
 */
export function optionsIn(options, lang) {
  /** @type {Record<string, string|number>} */
  const out = {};
  for (const o of options) out[o.label[lang]] = o.value;
  return out;
}
