/**
 * Blinn-Phong on a sphere, per vertex (Gouraud) on the left and per fragment (Phong) on the right,
 * same camera. The sphere's normals are analytic (n = p). Slides "Modelo Blinn-Phong",
 * "Atenuação por distância", "Especificando fontes de luz / materiais", "Tonalização suave".
 */
import { LECTURE, STUDIO, copyPreset } from '../shading/presets.js';
import { sphereLightParams, assignInPlace } from '../app/panel/controls.js';
import { createSphereScene } from '../app/scene/sphereScene.js';
// The page's text: Markdown a language, beside this file (blinn-phong/text.pt.md, text.en.md).
import TEXT from './blinn-phong/text.md';

const PRESETS = { lecture: LECTURE, studio: STUDIO };

/** @type {import('../app/host/page.js').PageModule} */
export default {
  mount(ctx) {
    const changed = () => ctx.invalidate();
    const { values: chosen } = ctx.declare([
      {
        key: 'preset',
        type: 'choice',
        // Open where per vertex and per fragment differ; the slide's values are one click away.
        value: 'studio',
        options: [
          { value: 'lecture', label: { pt: 'da aula', en: 'lecture' } },
          { value: 'studio', label: { pt: 'estúdio', en: 'studio' } },
        ],
        label: { pt: 'predefinição', en: 'preset' },
        change: (/** @type {'lecture'|'studio'} */ name) => {
          const p = copyPreset(PRESETS[name]);
          assignInPlace(params.light, p.light);
          assignInPlace(params.material, p.material);
          light.sync();
          ctx.gui.controllersRecursive().forEach((/** @type {any} */ c) => c.updateDisplay());
        },
      },
    ]);
    const presetName = /** @type {'lecture'|'studio'} */ (chosen.preset);
    const params = Object.assign(chosen, copyPreset(PRESETS[presetName]));
    const gouraud = ctx.scene.program({ shading: 'oneGouraud' });
    const phong = ctx.scene.program({ shading: 'onePhong' });
    /** The per-fragment view with a phone's fp16 mediump emulated (compiled when first chosen). */
    let phongHalf = /** @type {typeof phong|null} */ (null);
    const programs = [gouraud, phong];

    const light = sphereLightParams(params, { segments: 32, maxSegments: 128 });
    ctx.declare(
      [
        ...light.params,
        {
          key: 'clipped',
          type: 'boolean',
          value: false,
          label: { pt: 'mostrar canais saturados', en: 'show clipped channels' },
        },
        {
          key: 'mediump',
          type: 'boolean',
          value: false,
          label: { pt: 'mediump em fp16, como num celular', en: 'mediump in fp16, as on a phone' },
        },
      ],
      { changed },
      params,
    );

    const text = ctx.text;
    text.className = 'text';
    ctx.bindLecture(text, TEXT);
    const scene = createSphereScene(
      ctx,
      params,
      programs,
      2,
      1,
      [
        { pt: 'por vértice (Gouraud)', en: 'per vertex (Gouraud)' },
        { pt: 'por fragmento (Phong)', en: 'per fragment (Phong)' },
      ],
      () => {
        light.sync();
        if (params.mediump) phongHalf ??= ctx.scene.program({ shading: 'onePhong', mediump: true });
        programs[1] = params.mediump && phongHalf ? phongHalf : phong;
      },
      () => params.clipped,
    );
    return {
      params,
      draw() {
        scene.draw();
      },
    };
  },
};
