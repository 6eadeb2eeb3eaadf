/**
 * Slides "Processo de tonalização" and "Vetor normal". Per-vertex shading done two ways: the
 * application computes each vertex's colour and sends it as an attribute (left), or sends the
 * light's parameters and the vertex shader computes it (middle); the two agree. On the right, the
 * middle view's varying rounded into bands, so its interpolation across each triangle shows: the
 * page opens with one normal per vertex (n = p), whose corner colours differ, so that the bands
 * have something to show. With one normal per triangle, the table measures how far apart a
 * triangle's three corner colours are: identical only for a distant light and a distant viewer
 * (or no specular term).
 */
import { STUDIO, copyPreset } from '../shading/presets.js';
import { sphereLightParams } from '../app/panel/controls.js';
import { createViews } from '../app/scene/viewports.js';
import { createSphere } from '../geometry/sphere.js';
import { flatShaded } from '../geometry/normals.js';
import {
  createFrameUniforms,
  updateLight,
  updateMatrices,
  oneLightValues,
} from '../shading/frame.js';
import { createLightTerms, lightProducts } from '../shading/blinnPhong.js';
import { vertexColors, triangleSpread } from '../shading/vertexColors.js';
import { el, tableHead } from '../app/ui/dom.js';
import { mat4, vec4 } from 'gl-matrix';
// The page's text: Markdown a language, beside this file (shading-process/text.pt.md, text.en.md).
import TEXT from './shading-process/text.md';

/** @type {import('../app/host/page.js').PageModule} */
export default {
  // The colours of the left view are computed for one fixed view: no camera to turn.
  camera: false,
  mount(ctx) {
    const { scene } = ctx;
    const preset = copyPreset(STUDIO);
    // A distant light and viewer by default: with one normal per triangle, the slide's
    // "identical" case; with one per vertex (the default), colours that change inside each
    // triangle, which the banded view shows interpolated.
    preset.light.position[3] = 0;
    const params = {
      ...preset,
      segments: 12,
      normals: 'vertex',
      viewer: 'distant',
      specular: true,
      bands: 10,
    };
    let dirty = true;
    const changed = () => {
      dirty = true;
      ctx.invalidate();
    };
    const light = sphereLightParams(params, { segments: 12, maxSegments: 48 });
    ctx.declare(
      [
        {
          key: 'normals',
          type: 'choice',
          value: 'vertex',
          // Short, so that a phone's narrow list shows the whole choice.
          options: [
            { value: 'triangle', label: { pt: 'por triângulo', en: 'per triangle' } },
            // (n = p, the sphere's own normal: the text says it.)
            { value: 'vertex', label: { pt: 'por vértice', en: 'per vertex' } },
          ],
          label: { pt: 'normais', en: 'normals' },
        },
        {
          key: 'viewer',
          type: 'choice',
          value: 'distant',
          options: [
            { value: 'distant', label: { pt: 'distante', en: 'distant' } },
            { value: 'local', label: { pt: 'local', en: 'local' } },
          ],
          label: { pt: 'observador', en: 'viewer' },
        },
        {
          key: 'specular',
          type: 'boolean',
          value: true,
          label: { pt: 'termo especular', en: 'specular term' },
        },
        {
          key: 'bands',
          type: 'number',
          value: 10,
          min: 2,
          max: 64,
          integer: true,
          label: { pt: 'faixas (à direita)', en: 'bands (right)' },
        },
        ...light.params,
      ],
      { changed },
      params,
    );

    const views = createViews(ctx, 3, 1, [
      { pt: 'cor como atributo (CPU)', en: 'colour as attribute (CPU)' },
      { pt: 'luz no vertex shader', en: 'light in the vertex shader' },
      { pt: 'o varying em faixas', en: 'the varying in bands' },
    ]);
    const attributeProgram = scene.programFiles('process/attribute.vert', 'process/color.frag');
    const lightProgram = scene.programFiles('process/light.vert', 'process/color.frag');

    const u = createFrameUniforms(1);
    // One fixed view, a little farther than the orbit's default so that three tall views hold
    // the whole sphere.
    mat4.lookAt(u.view, [2.3, 1.7, 4.1], [0, 0, 0], [0, 1, 0]);
    const values = { ...oneLightValues(u), localViewer: 0, bands: 0 };
    /** @type {import('../gl/buffers.js').Mesh & { indices: Uint16Array|Uint32Array, normals: Float32Array }} */
    let mesh = createSphere();
    /** @type {import('../gl/buffers.js').Mesh} */
    let colored = { positions: new Float32Array(0) };
    /** The divisions and normals the mesh was built for (compared, not keyed: no string a frame). */
    let builtSegments = NaN;
    let builtNormals = '';
    /** @type {import('../app/scene/scene.js').Item} */
    const item = {
      mesh,
      program: lightProgram,
      uniforms: values,
      viewport: [0, 0, 1, 1],
      label: 'sphere',
    };

    const table = el('table', { 'data-testid': 'spread' });
    ctx.bindLecture(ctx.text, TEXT, { spread: table });
    const terms = createLightTerms();

    /** The spread table: every light × viewer combination, with and without specular. */
    const updateTable = () => {
      const flat = params.normals === 'triangle' ? mesh : flatShaded(mesh);
      tableHead(ctx, table, [
        { pt: 'luz', en: 'light' },
        { pt: 'observador', en: 'viewer' },
        { pt: 'com especular', en: 'with specular' },
        { pt: 'sem especular', en: 'without specular' },
      ]);
      for (const w of [1, 0]) {
        for (const local of [true, false]) {
          const tr = el('tr', {}, table);
          ctx.bindText(
            el('td', {}, tr),
            w
              ? { pt: 'pontual (w = 1)', en: 'point (w = 1)' }
              : { pt: 'direcional (w = 0)', en: 'directional (w = 0)' },
          );
          ctx.bindText(
            el('td', {}, tr),
            local ? { pt: 'local', en: 'local' } : { pt: 'distante', en: 'distant' },
          );
          for (const spec of [true, false]) {
            const [x, y, z] = params.light.position;
            lightProducts(terms, { ...params.light, position: [x, y, z, w] }, params.material);
            vec4.transformMat4(/** @type {any} */ (terms.position), [x, y, z, w], u.view);
            if (!spec) terms.specularProduct.fill(0);
            const c = vertexColors(
              flat.positions,
              /** @type {Float32Array} */ (flat.normals),
              u.modelViewMatrix,
              u.normalMatrix,
              terms,
              params.material.shininess,
              { localViewer: local },
            );
            const s = triangleSpread(c, /** @type {ArrayLike<number>} */ (flat.indices));
            const td = el(
              'td',
              { 'data-w': String(w), 'data-local': String(local), 'data-specular': String(spec) },
              tr,
            );
            td.dataset.max = String(s.max);
            const txt = s.max === 0 ? null : `${s.max.toFixed(2)} (${s.mean.toFixed(2)})`;
            ctx.bindText(
              td,
              txt
                ? { pt: txt.replace(/\./g, ','), en: txt }
                : { pt: '0: idênticas', en: '0: identical' },
            );
          }
        }
      }
    };

    return {
      params,
      draw() {
        const s = Math.round(params.segments);
        if (s !== builtSegments || params.normals !== builtNormals) {
          builtSegments = s;
          builtNormals = params.normals;
          const sphere = createSphere({ segments: s, rings: Math.max(2, s >> 1) });
          mesh = params.normals === 'triangle' ? flatShaded(sphere) : sphere;
          dirty = true;
        }
        light.sync();
        scene.clear();
        const rects = views.layout();
        updateLight(u, 0, params.light, params.material);
        if (!params.specular) u.terms[0].specularProduct.fill(0);
        values.shininess = params.material.shininess;
        values.localViewer = params.viewer === 'local' ? 1 : 0;
        updateMatrices(u, rects[0][2] / rects[0][3]);
        if (dirty) {
          // The application's per-vertex shading: one colour a vertex, as an attribute.
          dirty = false;
          colored = {
            positions: mesh.positions,
            colors: vertexColors(
              mesh.positions,
              mesh.normals,
              u.modelViewMatrix,
              u.normalMatrix,
              u.terms[0],
              params.material.shininess,
              { localViewer: params.viewer === 'local' },
            ),
            indices: mesh.indices,
          };
          updateTable();
        }
        for (let i = 0; i < 3; i++) {
          updateMatrices(u, rects[i][2] / rects[i][3]);
          item.mesh = i === 0 ? colored : mesh;
          item.program = i === 0 ? attributeProgram : lightProgram;
          values.bands = i === 2 ? Math.round(params.bands) : 0;
          item.viewport = rects[i];
          scene.draw(item);
        }
        views.place();
      },
    };
  },
};
