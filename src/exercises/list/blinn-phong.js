/**
 * Exercise "blinn-phong" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'blinn-phong',
  page: 'compare',
  slide: 'Gouraud e Phong',
  slideEn: 'Gouraud and Phong',
  title: { pt: 'Blinn-Phong por fragmento', en: 'Blinn-Phong per fragment' },
  scene: 'sphere',
  segments: 10,
  student: {
    vertex: 'exercises/blinn-phong/student.vert',
    fragment: 'exercises/blinn-phong/student.frag',
  },
  files: ['exercises/blinn-phong/student.vert', 'exercises/blinn-phong/student.frag'],
  solution: { vertex: 'lecture/corrected-phong.vert', fragment: 'lecture/corrected-phong.frag' },
  checks: checks([
    { view: [0, 0.3, 4], light: [3, 3, 4, 1], shininess: 40 },
    { view: [0.8, 0.2, 3.5], light: [-1, 1, 1, 0], shininess: 100 },
    { view: [-0.6, -0.4, 4], light: [0, 2, 3, 1], shininess: 20, material: 'blue' },
    { view: [2.5, 0.5, 3.2], light: [1.5, 0.5, 1.6, 1], shininess: 300 },
    { view: [-2, 0.1, 4.5], light: [1, 0.1, 0.2, 0], shininess: 8, material: 'green' },
    { view: [3.1, -0.2, 3.8], light: [-2, -1, -3, 1], shininess: 60 },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'Medido nos dois renderizadores: as soluções corretas escritas de outro jeito (exp2(log2()) no lugar de pow, a normal normalizada também no vértice) não diferem em nenhum nível (0,00); o erro conhecido mais sutil (h não normalizado) põe 0,26 % dos pixels fora na verificação em que menos aparece e reprova 5 das 6; os outros, de 1,5 % a 22 % em todas.',
      en: 'Measured on both renderers: the correct solutions written differently (exp2(log2()) for pow, the normal also made unit at the vertex) differ by no level at all (0.00); the subtlest known mistake (h not normalised) puts 0.26 % of the pixels off on the check where it shows least and fails 5 of the 6; the others 1.5 % to 22 % on every check.',
    },
  },
  mistakes: [
    {
      id: 'per-vertex',
      says: {
        pt: 'O modelo ainda é calculado por vértice: a cor é interpolada, e o brilho especular se deforma entre os vértices.',
        en: 'The model is still evaluated per vertex: the colour is interpolated, and the highlight distorts between the vertices.',
      },
      link: { page: 'compare', label: { pt: 'Gouraud e Phong', en: 'Gouraud and Phong' } },
    },
    {
      id: 'light-reversed',
      vertex: 'exercises/blinn-phong/mistake-light-reversed.vert',
      fragment: 'lecture/corrected-phong.frag',
      says: {
        pt: 'O vetor da luz está invertido (da luz para a superfície, como na listagem impressa): L = luz − posição.',
        en: 'The light vector is reversed (from the light to the surface, as in the printed listing): L = light − position.',
      },
      link: {
        page: 'lecture-shaders',
        label: { pt: 'os shaders da aula, corrigidos', en: "the lecture's shaders, corrected" },
      },
    },
    {
      id: 'half-unnormalised',
      vertex: 'lecture/corrected-phong.vert',
      fragment: 'exercises/blinn-phong/mistake-half.frag',
      says: {
        pt: 'O vetor médio h não está normalizado: h = (l + e)/|l + e|, senão n·h passa de 1 e o brilho se espalha.',
        en: 'The half vector h is not normalised: h = (l + e)/|l + e|, otherwise n·h passes 1 and the highlight spreads.',
      },
      link: { page: 'blinn-phong', label: { pt: 'Modelo Blinn-Phong', en: 'Blinn-Phong model' } },
    },
    {
      id: 'specular-not-cut',
      vertex: 'lecture/corrected-phong.vert',
      fragment: 'exercises/blinn-phong/mistake-ungated.frag',
      says: {
        pt: 'O termo especular não é cortado onde l·n ≤ 0: o shader da aula corrigido o zera ali (Ks = Kd > 0.0 ? … : 0.0, como o código de Angel), senão aparece brilho no lado que a luz não alcança.',
        en: "The specular term is not cut where l·n ≤ 0: the lecture's corrected shader zeroes it there (Ks = Kd > 0.0 ? … : 0.0, as Angel's code does), otherwise a highlight shows on the side the light does not reach.",
      },
      link: {
        page: 'lecture-shaders',
        label: { pt: 'os shaders da aula, corrigidos', en: "the lecture's shaders, corrected" },
      },
    },
    {
      id: 'not-renormalised',
      vertex: 'lecture/corrected-phong.vert',
      fragment: 'exercises/blinn-phong/mistake-interpolated.frag',
      says: {
        pt: 'Os vetores interpolados não foram normalizados de novo no fragmento: entre os vértices eles ficam mais curtos que 1.',
        en: 'The interpolated vectors are not made unit again in the fragment shader: between the vertices they are shorter than 1.',
      },
      link: { page: 'compare', label: { pt: 'Gouraud e Phong', en: 'Gouraud and Phong' } },
    },
  ],
  alternatives: [
    {
      id: 'exp2-log2',
      vertex: 'lecture/corrected-phong.vert',
      fragment: 'exercises/blinn-phong/alt-exp2.frag',
      note: 'pow as exp2(log2()), terms in another order',
    },
    {
      id: 'normalised-at-vertex',
      vertex: 'exercises/blinn-phong/alt-normalised.vert',
      fragment: 'lecture/corrected-phong.frag',
      note: 'the normal made unit before interpolation too',
    },
  ],
};
