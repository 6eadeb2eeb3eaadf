/**
 * Exercise "triangle-normal" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

const DIR = 'exercises/triangle-normal';
const SOLUTION_FRAG = `${DIR}/solution.frag`;
const ORIENTATION = {
  page: 'orientation',
  label: { pt: 'Orientação e normal do triângulo', en: 'Orientation and the triangle normal' },
};

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'triangle-normal',
  page: 'orientation',
  slide: 'Normal de um triângulo',
  slideEn: 'Triangle normal',
  title: { pt: 'Normal de um triângulo', en: 'The triangle normal' },
  scene: 'corners',
  segments: 12,
  student: { vertex: `${DIR}/student.vert`, fragment: `${DIR}/student.frag` },
  files: [`${DIR}/student.vert`, `${DIR}/student.frag`],
  lesson: `${DIR}/student.vert`,
  solution: { vertex: `${DIR}/solution.vert`, fragment: SOLUTION_FRAG },
  checks: checks([
    { view: [0, 0.3, 4], light: [3, 3, 4, 1], shininess: 40 },
    { view: [0.8, 0.2, 3.5], light: [-1, 1, 1, 0], shininess: 40 },
    { view: [-0.6, -0.4, 4], light: [0, 2, 3, 1], shininess: 40, material: 'blue' },
    // Hidden: the north pole's fan from above, the south one from below under a directional
    // light, and a light behind the sphere seen from the side (only a rim lit).
    { view: [0.4, 1.2, 3.8], light: [1, 3, 0.5, 1], shininess: 40 },
    { view: [2.5, -1, 4], light: [-2, -2, 1, 0], shininess: 40, material: 'green' },
    { view: [3.1, 0.1, 4.2], light: [-1.5, 0.5, -2, 1], shininess: 40 },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'A tolerância padrão basta: as três soluções corretas escritas de outro jeito (a ordem cíclica p1, p2, p0 normalizada antes da normalMatrix, o produto das arestas no espaço do olho, a normal sem flat normalizada no fragmento) diferem da solução em menos de 0,005 nível nos dois renderizadores (SwiftShader e llvmpipe: 0,00 nível, 0 % dos pixels); cada erro conhecido erra ao menos 15,7 % dos pixels na verificação em que menos erra (invertida 25,7 %, não normalizada 15,7 %, cross(p1, p2) 18,6 %, espaço do modelo 15,7 %, lisa 15,8 %), mais de 70 vezes os 0,2 % permitidos.',
      en: 'The default tolerance is enough: the three correct solutions written differently (the cyclic order p1, p2, p0 made unit before the normal matrix, the edges crossed in eye coordinates, the normal without flat made unit in the fragment) differ from the solution by under 0.005 levels on both renderers (SwiftShader and llvmpipe: 0.00 levels, 0 % of pixels); every known mistake is off on at least 15.7 % of the pixels in its least-wrong check (reversed 25.7 %, not unit 15.7 %, cross(p1, p2) 18.6 %, model space 15.7 %, smooth 15.8 %), over 70 times the 0.2 % allowed.',
    },
  },
  mistakes: [
    {
      id: 'reversed',
      vertex: `${DIR}/mistake-reversed.vert`,
      fragment: SOLUTION_FRAG,
      says: {
        pt: 'O produto vetorial está invertido: com os cantos na ordem guardada (anti-horária vista de fora), (p2 − p0) × (p1 − p0) aponta para dentro, e o lado voltado para a luz fica escuro.',
        en: 'The cross product is reversed: with the corners in stored order (counter-clockwise seen from outside), (p2 − p0) × (p1 − p0) points inwards, and the side facing the light goes dark.',
      },
      link: ORIENTATION,
    },
    {
      id: 'unnormalised',
      vertex: `${DIR}/mistake-unnormalised.vert`,
      fragment: SOLUTION_FRAG,
      says: {
        pt: 'A normal não foi normalizada: o comprimento do produto vetorial é o dobro da área do triângulo, e o termo difuso encolhe junto.',
        en: "The normal is not made unit: the cross product's length is twice the triangle's area, and the diffuse term shrinks with it.",
      },
      link: ORIENTATION,
    },
    {
      id: 'no-differences',
      vertex: `${DIR}/mistake-no-differences.vert`,
      fragment: SOLUTION_FRAG,
      says: {
        pt: 'cross(p1, p2) cruza as posições, não as arestas: a normal do triângulo é (p1 − p0) × (p2 − p0).',
        en: "cross(p1, p2) crosses the positions, not the edges: the triangle's normal is (p1 − p0) × (p2 − p0).",
      },
      link: ORIENTATION,
    },
    {
      id: 'model-space',
      vertex: `${DIR}/mistake-model-space.vert`,
      fragment: SOLUTION_FRAG,
      says: {
        pt: 'A normal ficou em coordenadas do modelo (sem normalMatrix) e a luz está nas do olho: l·n mistura dois referenciais.',
        en: 'The normal is left in model coordinates (no normalMatrix) while the light is in eye coordinates: l·n mixes two frames.',
      },
      link: {
        page: 'lecture-shaders',
        label: { pt: 'os shaders da aula, corrigidos', en: "the lecture's shaders, corrected" },
      },
    },
    {
      id: 'smooth',
      vertex: `${DIR}/mistake-smooth.vert`,
      fragment: `${DIR}/mistake-smooth.frag`,
      says: {
        pt: 'A normal usada é a do vértice (a sua posição na esfera unitária), interpolada: a esfera sai lisa, não facetada; a normal da face vem dos três cantos.',
        en: "The normal used is the vertex's (its position on the unit sphere), interpolated: the sphere comes out smooth, not faceted; the face's normal comes from its three corners.",
      },
      link: {
        page: 'mesh-normals',
        label: { pt: 'Normais por vértice e de face', en: 'Vertex and face normals' },
      },
    },
  ],
  alternatives: [
    {
      id: 'cyclic',
      vertex: `${DIR}/alt-cyclic.vert`,
      note: 'cross(p2 - p1, p0 - p1), made unit (inversesqrt) before the normal matrix',
    },
    {
      id: 'eye-space',
      vertex: `${DIR}/alt-eye.vert`,
      note: 'the corners taken to eye coordinates first, the edges crossed there',
    },
    {
      id: 'unflat',
      vertex: `${DIR}/alt-unflat.vert`,
      fragment: `${DIR}/alt-unflat.frag`,
      note: 'not flat (the three corners agree), made unit in the fragment, terms in another order',
    },
  ],
};
