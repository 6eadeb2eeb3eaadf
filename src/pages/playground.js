/**
 * A free playground: one fragment shader on a full-screen quad, in the conventions students meet
 * elsewhere. The Book of Shaders / glslCanvas (GLSL ES 1.00 with u_resolution, u_time, u_mouse)
 * runs as written; a Shadertoy shader (it defines mainImage(out vec4, in vec2), GLSL ES 3.00) is
 * wrapped with iResolution, iTime, iTimeDelta, iFrame, iMouse and a main() that calls it; the
 * wrapper's lines do not count in the error line numbers. Play, pause, step and restart time; the
 * frame rate is shown.
 */
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { registerConvention } from '../app/scene/programs.js';
import { el } from '../app/ui/dom.js';
import { numbers, lang } from '../app/ui/i18n.js';
import { textureBitmap } from '../app/measure/imageCodec.js';
import { uvChecker } from '../shading/patterns.js';
import { LOOP_CAP } from '../gl/loopGuard.js';
// The page's text: Markdown a language, beside this file (playground/text.pt.md, text.en.md).
import TEXT from './playground/text.md';

/** The default texture's size (pixels): made by code, see uvChecker. */
const TEXTURE_SIZE = 256;

/** Shadertoy's conventions, for a text that defines mainImage. */
const SHADERTOY = {
  applies: (/** @type {string} */ f) => f.startsWith('playground/'),
  wrap(/** @type {string} */ text) {
    if (!/\bmainImage\s*\(/.test(text)) return null;
    return {
      vertexPrelude: '#version 300 es\n#define attribute in',
      fragmentPrelude: [
        '#version 300 es',
        'precision highp float;',
        'precision highp int;',
        'uniform vec3 iResolution;',
        'uniform float iTime;',
        'uniform float iTimeDelta;',
        'uniform int iFrame;',
        'uniform vec4 iMouse;',
        'uniform sampler2D iChannel0;',
        'uniform vec3 iChannelResolution[4];',
        'out vec4 shadertoyFragColor;',
      ].join('\n'),
      fragmentEpilogue: 'void main() { mainImage(shadertoyFragColor, gl_FragCoord.xy); }',
    };
  },
};

/** The examples' fragment shaders, by the `example` parameter's values. */
const EXAMPLES = {
  book: 'playground/book.frag',
  shadertoy: 'playground/shadertoy.frag',
};
const CAPTURE_TIME = 1.25;

/**
 * The time buttons' icons as drawn shapes (16 × 16 paths), not characters: ⏸ ⏭ ⏮ are missing
 * from the fonts of many machines (an empty box). The icon is decoration: the button's words,
 * in the page's language, are its accessible name.
 */
const TRANSPORT_ICONS = {
  play: 'M4 2v12l10-6z',
  pause: 'M3 2h4v12H3zM9 2h4v12H9z',
  step: 'M2 2v12l8-6zM11 2h3v12h-3z',
  restart: 'M14 2v12L6 8zM2 2h3v12H2z',
};
const SVG = 'http://www.w3.org/2000/svg';

/** @param {string} name  a key of TRANSPORT_ICONS */
function transportIcon(name) {
  const svg = document.createElementNS(SVG, 'svg');
  for (const [k, v] of Object.entries({
    viewBox: '0 0 16 16',
    width: '1em',
    height: '1em',
    'aria-hidden': 'true',
    focusable: 'false',
    'data-icon': name,
    style: 'vertical-align: -0.125em; margin-right: 0.4em; fill: currentColor',
  }))
    svg.setAttribute(k, v);
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', TRANSPORT_ICONS[/** @type {keyof typeof TRANSPORT_ICONS} */ (name)]);
  svg.appendChild(path);
  return svg;
}

/** @type {import('../app/host/page.js').PageModule} */
export default {
  // A 2-D shader: no camera to reset.
  camera: false,
  mount(ctx) {
    const { scene, canvas } = ctx;
    registerConvention(SHADERTOY);

    const programs = Object.fromEntries(
      Object.entries(EXAMPLES).map(([k, f]) => [k, scene.programFiles('playground/quad.vert', f)]),
    );
    const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
    const clock = {
      time: ctx.capture ? CAPTURE_TIME : 0,
      // A student who asked the system for reduced motion gets a still picture until "play".
      playing: !ctx.capture && !reducedMotion,
      last: 0,
      frame: 0,
      delta: 0,
    };
    const values = {
      u_resolution: new Float32Array(2),
      u_mouse: new Float32Array(2),
      u_time: 0,
      iResolution: new Float32Array(3),
      iMouse: new Float32Array(4),
      iTime: 0,
      iTimeDelta: 0,
      iFrame: 0,
      // One texture: glslCanvas's u_tex0 (with u_tex0Resolution), Shadertoy's iChannel0.
      u_tex0Resolution: new Float32Array([TEXTURE_SIZE, TEXTURE_SIZE]),
      iChannelResolution: new Float32Array([
        TEXTURE_SIZE,
        TEXTURE_SIZE,
        1,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
        0,
      ]),
    };
    const texture = scene.texture(
      { width: TEXTURE_SIZE, height: TEXTURE_SIZE, data: uvChecker(TEXTURE_SIZE) },
      'uv checker (or your image)',
    );
    /** The one item: a full-screen quad, no depth test, no culling. @type {import('../app/scene/scene.js').Item} */
    const item = {
      mesh: FULL_SCREEN_QUAD,
      program: undefined,
      uniforms: values,
      state: { depth: false, cull: false },
      textures: { u_tex0: texture, iChannel0: texture },
      viewport: [0, 0, 1, 1],
      label: 'full-screen quad',
    };
    const setTextureSize = () => {
      values.u_tex0Resolution[0] = values.iChannelResolution[0] = texture.width;
      values.u_tex0Resolution[1] = values.iChannelResolution[1] = texture.height;
    };
    // A student's own image as the texture (the default is made by code).
    const picker = /** @type {HTMLInputElement} */ (
      el(
        'input',
        { type: 'file', accept: 'image/*', hidden: '', 'data-testid': 'texture-file' },
        ctx.text,
      )
    );
    picker.addEventListener(
      'change',
      async () => {
        const f = picker.files?.[0];
        picker.value = '';
        if (!f) return;
        try {
          // Flipped by the bitmap (WebGL ignores FLIP_Y for an ImageBitmap): v = 0 at the bottom.
          const image = await textureBitmap(f);
          scene.setTextureImage(texture, image);
          image.close();
          setTextureSize();
          ctx.status(null);
          ctx.invalidate();
        } catch {
          ctx.status(
            {
              pt: `Não foi possível ler "${f.name}" como imagem; a textura continua a mesma.`,
              en: `"${f.name}" could not be read as an image; the texture is unchanged.`,
            },
            'error',
          );
        }
      },
      { signal: ctx.signal },
    );
    const mouse = { x: 0.5, y: 0.5, down: false, clickX: 0, clickY: 0 };
    if (!ctx.capture) {
      const on = { signal: ctx.signal };
      canvas.addEventListener(
        'pointermove',
        (e) => {
          const r = canvas.getBoundingClientRect();
          mouse.x = (e.clientX - r.left) / r.width;
          mouse.y = 1 - (e.clientY - r.top) / r.height;
          if (!clock.playing) ctx.invalidate();
        },
        on,
      );
      canvas.addEventListener(
        'pointerdown',
        () => {
          mouse.down = true;
          mouse.clickX = mouse.x;
          mouse.clickY = mouse.y;
        },
        on,
      );
      canvas.addEventListener('pointerup', () => (mouse.down = false), on);
    }
    const fpsEl = el('p', { 'data-testid': 'fps' });
    let fpsFrames = 0;
    let fpsStart = performance.now();
    /** The paused line shows this time in this language (NaN: something else is shown). */
    let pausedAt = NaN;
    let pausedLang = '';
    const PAUSED = { pt: 'pausado', en: 'paused' };

    const actions = {
      play() {
        clock.playing = true;
        clock.last = 0;
        ctx.invalidate();
      },
      pause() {
        clock.playing = false;
      },
      step() {
        clock.playing = false;
        clock.time += 1 / 60;
        clock.frame++;
        ctx.invalidate();
      },
      restart() {
        clock.time = 0;
        clock.frame = 0;
        clock.last = 0;
        ctx.invalidate();
      },
    };
    const { values: params } = ctx.declare([
      {
        key: 'example',
        type: 'choice',
        value: 'book',
        options: [
          { value: 'book', label: { pt: 'The Book of Shaders', en: 'The Book of Shaders' } },
          { value: 'shadertoy', label: { pt: 'Shadertoy', en: 'Shadertoy' } },
        ],
        label: { pt: 'exemplo', en: 'example' },
      },
      { key: 'play', type: 'action', run: actions.play, label: { pt: 'tocar', en: 'play' } },
      { key: 'pause', type: 'action', run: actions.pause, label: { pt: 'pausar', en: 'pause' } },
      {
        key: 'step',
        type: 'action',
        run: actions.step,
        label: { pt: 'avançar um quadro', en: 'step one frame' },
      },
      {
        key: 'restart',
        type: 'action',
        run: actions.restart,
        label: { pt: 'reiniciar', en: 'restart' },
      },
      {
        key: 'texture',
        type: 'action',
        run: () => picker.click(),
        label: { pt: 'textura: carregar imagem…', en: 'texture: upload image…' },
      },
    ]);
    for (const c of ctx.gui.controllersRecursive())
      if (c.property in TRANSPORT_ICONS) {
        // In a button's controller the name (a block) is inside the button: the icon goes
        // before it, on its line.
        c.$name.before(transportIcon(c.property));
        c.$name.style.display = 'inline';
      }
    // The frame rate first, as it was; the loop cap is the guard's own number.
    const cap = el('span');
    cap.textContent = String(LOOP_CAP);
    ctx.bindLecture(ctx.text, TEXT, { fps: fpsEl, cap: cap });
    if (reducedMotion) {
      ctx.bindText(el('p', { 'data-testid': 'reduced-motion' }, ctx.text), {
        pt: 'Parado: o seu sistema pede menos movimento. Aperte “tocar” para animar.',
        en: 'Paused: your system asks for reduced motion. Press “play” to animate.',
      });
    }
    return {
      params,
      clock,
      /** The editor opens on the current example's fragment shader: the lesson is there. */
      lessonFile: () => EXAMPLES[/** @type {keyof typeof EXAMPLES} */ (params.example)],
      draw() {
        const now = performance.now();
        if (clock.playing) {
          clock.delta = clock.last ? (now - clock.last) / 1000 : 0;
          clock.time += clock.delta;
          clock.frame++;
          clock.last = now;
        }
        const w = scene.width;
        const h = scene.height;
        item.viewport[2] = w;
        item.viewport[3] = h;
        values.u_resolution[0] = values.iResolution[0] = w;
        values.u_resolution[1] = values.iResolution[1] = h;
        values.iResolution[2] = 1;
        values.u_mouse[0] = values.iMouse[0] = mouse.x * w;
        values.u_mouse[1] = values.iMouse[1] = mouse.y * h;
        values.iMouse[2] = mouse.down ? mouse.clickX * w : -Math.abs(mouse.clickX * w);
        values.iMouse[3] = mouse.down ? mouse.clickY * h : -Math.abs(mouse.clickY * h);
        values.u_time = values.iTime = clock.time;
        values.iTimeDelta = clock.delta;
        values.iFrame = clock.frame;
        item.program = programs[params.example];
        scene.draw(item);
        fpsFrames++;
        if (now - fpsStart > 1000) {
          fpsEl.textContent = t(
            numbers(
              `${((fpsFrames * 1000) / (now - fpsStart)).toFixed(1)} fps, t = ${clock.time.toFixed(2)} s`,
            ),
          );
          fpsFrames = 0;
          fpsStart = now;
          pausedAt = NaN;
        } else if (!clock.playing && (clock.time !== pausedAt || lang() !== pausedLang)) {
          // Paused, the line changes only with the time or the language: made only then.
          pausedAt = clock.time;
          pausedLang = lang();
          fpsEl.textContent = `${t(numbers(`t = ${clock.time.toFixed(2)} s`))} (${t(PAUSED)})`;
        }
        if (clock.playing) ctx.invalidate();
      },
    };
    function t(/** @type {import('../app/ui/i18n.js').Msg} */ m) {
      return ctx.t(m);
    }
  },
};
