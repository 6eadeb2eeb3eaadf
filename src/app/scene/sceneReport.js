/**
 * "What this scene built": a folded section under the controls that lists, from the scene itself,
 * the programs with their defines, each mesh's attributes, vertices, triangles and bytes, the
 * targets and textures with their bytes, and the last frame's draw calls and state changes. It
 * is filled when opened and kept current while open (only when what it says changes).
 */
import { el } from '../ui/dom.js';

/**
 * @typedef {ReturnType<import('./scene.js').Scene['report']>} Report
 * @typedef {import('../ui/i18n.js').Msg} Msg
 */

/**
 * The names the scene's items and targets go by (scene.js labels), in both languages; a name not
 * here is shown as it is.
 * @type {Readonly<Record<string, Msg>>}
 */
const NAMES = Object.freeze({
  mesh: { pt: 'malha', en: 'mesh' },
  lines: { pt: 'segmentos', en: 'lines' },
  teapot: { pt: 'bule', en: 'teapot' },
  'teapot (face normals)': { pt: 'bule (normais das faces)', en: 'teapot (face normals)' },
  'light markers': { pt: 'marcadores das luzes', en: 'light markers' },
  sphere: { pt: 'esfera', en: 'sphere' },
  'full-screen quad': { pt: 'quadrado da tela inteira', en: 'full-screen quad' },
  flat: { pt: 'plana', en: 'flat' },
  averaged: { pt: 'média', en: 'averaged' },
  tessellated: { pt: 'tesselada', en: 'tessellated' },
  gouraud: { pt: 'Gouraud', en: 'Gouraud' },
  phong: { pt: 'Phong', en: 'Phong' },
  measure: { pt: 'medição', en: 'measurement' },
  unclamped: { pt: 'sem corte (float)', en: 'unclamped (float)' },
  'uv checker (or your image)': {
    pt: 'xadrez uv (ou a sua imagem)',
    en: 'uv checker (or your image)',
  },
  target: { pt: 'alvo', en: 'target' },
  texture: { pt: 'textura', en: 'texture' },
});
/** @param {string} name @param {(m: Msg) => string} t */
const named = (name, t) => (NAMES[name] ? t(NAMES[name]) : name);
/** @param {number} n @param {string} one @param {string} many */
const count = (n, one, many) => `${n} ${n === 1 ? one : many}`;

const KIB = 1024;
/** @param {number} n */
const formatBytes = (n) =>
  n >= KIB * KIB
    ? `${(n / KIB / KIB).toFixed(1)} MiB`
    : n >= KIB
      ? `${(n / KIB).toFixed(1)} KiB`
      : `${n} B`;

/** @param {Record<string, any>|null} d */
const definesText = (d) => {
  if (!d) return '—';
  const on = Object.keys(d)
    .filter((k) => d[k] !== false)
    .sort()
    .map((k) => (d[k] === true ? k : `${k}=${d[k]}`));
  return on.length ? on.join(' ') : '—';
};

/**
 * The report as lines of text in one language (pure).
 * @param {Report} r @param {(m: Msg) => string} t
 */
function reportLines(r, t) {
  const lines = [];
  lines.push(t({ pt: `Programas (${r.programs.length})`, en: `Programs (${r.programs.length})` }));
  for (const p of r.programs) {
    const k = parseProgramKey(p.key);
    lines.push(`  ${k.vertex} + ${k.fragment}`);
    lines.push(`    defines: ${definesText(p.defines ?? k.defines)}`);
    lines.push(
      `    ${t({ pt: 'atributos', en: 'attributes' })}: ${p.attributes.join(', ') || '—'}`,
    );
  }
  lines.push(t({ pt: `Malhas (${r.meshes.length})`, en: `Meshes (${r.meshes.length})` }));
  for (const m of r.meshes) {
    const prims = m.lines
      ? t({ pt: `${m.primitives} segmentos`, en: `${m.primitives} segments` })
      : t({ pt: `${m.primitives} triângulos`, en: `${m.primitives} triangles` });
    lines.push(
      `  ${named(m.label, t)}: ${t({ pt: `${m.vertices} vértices`, en: `${m.vertices} vertices` })}, ${prims}, ${formatBytes(m.bytes)}`,
    );
    lines.push(`    ${t({ pt: 'atributos', en: 'attributes' })}: ${m.attributes.join(', ')}`);
  }
  if (r.resources.length) {
    lines.push(t({ pt: 'Alvos e texturas', en: 'Targets and textures' }));
    for (const x of r.resources)
      lines.push(`  ${named(x.label, t)} (${named(x.kind, t)}): ${formatBytes(x.bytes)}`);
  }
  const f = r.frame;
  lines.push(
    t({
      pt: `Último quadro: ${count(f.draws, 'chamada de desenho', 'chamadas de desenho')}, ${count(f.stateChanges, 'mudança de estado', 'mudanças de estado')}, ${count(f.clears, 'limpeza', 'limpezas')}`,
      en: `Last frame: ${count(f.draws, 'draw call', 'draw calls')}, ${count(f.stateChanges, 'state change', 'state changes')}, ${count(f.clears, 'clear', 'clears')}`,
    }),
  );
  return lines;
}

/**
 * A linked program's key ("vertex.vert|#define A;#define B 2||fragment.frag|#define A", see
 * program.js and preprocess.js): its two files and the defines they were built with.
 * @param {string} key
 */
function parseProgramKey(key) {
  const m = /^(.*?)\|(.*?)\|\|([^|].*?)\|(.*)$/.exec(key);
  /** @type {Record<string, any>} */
  const defines = {};
  if (!m) return { vertex: key, fragment: '', defines };
  for (const line of `${m[2]};${m[4]}`.split(';')) {
    const d = /^#define (\w+)(?: (.*))?$/.exec(line);
    if (d) defines[d[1]] = d[2] ?? true;
  }
  return { vertex: m[1], fragment: m[3], defines };
}

/**
 * @param {HTMLElement} parent
 * @param {() => Report|null} read  the mounted scene's report
 * @param {{ t: (m: Msg) => string, bindText: (e: HTMLElement, m: Msg) => void, onLang: (f: () => void) => () => void }} i18n
 */
export function createSceneReport(parent, read, i18n) {
  const box = /** @type {HTMLDetailsElement} */ (
    el('details', { class: 'scene-report', 'data-testid': 'scene-report' }, parent)
  );
  i18n.bindText(el('summary', {}, box), {
    pt: 'O que esta cena construiu',
    en: 'What this scene built',
  });
  const pre = el('pre', { class: 'listing' }, box);
  let shown = '';
  const update = () => {
    if (!box.open) return;
    const r = read();
    const text = r ? reportLines(r, i18n.t).join('\n') : '';
    if (text === shown) return;
    shown = text;
    pre.textContent = text;
  };
  box.addEventListener('toggle', update);
  i18n.onLang(() => {
    shown = '';
    update();
  });
  return { update, element: box };
}
