/**
 * The knobs measured on their own scenes, listed on the lab page: the lab's sphere measures
 * tessellation, shading, the normal method and fp16 mediump; these four are measured by the page
 * that teaches them, on its scene, through one hook (`knobRows()` on the page's view), which
 * `npm run lab` collects into one JSON and CSV beside the sphere's and tests/browser/knobs.test.js
 * checks on each renderer. Trusted page text.
 */

/**
 * One setting of a knob: its cost (frame time, median and interquartile range, ms, or null where
 * the knob is not timed; GPU bytes of what the setting needs) and its error (one number, in the
 * knob's unit).
 * @typedef {{ setting: string, label: import('../app/ui/i18n.js').Msg, ms: number|null,
 *   iqr: number|null, bytes: number, error: number }} KnobRow
 */

/**
 * @typedef {{ id: string, page: string, default: string, cost: 'ms'|'bytes',
 *   knob: import('../app/ui/i18n.js').Msg, scene: import('../app/ui/i18n.js').Msg,
 *   bytes: import('../app/ui/i18n.js').Msg, error: import('../app/ui/i18n.js').Msg }} Knob
 *   default: the setting the page opens with; cost: what the Pareto front is taken against (the
 *   frame time, or the bytes where the settings' times differ by less than the noise: a float
 *   target costs memory and bandwidth, which a 128 × 128 frame does not show)
 */

/** @type {ReadonlyArray<Knob>} */
export const KNOBS = Object.freeze([
  {
    id: 'texture-filter',
    cost: 'ms',
    page: 'texture-mapping',
    default: 'trilinear',
    knob: { pt: 'filtro de textura', en: 'texture filter' },
    scene: { pt: 'plano oblíquo, 256 × 256', en: 'oblique plane, 256 × 256' },
    bytes: {
      pt: 'a textura do plano (com a cadeia de mipmaps onde o filtro a lê)',
      en: "the plane's texture (with its mip chain where the filter reads one)",
    },
    error: {
      pt: 'RMSE em níveis de 8 bits contra 16 × 16 amostras por pixel',
      en: 'RMSE in 8-bit levels against 16 × 16 samples a pixel',
    },
  },
  {
    id: 'bump-step',
    cost: 'ms',
    page: 'bump-mapping',
    default: 'tangent 1',
    knob: { pt: 'passo da rugosidade', en: 'bump step' },
    scene: {
      pt: 'esfera com covinhas, 256 × 256: a maneira (1) a cada passo, e a (2), que não tem passo',
      en: 'dimpled sphere, 256 × 256: way (1) at each step, and way (2), which has none',
    },
    bytes: {
      pt: 'a textura de alturas (float); o passo muda onde ela é lida, não quantas vezes',
      en: 'the height texture (float); the step changes where it is read, not how often',
    },
    error: {
      pt: 'ângulo RMS (°) contra a normal perturbada analítica, fora dos polos',
      en: 'RMS angle (°) against the analytic perturbed normal, away from the poles',
    },
  },
  {
    id: 'buffer-precision',
    cost: 'bytes',
    page: 'float-buffers',
    default: 'rgba8',
    knob: { pt: 'precisão do buffer', en: 'buffer precision' },
    scene: {
      pt: 'esfera escura calculada por pixel, 128 × 128',
      en: 'dim sphere computed per pixel, 128 × 128',
    },
    bytes: { pt: 'as cores do alvo', en: "the target's colours" },
    error: {
      pt: 'RMSE em níveis de 8 bits contra a referência float64',
      en: 'RMSE in 8-bit levels against the float64 reference',
    },
  },
  {
    id: 'depth-format',
    cost: 'bytes',
    page: 'buffers',
    default: '24',
    knob: { pt: 'formato de profundidade', en: 'depth format' },
    scene: {
      pt: 'sonda de z-fighting, near 0,1, z = 10, far 100 (sem tempo: a sonda desenha dois planos)',
      en: 'z-fighting probe, near 0.1, z = 10, far 100 (not timed: the probe draws two planes)',
    },
    bytes: {
      pt: 'por pixel (24 bits ocupam 32, ao lado dos 8 do stencil)',
      en: "a pixel (24 bits take 32, beside the stencil's 8)",
    },
    error: {
      pt: 'a menor diferença de profundidade resolvida, medida (unidades do mundo)',
      en: 'the smallest depth difference resolved, measured (world units)',
    },
  },
]);
