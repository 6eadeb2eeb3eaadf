/**
 * Exercise "bump-tangent" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

const SLIDE = { pt: 'Mapeamento de rugosidade', en: 'Bump mapping' };
const frame = (/** @type {string} */ f) => `exercises/bump-tangent/${f}`;

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'bump-tangent',
  page: 'bump-mapping',
  slide: 'Mapeamento de rugosidade',
  slideEn: 'Bump mapping',
  title: {
    pt: 'Rugosidade (bump mapping) no referencial tangente',
    en: 'Bump mapping in the tangent frame',
  },
  scene: 'sphere',
  segments: 32,
  textures: ['height'],
  student: { vertex: frame('tangent.vert'), fragment: frame('student.frag') },
  files: [frame('student.frag')],
  solution: { vertex: frame('tangent.vert'), fragment: frame('solution.frag') },
  checks: checks([
    { view: [0.3, 0.25, 3.6], light: [3, 3, 4, 1], shininess: 40, bumpHeight: 0.03 },
    {
      view: [-0.9, 0.1, 3.4],
      light: [-1, 0.6, 1, 0],
      shininess: 80,
      material: 'blue',
      bumpHeight: 0.04,
    },
    {
      view: [2, -0.3, 3.6],
      light: [2, -1, 2.5, 1],
      shininess: 20,
      material: 'green',
      bumpHeight: 0.025,
    },
    // Hidden: the north pole from above (the guard, sin θ), the south pole from below, a grazing
    // light with the highest bumps; other amplitudes than the shown ones.
    { view: [0.5, 1.2, 3.6], light: [1, 4, 2, 1], shininess: 60, bumpHeight: 0.035 },
    {
      view: [-2.4, -1.15, 3.8],
      light: [-1, -3, -1, 0],
      shininess: 30,
      material: 'blue',
      bumpHeight: 0.02,
    },
    { view: [1.2, 0.4, 3.2], light: [-3, 1, 0.5, 1], shininess: 100, bumpHeight: 0.05 },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'A tolerância padrão (3 níveis, 0,2 % dos pixels) basta: o referencial como matriz TBN e as diferenças com textureOffset diferem da solução em no máximo 0,29 nível (SwiftShader) e 0,09 (llvmpipe), nenhum pixel fora; cada erro conhecido tira de 1,0 % (|P_u| sem sen θ) a 7,9 % (sem |P_u|, |P_v|) dos pixels na verificação em que menos aparece, nos dois renderizadores. Não ortogonalizar t não aparece nesta malha (0,34 nível no máximo): as tangentes já são ortogonais às normais nos vértices e, interpoladas, o cosseno entre elas não passa de 0,0096.',
      en: 'The default tolerance (3 levels, 0.2 % of the pixels) is enough: the frame as a TBN matrix and the differences with textureOffset differ from the solution by at most 0.29 levels (SwiftShader) and 0.09 (llvmpipe), no pixel off; each known mistake puts from 1.0 % (|P_u| without sin θ) to 7.9 % (no |P_u|, |P_v|) of the pixels off on the check where it shows least, on both renderers. Not orthonormalising t does not show on this mesh (0.34 levels at most): the tangents are already orthogonal to the normals at the vertices and, interpolated, the cosine between them stays below 0.0096.',
    },
  },
  mistakes: [
    {
      id: 'handedness-ignored',
      fragment: frame('mistake-handedness.frag'),
      says: {
        pt: 'O bitangente aponta para o lado errado: b = w · n × t (a orientação w foi ignorada, ou o produto vetorial está na outra ordem, t × n, que nesta esfera, com w = −1, dá a mesma imagem).',
        en: 'The bitangent points the wrong way: b = w · n × t (the handedness w was ignored, or the cross product is in the other order, t × n, which on this sphere, with w = −1, draws the same picture).',
      },
      link: { page: 'bump-mapping', label: SLIDE },
    },
    {
      id: 'gradient-reversed',
      fragment: frame('mistake-reversed.frag'),
      says: {
        pt: 'O sinal do gradiente está invertido: n′ = n − ∇h, não n + ∇h; com +, as covinhas viram calombos.',
        en: 'The gradient’s sign is reversed: n′ = n − ∇h, not n + ∇h; with +, the dimples become bumps.',
      },
      link: { page: 'bump-mapping', label: SLIDE },
    },
    {
      id: 'unscaled',
      fragment: frame('mistake-unscaled.frag'),
      says: {
        pt: 'As derivadas em u e v não foram divididas por |P_u| = 2π sen θ e |P_v| = π: são por unidade de parâmetro, não de comprimento, e a normal se inclina demais.',
        en: 'The derivatives in u and v are not divided by |P_u| = 2π sin θ and |P_v| = π: they are per unit of the parameter, not of length, and the normal tilts far too much.',
      },
      link: { page: 'bump-mapping', label: SLIDE },
    },
    {
      id: 'no-sine',
      fragment: frame('mistake-no-sine.frag'),
      says: {
        pt: '|P_u| foi tomado como 2π, sem o sen θ: certo no equador, mas perto dos polos a inclinação em u fica pequena demais.',
        en: '|P_u| was taken as 2π, without sin θ: right at the equator, but towards the poles the tilt in u is too small.',
      },
      link: { page: 'bump-mapping', label: SLIDE },
    },
    {
      id: 'axes-swapped',
      fragment: frame('mistake-swapped.frag'),
      says: {
        pt: 'As diferenças estão nos eixos trocados: h_u vai com t (ao longo de dP/du) e h_v com b, não o contrário.',
        en: 'The differences are on swapped axes: h_u goes with t (along dP/du) and h_v with b, not the other way round.',
      },
      link: { page: 'bump-mapping', label: SLIDE },
    },
  ],
  alternatives: [
    {
      id: 'tbn-matrix',
      fragment: frame('alt-tbn.frag'),
      note: 'b = w normalize(n × T) first, t = w b × n, n′ = TBN (−h_u/|P_u|, −h_v/|P_v|, 1)',
    },
    {
      id: 'texture-offsets',
      fragment: frame('alt-offsets.frag'),
      note: 'textureOffset differences times heightSize / 2, |P_u| from cos θ',
    },
  ],
};
