/**
 * Exercise "attenuation" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'attenuation',
  page: 'blinn-phong',
  slide: 'Atenuação por distância',
  slideEn: 'Distance attenuation',
  title: { pt: 'Atenuação por distância', en: 'Distance attenuation' },
  scene: 'sphere',
  segments: 32,
  student: {
    vertex: 'lecture/corrected-phong.vert',
    fragment: 'exercises/attenuation/student.frag',
  },
  files: ['exercises/attenuation/student.frag'],
  solution: {
    vertex: 'lecture/corrected-phong.vert',
    fragment: 'exercises/attenuation/solution.frag',
  },
  checks: checks([
    // Shown first: a light close to the sphere, so the fall-off crosses the picture.
    { view: [0, 0.3, 4], light: [1.1, 0.9, 1.5, 1], attenuation: [0.1, 0.4, 0.8], shininess: 40 },
    {
      view: [0.7, 0.2, 4],
      light: [1.6, 0.4, 1.2, 1],
      attenuation: [0.2, 0.3, 0.4],
      shininess: 30,
    },
    { view: [-0.5, 0.1, 4], light: [-1, 1, 1, 0], attenuation: [1, 0.5, 0.5], shininess: 60 },
    { view: [0.3, 0.2, 4], light: [2.5, 1.5, 2, 1], attenuation: [0, 0, 0], shininess: 40 },
    {
      view: [2.2, -0.3, 3.5],
      light: [1.2, -0.5, 1.6, 1],
      attenuation: [0, 0, 1],
      shininess: 20,
      material: 'blue',
    },
    {
      view: [-1.5, 0.4, 4.5],
      light: [-3, 2.5, 1, 1],
      attenuation: [0.1, 0.5, 0],
      shininess: 80,
      material: 'green',
    },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'Medido nos dois renderizadores: o polinômio na forma de Horner, d por sqrt(dot(L, L)) e os termos somados em outra ordem não diferem em nenhum nível (0,00); cada erro conhecido põe de 4 % a 7 % dos pixels fora onde aparece, e o denominador sem piso dá NaN onde a = b = c = 0.',
      en: "Measured on both renderers: the polynomial in Horner's form, d as sqrt(dot(L, L)) and the terms summed in another order differ by no level at all (0.00); each known mistake puts 4 % to 7 % of the pixels off where it shows, and the unfloored denominator gives NaN where a = b = c = 0.",
    },
  },
  mistakes: [
    {
      id: 'ambient-attenuated',
      fragment: 'exercises/attenuation/mistake-ambient.frag',
      says: {
        pt: 'O termo ambiente também foi atenuado (o OpenGL clássico faz isso; o texto da aula, com Angel, não): longe da luz o objeto fica preto.',
        en: "The ambient term is attenuated too (classic OpenGL does that; the lecture's text, after Angel, does not): far from the light the object goes black.",
      },
      link: {
        page: 'blinn-phong',
        label: { pt: 'Atenuação por distância', en: 'Distance attenuation' },
      },
    },
    {
      id: 'unguarded',
      fragment: 'exercises/attenuation/mistake-unguarded.frag',
      says: {
        pt: 'O denominador não tem piso: com a = b = c = 0 o fator é 1/0 = infinito, e infinito vezes zero é NaN.',
        en: 'The denominator has no floor: with a = b = c = 0 the factor is 1/0 = infinity, and infinity times zero is NaN.',
      },
      link: { page: 'lab', label: { pt: 'extremos medidos', en: 'extremes measured' } },
    },
    {
      id: 'linear-quadratic',
      fragment: 'exercises/attenuation/mistake-linear.frag',
      says: {
        pt: 'O termo quadrático usa c·d em vez de c·d².',
        en: 'The quadratic term uses c·d instead of c·d².',
      },
      link: {
        page: 'blinn-phong',
        label: { pt: 'Atenuação por distância', en: 'Distance attenuation' },
      },
    },
    {
      id: 'squared-distance',
      fragment: 'exercises/attenuation/mistake-squared.frag',
      says: {
        pt: 'd² foi usado como d: dot(L, L) é o quadrado da distância; a distância é length(L).',
        en: 'd² was used as d: dot(L, L) is the squared distance; the distance is length(L).',
      },
      link: {
        page: 'blinn-phong',
        label: { pt: 'Atenuação por distância', en: 'Distance attenuation' },
      },
    },
    {
      id: 'eye-distance',
      fragment: 'exercises/attenuation/mistake-eye.frag',
      says: {
        pt: 'A distância usada é até o olho (|E|), não até a luz (|L|).',
        en: 'The distance used is to the eye (|E|), not to the light (|L|).',
      },
      link: {
        page: 'blinn-phong',
        label: { pt: 'Atenuação por distância', en: 'Distance attenuation' },
      },
    },
  ],
  alternatives: [
    {
      id: 'horner',
      fragment: 'exercises/attenuation/alt-horner.frag',
      note: "Horner's form, sqrt(dot()), the directional case by mix()",
    },
  ],
};
