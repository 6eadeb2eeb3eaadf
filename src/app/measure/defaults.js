/**
 * "Defaults on the front" (issue 13): each page with a tessellation knob opens at the cheapest
 * setting within 1/255 of the reference at its default view, or says why not. The claims are data
 * here; the page shows its own (page.js, `defaultNote`), the lab page lists them all, and
 * tests/browser/defaults.test.js measures each claim again on the renderer it runs on.
 *
 * The measure, for a page: its canvas in capture mode (its default view, 800 × 450) at a setting,
 * against the same page at the knob's finest setting (the reference: the tessellation converged,
 * per-fragment highp as the page draws it). Counted over the interior: pixels with no background
 * in their 3 × 3 neighbourhood in either image, away from the silhouette's aliasing, which no
 * setting without antialiasing reaches (the lab shows that on its sphere). "Within 1/255": at most
 * WITHIN_SHARE of the interior over one 8-bit level in any channel, the lab's own rule. Settings
 * are compared on the lab's ladder of steps (LADDER, each about 1.5 times the last, so about 2.25
 * times the triangles): the cost of a setting grows with its triangles, so "the cheapest within"
 * is "within, and the ladder's step below is not". A claim holds on both of the suite's renderers
 * (SwiftShader and llvmpipe) or is not made: the teapot's level 32 is within 1/255 of level 64 on
 * SwiftShader (0.4 % over) and not on llvmpipe (7 %), so its note names no level.
 *
 * Pure data and one pure function (tests/unit/defaults.test.js); no DOM, no GL.
 */
import { BACKGROUND } from '../../gl/renderer.js';

/** @typedef {import('../ui/i18n.js').Msg} Msg */

/** At most this share of the interior more than one level off: the lab's rule (WITHIN_SHARE). */
export const WITHIN_SHARE = 0.01;

/** The steps settings are compared on (the lab's levels, continued). */
export const LADDER = Object.freeze([4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512]);

/** The ladder's step just below `n` (n itself below the ladder's first). @param {number} n */
export function stepBelow(n) {
  let below = n;
  for (const s of LADDER) if (s < n) below = s;
  return below;
}

/**
 * @typedef {{ page: string, param: string, value: number, finest: number,
 *   within?: number|null, why?: Msg, overAtDefault?: number, label: Msg }} DefaultClaim
 * value: the page's default; finest: the reference setting; within: the cheapest ladder step
 * within 1/255 (the default itself when it is on the front; null when no step below `finest` is;
 * absent when the renderers disagree); why: for a default that is not on the front, the reason;
 * overAtDefault: a share of the interior over 1/255 at the default that `why` states (at least);
 * label: the knob as the panel names it.
 */

/** @type {readonly DefaultClaim[]} */
export const DEFAULT_CLAIMS = Object.freeze([
  {
    page: 'parametric',
    param: 'resolution',
    label: { pt: 'resolução', en: 'resolution' },
    value: 48,
    finest: 128,
    within: 48,
  },
  {
    page: 'compare',
    param: 'level',
    label: { pt: 'nível de tesselação', en: 'tessellation level' },
    value: 3,
    finest: 32,
    within: null,
    why: {
      pt: 'a página mostra onde Gouraud perde o brilho especular, o que só se vê numa malha grossa; a plana não converge a nível nenhum do painel',
      en: 'the page shows where Gouraud loses the highlight, which only a coarse mesh shows; the flat view converges at no level of the panel',
    },
  },
  {
    page: 'teapot',
    param: 'level',
    label: { pt: 'nível de tesselação', en: 'tessellation level' },
    value: 10,
    finest: 64,
    overAtDefault: 0.1,
    why: {
      pt: 'no nível 10 a página abre rápido, e o erro da malha grossa é medido: mais de 10 % do interior fica a mais de 1/255 do nível 64',
      en: 'at level 10 the page opens fast, and the coarse mesh’s error is measured: over 10 % of the interior is more than 1/255 off level 64',
    },
  },
  {
    page: 'environment-mapping',
    param: 'divisions',
    label: { pt: 'divisões', en: 'divisions' },
    value: 6,
    finest: 32,
    within: null,
    why: {
      pt: 'um espelho dobra o erro de cada normal na direção refletida, e a página ensina o mapeamento, não a tesselação',
      en: 'a mirror doubles every normal error in the reflected direction, and the page teaches the mapping, not tessellation',
    },
  },
  {
    page: 'bump-mapping',
    param: 'divisions',
    label: { pt: 'divisões (u)', en: 'divisions (u)' },
    value: 128,
    finest: 512,
    within: 192,
    why: {
      pt: 'com 128 a vista deslocada ainda mostra que o deslocamento precisa de triângulos onde a rugosidade não precisa',
      en: 'at 128 the displaced view still shows that displacement needs triangles where bump mapping does not',
    },
  },
  {
    page: 'orange',
    param: 'divisions',
    label: { pt: 'divisões (u)', en: 'divisions (u)' },
    value: 64,
    finest: 512,
    within: 384,
    why: {
      pt: 'a lição da laranja é que o deslocamento converge com os triângulos: a página abre grossa e mede a convergência',
      en: "the orange's lesson is that displacement converges with the triangles: the page opens coarse and measures the convergence",
    },
  },
]);

/** The claim of page `id`, if it has one. @param {string} id */
export function claimOf(id) {
  return DEFAULT_CLAIMS.find((c) => c.page === id) ?? null;
}

/**
 * The sentence a page shows under its text about its default.
 * @param {DefaultClaim} c @returns {Msg}
 */
export function defaultNote(c) {
  const name = { pt: `${c.label.pt} ${c.value}`, en: `${c.label.en} ${c.value}` };
  if (c.within === c.value) {
    return {
      pt: `Padrão (${name.pt}): o ajuste mais barato que fica a até 1/255 da referência (${c.finest}) nesta vista, no interior; ${stepBelow(c.value)} já passa disso.`,
      en: `Default (${name.en}): the cheapest setting within 1/255 of the reference (${c.finest}) at this view, in the interior; ${stepBelow(c.value)} is already past it.`,
    };
  }
  const within =
    c.within === undefined
      ? { pt: '', en: '' }
      : c.within === null
        ? {
            pt: ` Até ${stepBelow(c.finest)}, nenhum fica a 1/255 da referência (${c.finest}).`,
            en: ` Up to ${stepBelow(c.finest)}, none is within 1/255 of the reference (${c.finest}).`,
          }
        : {
            pt: ` O mais barato que fica a até 1/255 da referência (${c.finest}) é ${c.within}.`,
            en: ` The cheapest within 1/255 of the reference (${c.finest}) is ${c.within}.`,
          };
  return {
    pt: `Padrão (${name.pt}), mais grosso de propósito: ${c.why?.pt}.${within.pt}`,
    en: `Default (${name.en}), coarser on purpose: ${c.why?.en}.${within.en}`,
  };
}

const BG = BACKGROUND.map((x) => Math.round(x * 255));

/**
 * Share of the interior more than one 8-bit level off, between two RGBA8 images of one size.
 * Interior: pixels with no background (the site's clear colour) within `margin` pixels (the
 * (2·margin + 1)² neighbourhood) in either image; the border rows and columns are left out.
 * Pure.
 * @param {Uint8Array|Uint8ClampedArray} img @param {Uint8Array|Uint8ClampedArray} ref
 * @param {number} width @param {number} height @param {{ margin?: number }} [opts]
 * @returns {{ interior: number, over: number, share: number, max: number }}
 *   share is 0 when there is no interior (nothing to be wrong about)
 */
export function interiorError(img, ref, width, height, { margin = 1 } = {}) {
  if (img.length !== ref.length || img.length !== width * height * 4) {
    throw new Error(
      `interiorError: images of ${img.length} and ${ref.length} bytes, not ${width} × ${height} RGBA`,
    );
  }
  const bg = new Uint8Array(width * height);
  for (let p = 0; p < bg.length; p++) {
    const i = p * 4;
    const a = img[i] === BG[0] && img[i + 1] === BG[1] && img[i + 2] === BG[2];
    const b = ref[i] === BG[0] && ref[i + 1] === BG[1] && ref[i + 2] === BG[2];
    bg[p] = a || b ? 1 : 0;
  }
  let interior = 0;
  let over = 0;
  let max = 0;
  for (let y = margin; y < height - margin; y++)
    for (let x = margin; x < width - margin; x++) {
      let near = 0;
      for (let dy = -margin; dy <= margin; dy++)
        for (let dx = -margin; dx <= margin; dx++) near |= bg[(y + dy) * width + x + dx];
      if (near) continue;
      const i = (y * width + x) * 4;
      const d = Math.max(
        Math.abs(img[i] - ref[i]),
        Math.abs(img[i + 1] - ref[i + 1]),
        Math.abs(img[i + 2] - ref[i + 2]),
      );
      interior++;
      if (d > 1) over++;
      if (d > max) max = d;
    }
  return { interior, over, share: interior ? over / interior : 0, max };
}
