/**
 * Exercise "env-reflection" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

const DIR = 'exercises/env-reflection';

/**
 * A check of this exercise: only the camera matters (the mirror has no colour of its own, so the
 * light and the material a check carries enter no shader here). Views chosen for the sky cube map
 * (src/shading/envmap.js), which is mirror-symmetric across x = 0 and z = 0 and unchanged by turns
 * of 15° about y, save for its sun: every camera is pitched (the eye-space mistake then tilts the
 * horizon) and none at a yaw that is a multiple of 15°.
 * @param {number} yaw @param {number} pitch @param {number} distance
 * @returns {import('../checks.js').ShortCheck}
 */
const view = (yaw, pitch, distance) => ({
  view: [yaw, pitch, distance],
  light: [0, 1, 0, 0],
  shininess: 1,
});

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'env-reflection',
  page: 'environment-mapping',
  slide: 'Mapeamento de ambiente',
  slideEn: 'Environment mapping',
  title: { pt: 'Reflexão de um mapa de ambiente', en: 'Reflecting an environment map' },
  scene: 'sphere',
  lit: false,
  segments: 32,
  textures: ['environment'],
  student: { vertex: `${DIR}/world.vert`, fragment: `${DIR}/student.frag` },
  files: [`${DIR}/student.frag`],
  solution: { vertex: `${DIR}/world.vert`, fragment: `${DIR}/solution.frag` },
  checks: checks([
    view(0.5, 0.35, 3.5),
    view(-0.9, -0.3, 3.2),
    view(2.4, 0.2, 4),
    view(3.9, 0.6, 2.6),
    view(1.3, -0.7, 3),
    view(-2.2, 1.1, 4.5),
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'Soluções corretas escritas de outro jeito (reflect() por extenso, I − 2 (N·I) N; o raio de visão não normalizado e R normalizado depois; R calculado no espaço do olho e trazido de volta ao mundo) diferem de no máximo 0,00 nível no SwiftShader e 0,12 no llvmpipe, nenhum pixel errado; o erro conhecido mais próximo, a normal não normalizada, erra pelo menos 3,2 % (SwiftShader) e 3,8 % (llvmpipe) dos pixels de uma verificação, 16 vezes os 0,2 % permitidos; os outros, pelo menos 20 %.',
      en: "Correct solutions written differently (reflect() written out, I − 2 (N·I) N; the view ray not made unit and R made unit after; R computed in eye space and turned back to world) differ by at most 0.00 levels on SwiftShader and 0.12 on llvmpipe, no pixel off; the closest known mistake, the normal not made unit, puts at least 3.2 % (SwiftShader) and 3.8 % (llvmpipe) of a check's pixels off, 16 times the 0.2 % allowed; the others at least 20 %.",
    },
  },
  mistakes: [
    {
      id: 'eye-space',
      fragment: `${DIR}/mistake-eye-space.frag`,
      says: {
        pt: 'R foi calculado no espaço do olho e usado como direção do mundo (o erro do livro): o mapa cúbico está no mundo, e o reflexo gira com a câmera.',
        en: "R was computed in eye space and used as a world direction (the textbook's mistake): the cube map lives in world space, and the reflection turns with the camera.",
      },
      link: {
        page: 'environment-mapping',
        label: { pt: 'Mapeamento de ambiente', en: 'Environment mapping' },
      },
    },
    {
      id: 'incident-reversed',
      fragment: `${DIR}/mistake-incident-reversed.frag`,
      says: {
        pt: 'O vetor incidente está invertido: reflect(v, n) dá −R; reflect() quer o raio como ele anda, do olho para a superfície (−v), e o céu aparece onde devia estar o chão.',
        en: 'The incident vector is reversed: reflect(v, n) gives −R; reflect() wants the ray as it travels, from the eye to the surface (−v), and the sky shows where the ground should be.',
      },
      link: {
        page: 'environment-mapping',
        label: { pt: 'Mapeamento de ambiente', en: 'Environment mapping' },
      },
    },
    {
      id: 'unnormalised',
      fragment: `${DIR}/mistake-unnormalised.frag`,
      says: {
        pt: 'A normal interpolada não foi normalizada de novo: entre os vértices ela é mais curta que 1, e reflect() supõe |n| = 1, então o reflexo desliza dentro de cada triângulo.',
        en: 'The interpolated normal is not made unit again: between the vertices it is shorter than 1, and reflect() assumes |n| = 1, so the reflection slides inside each triangle.',
      },
      link: { page: 'compare', label: { pt: 'Gouraud e Phong', en: 'Gouraud and Phong' } },
    },
    {
      id: 'normal-lookup',
      fragment: `${DIR}/mistake-normal-lookup.frag`,
      says: {
        pt: 'A normal foi usada como direção de busca no lugar de R: a imagem não depende do olho, a esfera parece pintada com o céu em vez de espelhá-lo.',
        en: 'The normal was used as the lookup direction instead of R: the picture does not depend on the eye, the sphere looks painted with the sky instead of mirroring it.',
      },
      link: {
        page: 'environment-mapping',
        label: { pt: 'Mapeamento de ambiente', en: 'Environment mapping' },
      },
    },
    {
      id: 'refract',
      fragment: `${DIR}/mistake-refract.frag`,
      says: {
        pt: 'refract() no lugar de reflect(): o raio entra na esfera e ela mostra, como uma bola de vidro, o que está atrás dela.',
        en: 'refract() in place of reflect(): the ray goes into the sphere, and it shows, like a glass ball, what is behind it.',
      },
      link: {
        page: 'environment-mapping',
        label: { pt: 'Mapeamento de ambiente', en: 'Environment mapping' },
      },
    },
  ],
  alternatives: [
    {
      id: 'written-out',
      fragment: `${DIR}/alt-written-out.frag`,
      note: 'reflect() written out as I - 2 (N·I) N, inversesqrt and division for the unit vectors',
    },
    {
      id: 'normalised-after',
      fragment: `${DIR}/alt-normalised-after.frag`,
      note: 'the view ray left unnormalised, R made unit after reflecting',
    },
    {
      id: 'eye-space-back',
      fragment: `${DIR}/alt-eye-space-back.frag`,
      note: 'R computed in eye space and turned back to world by the transpose of the view rotation',
    },
  ],
};
