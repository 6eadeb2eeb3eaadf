/**
 * Exercise "implicit-normal" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

const IMPLICIT = { pt: 'Superfícies implícitas', en: 'Implicit surfaces' };

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'implicit-normal',
  page: 'implicit',
  slide: 'Superfícies implícitas',
  slideEn: 'Implicit surfaces',
  title: { pt: 'A normal de uma superfície implícita', en: 'The normal of an implicit surface' },
  scene: 'quad',
  student: {
    vertex: 'exercises/implicit-normal/quad.vert',
    fragment: 'exercises/implicit-normal/student.frag',
  },
  files: ['exercises/implicit-normal/student.frag'],
  solution: {
    vertex: 'exercises/implicit-normal/quad.vert',
    fragment: 'exercises/implicit-normal/solution.frag',
  },
  checks: checks([
    { view: [0, 0.6, 4.2], light: [3, 3, 4, 1], shininess: 40 },
    { view: [0.9, 0.3, 4], light: [-2, 2, 3, 1], shininess: 60, material: 'blue' },
    { view: [-0.5, -0.4, 4.2], light: [-1, 1, 1, 0], shininess: 20, material: 'green' },
    { view: [1.57, 0.2, 4], light: [0, 3, 1, 1], shininess: 30 },
    { view: [3, 0.5, 4.2], light: [1, -2, -3, 1], shininess: 50, material: 'blue' },
    { view: [0.3, 1.2, 3.8], light: [2, 4, 0.5, 1], shininess: 25, material: 'green' },
    { view: [-2.2, -0.9, 4.5], light: [2, 0.5, -1, 0], shininess: 10 },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'A tolerância padrão basta, medida nos dois renderizadores (SwiftShader e llvmpipe, números iguais): diferenças centrais com h = 10⁻³ diferem de no máximo 0,04 nível, o gradiente escrito como 2(p − c) de 0,00; com h de 10⁻⁴ a 3·10⁻² o erro fica abaixo de 0,7 nível, e só com h = 10⁻⁵ o arredondamento do float chega a 26–34 níveis em 0,03 % dos pixels. Cada erro conhecido erra todas as 7 verificações, a que menos com 5,8 % dos pixels (regra da cadeia), 6,2 % (não normalizado), 6,7 % (diferenças progressivas), 8,2 % (normal da esfera), 24,8 % (sinal invertido).',
      en: "The default tolerance holds, measured on both renderers (SwiftShader and llvmpipe, the same figures): central differences with h = 10⁻³ differ by at most 0.04 levels, the gradient written as 2(p − c) by 0.00; with h from 10⁻⁴ to 3·10⁻² the error stays below 0.7 levels, and only at h = 10⁻⁵ does float rounding reach 26–34 levels on 0.03 % of the pixels. Each known mistake fails all 7 checks, the least with 5.8 % of the pixels off (chain rule), 6.2 % (not normalised), 6.7 % (forward differences), 8.2 % (sphere's normal), 24.8 % (sign reversed).",
    },
  },
  mistakes: [
    {
      id: 'inward',
      fragment: 'exercises/implicit-normal/mistake-inward.frag',
      says: {
        pt: 'O sinal do gradiente está invertido: −∇f aponta para dentro do toro (onde f < 0), e o lado voltado para a luz fica escuro.',
        en: "The gradient's sign is reversed: −∇f points into the torus (where f < 0), and the side facing the light goes dark.",
      },
      link: { page: 'implicit', label: IMPLICIT },
    },
    {
      id: 'unnormalised',
      fragment: 'exercises/implicit-normal/mistake-unnormalised.frag',
      says: {
        pt: 'O gradiente não foi normalizado: aqui |∇f| = 2r = 0,8, o difuso perde um quinto e o brilho (0,8 n·h)^β quase some; n = ∇f/|∇f|.',
        en: 'The gradient is not normalised: here |∇f| = 2r = 0.8, the diffuse term loses a fifth and the highlight (0.8 n·h)^β almost vanishes; n = ∇f/|∇f|.',
      },
      link: { page: 'implicit', label: IMPLICIT },
    },
    {
      id: 'forward-differences',
      fragment: 'exercises/implicit-normal/mistake-forward.frag',
      says: {
        pt: 'Diferenças progressivas com passo grande (h = 0,2): o erro é da ordem de h e as normais se inclinam; use o gradiente analítico ou diferenças centrais com passo pequeno.',
        en: 'Forward differences with a large step (h = 0.2): the error is of order h and the normals lean; use the analytic gradient or central differences with a small step.',
      },
      link: {
        page: 'implicit',
        label: { pt: 'o erro das diferenças finitas', en: 'the error of finite differences' },
      },
    },
    {
      id: 'sphere-normal',
      fragment: 'exercises/implicit-normal/mistake-sphere.frag',
      says: {
        pt: 'A normal da esfera, p/|p|, usada no toro: ela só vale para f = p·p − 1; derive o f do toro.',
        en: "The sphere's normal, p/|p|, used for the torus: it holds only for f = p·p − 1; differentiate the torus's f.",
      },
      link: { page: 'implicit', label: { pt: 'Vetor normal à esfera', en: 'Sphere normal' } },
    },
    {
      id: 'chain-rule',
      fragment: 'exercises/implicit-normal/mistake-chain.frag',
      says: {
        pt: 'Falta um fator da regra da cadeia: ∂f/∂x = 2(q − R) ∂q/∂x com ∂q/∂x = x/q; sem o 1/q as normais se inclinam fora do equador.',
        en: 'A chain-rule factor is missing: ∂f/∂x = 2(q − R) ∂q/∂x with ∂q/∂x = x/q; without the 1/q the normals lean away from the equator.',
      },
      link: { page: 'implicit', label: IMPLICIT },
    },
  ],
  alternatives: [
    {
      id: 'central-differences',
      fragment: 'exercises/implicit-normal/alt-central.frag',
      note: 'the gradient by central differences, h = 1e-3, normalised by division',
    },
    {
      id: 'circle',
      fragment: 'exercises/implicit-normal/alt-circle.frag',
      note: 'the gradient as 2 (p − c), c the nearest point of the centre circle',
    },
  ],
};
