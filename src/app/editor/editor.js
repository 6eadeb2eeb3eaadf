/**
 * "Edit shaders": the page's GLSL files in CodeMirror 6 (loaded only when opened; GLSL ES
 * highlighting and completion from glsl.js), recompiled as the student types (debounced); errors
 * inline at the line the student sees (gutter and message), while the last program that compiled
 * keeps rendering. Reset to the lecture's version, edits kept in the browser's storage,
 * download/upload of .glsl files, a share link, and the pipeline panel: the program's active
 * attributes, uniforms and varyings, with a control for each uniform the page does not drive
 * itself.
 */
import { EditorView, basicSetup } from 'codemirror';
import { Compartment, EditorState, Prec } from '@codemirror/state';
import { HighlightStyle, StreamLanguage, syntaxHighlighting } from '@codemirror/language';
import { completeAnyWord, completionStatus } from '@codemirror/autocomplete';
import { oneDarkHighlightStyle, oneDarkTheme } from '@codemirror/theme-one-dark';
import { onTheme, theme } from '../ui/theme.js';
import { glslEs } from './glsl.js';
import { setDiagnostics, lintGutter } from '@codemirror/lint';
import GUI from 'lil-gui';
import { el } from '../ui/dom.js';
import { bindText, onLang, t } from '../ui/i18n.js';
import {
  applyEdits,
  currentEdits,
  currentText,
  editableFiles,
  liveHandles,
  originalText,
  setUserUniform,
} from '../scene/programs.js';
import { encodeShareLink, storeEdit, stripBom, MAX_DECODED_BYTES } from './edits.js';
import { formatDiagnostic } from '../../gl/preprocess.js';
import { GL_TYPES } from '../../gl/program.js';

/**
 * The pause after a keystroke before the edit compiles: twice what the last compile of this
 * editor took (so that typing on through a costly shader spends at most a third of its time
 * compiling), within [DEBOUNCE_MIN_MS, DEBOUNCE_MAX_MS]; DEBOUNCE_FIRST_MS before any compile.
 * A small shader (a few ms to compile) recompiles as soon as the typing pauses; a big one waits.
 */
const DEBOUNCE_MIN_MS = 40;
const DEBOUNCE_MAX_MS = 600;
const DEBOUNCE_FIRST_MS = 150;
/** @param {number|null} lastCompileMs */
export const debounceFor = (lastCompileMs) =>
  lastCompileMs === null
    ? DEBOUNCE_FIRST_MS
    : Math.min(DEBOUNCE_MAX_MS, Math.max(DEBOUNCE_MIN_MS, 2 * lastCompileMs));

/**
 * The editor in the light theme: near-black on white, CodeMirror's default highlighting (its
 * colours all 4.5:1 or more on white), gutter numbers and the active line as the page's own.
 */
const lightEditor = EditorView.theme(
  {
    '&': { color: '#101215', backgroundColor: '#ffffff' },
    '.cm-content': { caretColor: '#000000' },
    '.cm-cursor, .cm-dropCursor': { borderLeftColor: '#000000' },
    '.cm-gutters': {
      backgroundColor: '#f0f2f5',
      color: '#41464e',
      borderRight: '1px solid #8a9099',
    },
    '.cm-activeLine': { backgroundColor: '#eef3fb' },
    '.cm-activeLineGutter': { backgroundColor: '#dde5f2', color: '#101215' },
    '&.cm-focused > .cm-scroller > .cm-selectionLayer .cm-selectionBackground, .cm-selectionBackground':
      { backgroundColor: '#c4d7f5' },
  },
  { dark: false },
);
/**
 * One Dark with its two colours under 4.5:1 on its background made lighter (axe's contrast
 * check with the editor open): the grey of comments and line numbers (#7d8799, 4.0:1) and the
 * coral of names (#e06c75, 4.4:1); the same hues.
 */
const BRIGHTER = /** @type {Record<string, string>} */ ({
  '#7d8799': '#9ba3b1',
  '#e06c75': '#ec8a91',
});
const darkEditor = [
  oneDarkTheme,
  // Above One Dark's own rule for the gutters (the same selector: the order decides).
  Prec.highest(EditorView.theme({ '.cm-gutters': { color: BRIGHTER['#7d8799'] } }, { dark: true })),
  syntaxHighlighting(
    HighlightStyle.define(
      oneDarkHighlightStyle.specs.map((spec) =>
        typeof spec.color === 'string' && BRIGHTER[spec.color]
          ? { ...spec, color: BRIGHTER[spec.color] }
          : spec,
      ),
    ),
  ),
];
/** The editor's theme for the page's: the site's dark (One Dark), or the light one. */
const editorTheme = () => (theme() === 'light' ? lightEditor : darkEditor);

const TYPE_NAMES = Object.fromEntries(
  Object.entries(GL_TYPES).map(([k, v]) => [v, k.toLowerCase()]),
);
const glslType = (/** @type {number} */ type) =>
  ({
    float: 'float',
    float_vec2: 'vec2',
    float_vec3: 'vec3',
    float_vec4: 'vec4',
    int: 'int',
    bool: 'bool',
    float_mat3: 'mat3',
    float_mat4: 'mat4',
    sampler_2d: 'sampler2D',
  })[TYPE_NAMES[type]] ??
  TYPE_NAMES[type] ??
  `0x${type.toString(16)}`;

/**
 * @param {{ gl: WebGL2RenderingContext, page: string, store: Storage|undefined,
 *   invalidate: () => void, parent: HTMLElement, shared: boolean,
 *   held?: Record<string, string>|null, applied?: () => void, lesson?: () => string|null }} opts
 *   held: the student's texts the page did not run (their first frame never finished): shown,
 *   not compiled until edited; applied: called after an edit compiled and replaced a program;
 *   lesson: the file to open first (the page's lesson), else the first entry shader
 */
export function createEditor({
  gl,
  page,
  store,
  invalidate,
  parent,
  shared,
  held,
  applied,
  lesson,
}) {
  // Everything the editor binds to the language goes with it (destroy).
  const life = new AbortController();
  const bind = (
    /** @type {HTMLElement} */ e,
    /** @type {import('../ui/i18n.js').Msg} */ m,
    /** @type {{ html?: boolean }} */ o = {},
  ) => bindText(e, m, { ...o, signal: life.signal });
  const whenLang = (/** @type {(l: import('../ui/i18n.js').Lang) => void} */ fn) =>
    onLang(fn, life.signal);
  // Beside the picture on a wide screen (a split the student can drag, or move with the arrow
  // keys), below a canvas that stays in view on a narrow one (style.css, .layout.editing).
  const splitter = el(
    'div',
    {
      class: 'splitter',
      role: 'separator',
      tabindex: '0',
      'aria-orientation': 'vertical',
      'aria-valuemin': '25',
      'aria-valuemax': '75',
      'aria-valuenow': '50',
      'data-testid': 'splitter',
    },
    parent,
  );
  whenLang(() =>
    splitter.setAttribute(
      'aria-label',
      t({ pt: 'Divisão entre a imagem e o código', en: 'Split between picture and code' }),
    ),
  );
  splitter.hidden = true;
  const root = el('section', { class: 'wide editor', 'data-testid': 'editor' }, parent);
  root.hidden = true;
  /** The picture's share of the width, in percent. @param {number} pct */
  const setSplit = (pct) => {
    const v = Math.min(75, Math.max(25, Math.round(pct)));
    parent.style.setProperty('--split', `${v}%`);
    splitter.setAttribute('aria-valuenow', String(v));
  };
  splitter.addEventListener('pointerdown', (e) => {
    splitter.setPointerCapture(e.pointerId);
    const move = (/** @type {PointerEvent} */ m) => {
      const r = parent.getBoundingClientRect();
      setSplit(((m.clientX - r.left) / r.width) * 100);
    };
    const up = () => {
      splitter.removeEventListener('pointermove', move);
      splitter.removeEventListener('pointerup', up);
    };
    splitter.addEventListener('pointermove', move);
    splitter.addEventListener('pointerup', up);
  });
  splitter.addEventListener('keydown', (e) => {
    const now = Number(splitter.getAttribute('aria-valuenow'));
    if (e.key === 'ArrowLeft') setSplit(now - 5);
    else if (e.key === 'ArrowRight') setSplit(now + 5);
    else return;
    e.preventDefault();
  });
  const bar = el('div', { class: 'editor-bar' }, root);
  const select = /** @type {HTMLSelectElement} */ (el('select', { 'data-testid': 'file' }, bar));
  whenLang(() =>
    select.setAttribute('aria-label', t({ pt: 'Arquivo do shader', en: 'Shader file' })),
  );
  const buttons = {
    reset: el('button', { type: 'button', 'data-testid': 'reset' }, bar),
    download: el('button', { type: 'button' }, bar),
    upload: el('button', { type: 'button' }, bar),
    share: el('button', { type: 'button', 'data-testid': 'share' }, bar),
  };
  bind(buttons.reset, { pt: 'Voltar à versão da aula', en: "Reset to the lecture's version" });
  bind(buttons.download, { pt: 'Baixar .glsl', en: 'Download .glsl' });
  bind(buttons.upload, { pt: 'Carregar .glsl', en: 'Upload .glsl' });
  bind(buttons.share, { pt: 'Link para compartilhar', en: 'Share link' });
  const fileInput = /** @type {HTMLInputElement} */ (
    el('input', { type: 'file', accept: '.glsl,.vert,.frag,.txt', hidden: '' }, bar)
  );
  const shareOut = /** @type {HTMLInputElement} */ (
    el('input', { type: 'text', readonly: '', class: 'share', 'data-testid': 'share-url' }, bar)
  );
  shareOut.hidden = true;
  const shareNote = el('span', { class: 'share-note warn', 'data-testid': 'share-note' }, bar);
  shareNote.hidden = true;
  bind(shareNote, {
    pt: 'Este link leva o texto como está no editor, que não compila: quem abrir verá os erros.',
    en: 'This link carries the text as it is in the editor, which does not compile: whoever opens it sees the errors.',
  });
  const body = el('div', { class: 'editor-body' }, root);
  const host = el('div', { class: 'code' }, body);
  const side = el('div', { class: 'pipeline', 'data-testid': 'pipeline' }, body);
  // The compile's messages, read out as they change: the live region is a box around the list
  // (a list given role=status is no longer a list, and its items then belong to none).
  const messages = el(
    'ul',
    { class: 'messages', 'data-testid': 'messages' },
    el('div', { role: 'status', 'aria-live': 'polite' }, root),
  );
  // What the frame watch and the loop probe say (page.js), kept above the compile messages.
  const notice = el('p', { class: 'notice', 'data-testid': 'gpu-notice', role: 'status' }, root);
  notice.hidden = true;
  if (held) {
    const note = el('li', { class: 'warn', 'data-testid': 'held' }, messages);
    bind(note, {
      pt: 'Seu texto não está rodando: o primeiro quadro com ele não terminou. Corrija-o (cada mudança compila de novo).',
      en: 'Your text is not running: the first frame with it never finished. Fix it (each change compiles again).',
    });
  }
  if (shared) {
    const note = el('li', { class: 'warn' }, messages);
    bind(note, {
      pt: 'Estes shaders vieram de um link compartilhado; suas edições salvas continuam guardadas até você editar.',
      en: 'These shaders came from a share link; your stored edits stay untouched until you edit.',
    });
  }

  /** @type {Map<string, EditorState>} one state per file: undo history survives switching */
  const states = new Map();
  let file = '';
  /** @type {ReturnType<typeof setTimeout>|null} */
  let timer = null;
  /** @type {{ ok: boolean, diagnostics: import('../../gl/preprocess.js').Diagnostic[] }|null} */
  let lastResult = null;
  /** Compiles so far (tests wait for the debounce's end with it). */
  let compiles = 0;
  /** What the last compile took, to the end of its program's link (ms; null: none yet). */
  /** @type {number|null} */
  let lastCompileMs = null;

  // The page's theme (One Dark, like the site's dark one, or the light one), switched with it.
  const themeSlot = new Compartment();
  let themed = themeSlot.of(editorTheme());
  const extensions = [
    basicSetup,
    themed,
    StreamLanguage.define(glslEs),
    // The student's own names (uniforms, varyings, functions) next to the built-in ones.
    EditorState.languageData.of(() => [{ autocomplete: completeAnyWord }]),
    lintGutter(),
    // A name for screen readers, in the page's language, and a tabindex that says what the
    // contenteditable already is (focusable: axe's check of the scroller around it reads it).
    EditorView.contentAttributes.of(() => ({
      'aria-label': t({ pt: 'Código do shader', en: 'Shader code' }),
      tabindex: '0',
    })),
    // Pasted or dropped text loses a leading byte-order mark (a file saved on Windows).
    EditorView.clipboardInputFilter.of(stripBom),
    EditorView.updateListener.of((u) => {
      if (!u.docChanged) return;
      if (timer) clearTimeout(timer);
      timer = setTimeout(flush, debounceFor(lastCompileMs));
    }),
  ];
  const stateFor = (/** @type {string} */ f) => {
    let s = states.get(f);
    if (!s)
      states.set(f, (s = EditorState.create({ doc: held?.[f] ?? currentText(f), extensions })));
    return s;
  };
  const view = new EditorView({ parent: host, state: EditorState.create({ doc: '' }) });
  // The code's name follows a language switch (the attributes are read at each update).
  onLang(() => {
    if (file) view.dispatch({});
  }, life.signal);
  onTheme(() => {
    const effects = themeSlot.reconfigure(editorTheme());
    // Files opened later start in it; those opened already take it (the one shown, in the view).
    extensions[extensions.indexOf(themed)] = themed = themeSlot.of(editorTheme());
    for (const [f, s] of states) if (f !== file) states.set(f, s.update({ effects }).state);
    if (file) view.dispatch({ effects });
  }, life.signal);

  function showFile(/** @type {string} */ f) {
    if (file) states.set(file, view.state);
    file = f;
    select.value = f;
    view.setState(stateFor(f));
    if (lastResult) showDiagnostics(lastResult.diagnostics);
    renderPipeline();
  }

  function fillFiles() {
    const files = editableFiles(gl);
    select.replaceChildren();
    for (const f of files) {
      const o = /** @type {HTMLOptionElement} */ (el('option', { value: f }, select));
      o.textContent = f.includes('.') ? `shaders/${f}` : `<${f}> (chunk)`;
    }
    const first = lesson?.();
    if (!files.includes(file)) showFile(first && files.includes(first) ? first : (files[0] ?? ''));
    else select.value = file;
  }

  /** Compile what is in the editor now (the debounce's end). */
  function flush() {
    if (timer) clearTimeout(timer);
    timer = null;
    if (!file) return null;
    const text = view.state.doc.toString();
    const t0 = performance.now();
    const r = applyEdits(gl, { [file]: text });
    lastCompileMs = performance.now() - t0;
    lastResult = r;
    compiles++;
    if (r.ok) {
      storeEdit(store, page, file, text === originalText(file) ? null : text);
      if (r.recompiled) applied?.();
      invalidate();
    }
    showDiagnostics(r.diagnostics, r.ok);
    renderPipeline();
    return r;
  }

  /** @param {import('../../gl/preprocess.js').Diagnostic[]} diagnostics @param {boolean} [ok] */
  function showDiagnostics(diagnostics, ok = lastResult?.ok ?? true) {
    const doc = view.state.doc;
    const inFile = diagnostics
      .filter((d) => d.file === file && d.line >= 1 && d.line <= doc.lines)
      .map((d) => {
        const line = doc.line(d.line);
        return {
          from: line.from,
          to: Math.max(line.from, line.to),
          severity: d.severity,
          message: d.message,
        };
      });
    view.dispatch(setDiagnostics(view.state, inFile));
    messages.replaceChildren();
    const head = el('li', { class: ok ? 'ok' : 'error', 'data-testid': 'compile-state' }, messages);
    bind(
      head,
      ok
        ? { pt: 'Compilou: o desenho usa este texto.', en: 'Compiled: the drawing uses this text.' }
        : {
            pt: 'Não compila: o desenho continua com a última versão que compilou.',
            en: 'Does not compile: the drawing keeps the last version that compiled.',
          },
    );
    for (const d of diagnostics) {
      const li = el(
        'li',
        { class: d.severity, 'data-file': d.file, 'data-line': String(d.line) },
        messages,
      );
      li.textContent = formatDiagnostic(d); // text, never HTML
    }
  }

  /** The lecture's attribute / varying / uniform pipeline of the programs built from this file. */
  function renderPipeline() {
    side.replaceChildren();
    const handles = liveHandles(gl).filter((h) => h.files.has(file));
    for (const h of handles) {
      const box = el('div', { class: 'program' }, side);
      const defs = Object.entries(h.defines).filter(([, v]) => v !== false);
      el('h4', {}, box).textContent =
        `${h.vertexFile} + ${h.fragmentFile}${defs.length ? ` (${defs.map(([k, v]) => (v === true ? k : `${k}=${v}`)).join(', ')})` : ''}`;
      const list = (/** @type {string} */ title, /** @type {string[]} */ items) => {
        const p = el('p', {}, box);
        el('b', {}, p).textContent = `${title}: `;
        p.append(items.join(', ') || '—');
      };
      list(
        'attribute',
        [...h.info.attributes.values()].map((a) => `${glslType(a.type)} ${a.name}`),
      );
      list('varying', h.info.varyings);
      list(
        'uniform',
        [...h.info.uniforms.values()].map(
          (u) =>
            `${glslType(u.type)} ${u.name}${u.size > 1 ? `[${u.size}]` : ''}${u.driven ? '' : ' *'}`,
        ),
      );
      const free = [...h.info.uniforms.values()].filter((u) => !u.driven && u.size === 1);
      if (!free.length) continue;
      const note = el('p', { class: 'hint' }, box);
      bind(note, {
        pt: '* não definido pela página: controle abaixo.',
        en: '* not set by the page: control below.',
      });
      const gui = new GUI({
        container: box,
        title: t({ pt: 'Uniformes livres', en: 'Free uniforms' }),
      });
      for (const u of free) {
        const type = glslType(u.type);
        const [lo, hi, step] = rangeFor(u.name, type);
        const start = defaultFor(type);
        const holder = {
          value:
            h.userValues.get(u.name) ??
            (typeof start === 'number' ? Math.min(hi, Math.max(lo, start)) : start),
        };
        const set = () => {
          setUserUniform(gl, h, u.name, holder.value);
          invalidate();
        };
        let c;
        if (type === 'vec2') {
          // Two sliders writing one vec2.
          const v = Array.isArray(holder.value) ? holder.value : [0, 0];
          const pair = { x: v[0], y: v[1] };
          const setPair = () => {
            holder.value = [pair.x, pair.y];
            set();
          };
          gui.add(pair, 'x', -10, 10, 0.01).name(`${u.name}.x`).onChange(setPair);
          gui.add(pair, 'y', -10, 10, 0.01).name(`${u.name}.y`).onChange(setPair);
          continue;
        }
        if (type === 'float') c = gui.add(holder, 'value', lo, hi, step);
        else if (type === 'int') c = gui.add(holder, 'value', lo, hi, 1);
        else if (type === 'bool') c = gui.add(holder, 'value');
        else if ((type === 'vec3' || type === 'vec4') && COLOUR_NAME.test(u.name)) {
          c = gui.addColor(holder, 'value');
        } else if (type === 'vec3' || type === 'vec4') {
          // Not a colour by its name: one slider a component.
          const n = type === 'vec3' ? 3 : 4;
          const v = Array.isArray(holder.value) ? holder.value.slice(0, n) : Array(n).fill(0);
          const parts = Object.fromEntries(
            ['x', 'y', 'z', 'w'].slice(0, n).map((k, i) => [k, v[i] ?? 0]),
          );
          for (const k of Object.keys(parts)) {
            gui
              .add(parts, k, lo, hi, step)
              .name(`${u.name}.${k}`)
              .onChange(() => {
                holder.value = Object.values(parts);
                set();
              });
          }
          continue;
        } else continue;
        c.name(u.name).onChange(set);
      }
    }
  }

  select.addEventListener('change', () => showFile(select.value));
  buttons.reset.addEventListener('click', () => {
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: originalText(file) } });
    flush();
  });
  buttons.download.addEventListener('click', () => {
    const blob = new Blob([view.state.doc.toString()], { type: 'text/plain' });
    const a = /** @type {HTMLAnchorElement} */ (
      el('a', { href: URL.createObjectURL(blob), download: `${file.replace(/\//g, '-')}.glsl` })
    );
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  });
  buttons.upload.addEventListener('click', () => fileInput.click());
  fileInput.addEventListener('change', async () => {
    const f = fileInput.files?.[0];
    fileInput.value = '';
    if (!f) return;
    if (f.size > MAX_DECODED_BYTES) {
      messages.replaceChildren();
      el('li', { class: 'error' }, messages).textContent = t({
        pt: `Arquivo grande demais (${f.size} bytes); nada foi alterado.`,
        en: `File too large (${f.size} bytes); nothing was changed.`,
      });
      return;
    }
    // Blob.text() drops one leading byte-order mark (UTF-8 decode); any left, too.
    const text = stripBom(await f.text());
    view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    flush();
  });
  buttons.share.addEventListener('click', () => {
    // What is in the editor now, compiled or not (a student asking for help shares the broken
    // text), over the page's other edits; the line under the link says when it does not compile.
    // The last compile's result, or a compile of what was typed since (the debounce's end).
    const r = timer ? flush() : lastResult;
    const edits = { ...currentEdits() };
    const texts = new Map([...states].map(([f, st]) => [f, st.doc.toString()]));
    if (file) texts.set(file, view.state.doc.toString());
    for (const [f, text] of texts) {
      if (text === originalText(f)) delete edits[f];
      else edits[f] = text;
    }
    const url = `${location.origin}${location.pathname}${location.search}#${encodeShareLink(edits)}`;
    shareNote.hidden = r ? r.ok : true; // nothing compiled yet: the text is what runs
    shareOut.hidden = false;
    shareOut.value = url;
    shareOut.select();
    navigator.clipboard?.writeText(url).catch(() => {});
  });

  // The pipeline panel's words (the free uniforms' title) and number boxes follow the language
  // (a switch draws it again; the student's values are kept in each program's handle).
  whenLang(() => {
    if (!root.hidden) renderPipeline();
  });
  return {
    open() {
      root.hidden = false;
      splitter.hidden = false;
      parent.classList.add('editing');
      fillFiles();
      root.scrollIntoView({ block: 'nearest' });
    },
    /** Show (or, with null, clear) what the page found about the running shaders. */
    notice(/** @type {import('../ui/i18n.js').Msg|string|null} */ m, level = 'info') {
      notice.hidden = !m;
      notice.className = `notice ${level}`;
      notice.textContent = m ? t(m) : '';
    },
    /** Gone with its page (full screen moved to another page in place). */
    destroy() {
      life.abort();
      view.destroy();
      root.remove();
      splitter.remove();
      parent.classList.remove('editing');
      parent.style.removeProperty('--split');
    },
    /** After the page was mounted again (context restored): files and pipeline afresh. */
    refresh() {
      if (root.hidden) return;
      fillFiles();
      renderPipeline();
    },
    /** Replace the text of `f` as if typed (tests, upload). */
    setText(/** @type {string} */ f, /** @type {string} */ text) {
      if (f !== file) showFile(f);
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    flush,
    get file() {
      return file;
    },
    get text() {
      return view.state.doc.toString();
    },
    /** Whether the whole text is selected (tests check a select-all before they paste). */
    get allSelected() {
      const sel = view.state.selection.main;
      return sel.from === 0 && sel.to === view.state.doc.length;
    },
    /** Whether a completion list is shown ('active'), being computed ('pending') or not (null). */
    get completion() {
      return completionStatus(view.state);
    },
    get compiles() {
      return compiles;
    },
    /** What the last compile took (ms; null: none yet), and the pause the next edit waits. */
    get compileMs() {
      return lastCompileMs;
    },
    get debounceMs() {
      return debounceFor(lastCompileMs);
    },
    get lastResult() {
      return lastResult;
    },
    showFile,
  };
}

/** A vec3/vec4 uniform whose name says it is a colour gets a colour picker. */
const COLOUR_NAME = /colou?r|ambient|diffuse|specular|emissi|albedo|tint|light/i;

/**
 * Slider range for a free uniform, from its name: times in seconds, exponents, resolutions in
 * pixels, else -10..10.
 * @param {string} name @param {string} type @returns {[number, number, number]}
 */
function rangeFor(name, type) {
  if (/time/i.test(name)) return [0, 60, 0.01];
  if (/shin|exponent|power/i.test(name)) return [1, 512, 1];
  if (/resolution|size/i.test(name)) return [0, 4096, 1];
  if (/count|steps|iterations/i.test(name) || type === 'int') return [0, 64, 1];
  return [-10, 10, 0.01];
}

function defaultFor(/** @type {string} */ type) {
  if (type === 'bool') return false;
  if (type === 'vec2') return [0, 0];
  if (type === 'vec3' || type === 'vec4') return [1, 1, 1, 1];
  return 0;
}
