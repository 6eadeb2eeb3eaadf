/**
 * Indexed meshes (slides "Triângulos", "Indexação de triângulos"): a small model as a triangle
 * list and as verts + tInd, the two arrays shown as on the slide, and the bytes each layout takes
 * for a large one.
 */
import { weld, weldIndexed, layoutBytes } from '../geometry/mesh.js';
import { flatShaded } from '../geometry/normals.js';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid } from '../geometry/surfaces.js';
import { createMeshScene } from '../app/scene/meshScene.js';
import { createViews } from '../app/scene/viewports.js';
import { el } from '../app/ui/dom.js';
// The page's text: Markdown a language, beside this file (meshes/text.pt.md, text.en.md).
import TEXT from './meshes/text.md';

/** An octahedron as a triangle list (counter-clockwise seen from outside): 8 triangles. */
function octahedronSoup() {
  const X = [1, 0, 0];
  const Y = [0, 1, 0];
  const Z = [0, 0, 1];
  const x = [-1, 0, 0];
  const y = [0, -1, 0];
  const z = [0, 0, -1];
  return [
    [X, Y, Z],
    [Y, x, Z],
    [x, y, Z],
    [y, X, Z],
    [Y, X, z],
    [x, Y, z],
    [y, x, z],
    [X, y, z],
  ];
}

const fmt = (/** @type {number} */ n) => n.toLocaleString('en-US');
const fmtPt = (/** @type {number} */ n) => n.toLocaleString('pt-BR');

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const scene = createMeshScene(ctx);
    const soup = octahedronSoup();
    const mesh = weld(soup);
    // Drawn flat: back to a triangle list, so each corner carries its own face's normal.
    const flat = flatShaded(mesh);
    const { values: params } = ctx.declare(
      [
        {
          key: 'divisions',
          type: 'choice',
          value: 256,
          url: false,
          options: [16, 64, 256, 512].map((n) => ({ value: n, label: { pt: `${n}`, en: `${n}` } })),
          label: { pt: 'esfera grande: divisões', en: 'large sphere: divisions' },
          change: () => updateBytes(),
        },
      ],
      { changed: () => ctx.invalidate() },
    );
    // The octahedron of the tables, and the large sphere whose bytes are counted, drawn flat so
    // that its triangles show (the divisions change what is drawn, not only the text).
    const views = createViews(ctx, 2, 1, [
      { pt: 'octaedro (as tabelas)', en: 'octahedron (the tables)' },
      { pt: 'esfera grande (faces planas)', en: 'large sphere (flat faces)' },
    ]);
    /** @type {import('../gl/buffers.js').Mesh} */
    let bigFlat = flat;

    const text = ctx.text;
    const tables = el('div', { class: 'listings' }, text);
    const vbox = el('div', {}, tables);
    el('h3', {}, vbox).textContent = `verts[${mesh.positions.length / 3}][3]`;
    const vpre = el('pre', { class: 'listing', 'data-testid': 'verts', tabindex: '0' }, vbox);
    vpre.textContent = Array.from(
      { length: mesh.positions.length / 3 },
      (_, i) =>
        `verts[${i}]  ${[...mesh.positions.subarray(i * 3, i * 3 + 3)].map((v) => v.toFixed(0).padStart(2)).join(', ')}`,
    ).join('\n');
    const tbox = el('div', {}, tables);
    el('h3', {}, tbox).textContent = `tInd[${mesh.indices.length / 3}][3]`;
    const tpre = el('pre', { class: 'listing', 'data-testid': 'tInd', tabindex: '0' }, tbox);
    tpre.textContent = Array.from(
      { length: mesh.indices.length / 3 },
      (_, i) => `tInd[${i}]  ${[...mesh.indices.subarray(i * 3, i * 3 + 3)].join(', ')}`,
    ).join('\n');

    const bytes = el('p', { 'data-testid': 'bytes' }, text);
    const updateBytes = () => {
      const n = Number(params.divisions);
      const big = tessellate(ellipsoid(), { nu: n, nv: n / 2, normals: false });
      // Weld the grid's seam and pole copies, as a real indexed mesh would.
      const welded = weldIndexed(big.positions, big.indices, 1e-6);
      const nt = welded.indices.length / 3;
      bigFlat = flatShaded(welded);
      const b = layoutBytes(nt, welded.positions.length / 3);
      ctx.bindText(bytes, {
        pt: `Esfera ${n}×${n / 2}: ${fmtPt(nt)} triângulos, ${fmtPt(welded.positions.length / 3)} vértices. Lista de triângulos: ${fmtPt(b.triangleList)} bytes; indexada: ${fmtPt(b.indexed)} bytes (índices de ${b.indexBytes * 8} bits), ${(b.triangleList / b.indexed).toFixed(2).replace('.', ',')}× menor.`,
        en: `Sphere ${n}×${n / 2}: ${fmt(nt)} triangles, ${fmt(welded.positions.length / 3)} vertices. Triangle list: ${fmt(b.triangleList)} bytes; indexed: ${fmt(b.indexed)} bytes (${b.indexBytes * 8}-bit indices), ${(b.triangleList / b.indexed).toFixed(2)}× smaller.`,
      });
    };
    updateBytes();
    ctx.bindLecture(text, TEXT, { tables: tables, bytes: bytes });
    // The draw options, made once (drawing allocates nothing).
    const OCTAHEDRON = Object.freeze({ label: 'octahedron' });
    const LARGE_SPHERE = Object.freeze({ label: 'large sphere' });
    return {
      params,
      draw() {
        scene.begin();
        const rects = views.layout();
        scene.draw(flat, rects[0], OCTAHEDRON);
        scene.draw(bigFlat, rects[1], LARGE_SPHERE);
        views.place();
      },
    };
  },
};
