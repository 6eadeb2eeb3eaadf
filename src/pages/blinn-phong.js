/**
 * Blinn-Phong on a sphere, per vertex (Gouraud) on the left and per fragment (Phong) on the right,
 * same camera. The sphere's normals are analytic (n = p). Slides "Modelo Blinn-Phong",
 * "Atenuação por distância", "Especificando fontes de luz / materiais", "Tonalização suave".
 */
import { LECTURE, STUDIO, copyPreset } from '../shading/presets.js';
import { sphereLightParams, assignInPlace } from '../app/panel/controls.js';
import { createSphereScene } from '../app/scene/sphereScene.js';

const PRESETS = { lecture: LECTURE, studio: STUDIO };

const TEXT = {
  pt: `<p>O modelo de Blinn-Phong soma, para cada luz, os termos ambiente, difuso
  <code>k<sub>d</sub> I<sub>d</sub> max(0, l·n)</code> e especular
  <code>k<sub>s</sub> I<sub>s</sub> max(0, n·h)<sup>β</sup></code>, com
  <code>h = (l + v)/|l + v|</code>; difuso e especular são atenuados por
  <code>1/(a + b d + c d²)</code>.</p>
  <p>À esquerda, o modelo é calculado nos vértices e a cor é interpolada (<code>varying vec4 fColor</code>);
  à direita, a normal e os vetores <code>L</code>, <code>E</code> são interpolados e o modelo é calculado
  em cada fragmento. A esfera usa a normal analítica <code>n = p</code>.</p>
  <p><b>Experimente:</b> reduza as divisões da esfera e veja o brilho especular deformar e sumir à
  esquerda; leve β a 1000; ponha a luz na direção <code>w = 0</code>. Os valores do slide (predefinição
  “da aula”) saturam: o produto ambiente sozinho já é (1, 0, 0), então o vermelho está em 1 antes de
  qualquer luz difusa ou especular e passa de 1 onde elas somam algo; a tela corta em 1, e a esfera
  vira um disco vermelho chapado. “Mostrar canais saturados” listra onde
  um canal passa de 1 (o quadro é desenhado sem corte num alvo float).</p>
  <p><b>mediump num celular.</b> Este navegador de testes calcula <code>mediump</code> em fp32, então
  um shader com <code>precision mediump float</code> parece certo aqui. Muitas GPUs de celular calculam
  mediump em fp16 (11 bits significativos). “mediump em fp16, como num celular” arredonda a half cada
  passo do modelo por fragmento (<code>EMULATE_MEDIUMP</code>, <code>chunks/half.glsl</code>): perto do
  brilho, <code>n·h</code> anda em degraus de 2<sup>−11</sup>, e <code>(n·h)<sup>β</sup></code> vira
  anéis com β alto. A vista por vértice não muda: o vertex shader é highp por padrão.</p>`,
  en: `<p>The Blinn-Phong model adds, for each light, the ambient, diffuse
  <code>k<sub>d</sub> I<sub>d</sub> max(0, l·n)</code> and specular
  <code>k<sub>s</sub> I<sub>s</sub> max(0, n·h)<sup>β</sup></code> terms, with
  <code>h = (l + v)/|l + v|</code>; diffuse and specular are attenuated by
  <code>1/(a + b d + c d²)</code>.</p>
  <p>Left: the model is evaluated at the vertices and the colour interpolated
  (<code>varying vec4 fColor</code>). Right: the normal and the vectors <code>L</code>, <code>E</code>
  are interpolated and the model is evaluated at every fragment. The sphere uses the analytic normal
  <code>n = p</code>.</p>
  <p><b>Try:</b> lower the sphere's divisions and watch the highlight distort and vanish on the left;
  take β to 1000; make the light directional (<code>w = 0</code>). The slide's values (preset
  "lecture") saturate: the ambient product alone is already (1, 0, 0), so red is at 1 before any
  diffuse or specular light and passes 1 wherever they add anything; the screen cuts at 1, and the
  sphere becomes a flat red disc. "Show clipped channels" stripes
  where a channel passes 1 (the frame is drawn unclamped into a float target).</p>
  <p><b>mediump on a phone.</b> This test browser computes <code>mediump</code> in fp32, so a shader
  with <code>precision mediump float</code> looks right here. Many phone GPUs compute mediump in fp16
  (11 significant bits). "mediump in fp16, as on a phone" rounds every step of the per-fragment model
  to half (<code>EMULATE_MEDIUMP</code>, <code>chunks/half.glsl</code>): near the highlight
  <code>n·h</code> moves in steps of 2<sup>−11</sup>, and <code>(n·h)<sup>β</sup></code> turns into rings
  at high β. The per-vertex view does not change: vertex shaders are highp by default.</p>`,
};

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
    ctx.bindText(text, TEXT, { html: true });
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
