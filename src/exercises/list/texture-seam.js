/**
 * Exercise "texture-seam" of the Exercício-programa (src/exercises/catalog.js has the format).
 */
import { checks } from '../checks.js';
import { TOLERANCE } from '../tolerance.js';

const DIR = 'exercises/texture-seam';
const LINK = {
  page: 'texture-mapping',
  label: { pt: 'Mapeamento de textura', en: 'Texture mapping' },
};

/** @type {import('../catalog.js').Exercise} */
export default {
  id: 'texture-seam',
  page: 'texture-mapping',
  slide: 'Mapeamento de textura',
  slideEn: 'Texture mapping',
  title: { pt: 'Coordenadas de textura e a emenda', en: 'Texture coordinates and the seam' },
  scene: 'sphere',
  lit: false,
  segments: 32,
  textures: ['map'],
  student: { vertex: `${DIR}/student.vert`, fragment: `${DIR}/student.frag` },
  files: [`${DIR}/student.vert`, `${DIR}/student.frag`],
  solution: { vertex: `${DIR}/student.vert`, fragment: `${DIR}/solution.frag` },
  // Unlit: only the view matters (the light and material are not read). The seam is the meridian
  // at world −x (yaw −π/2 faces it: c1, c4, c6, c7); the mesh's own seam is at +x (c5).
  checks: checks([
    { view: [-1.25, 0.3, 3.2], light: [0, 2, 3, 1], shininess: 40 },
    { view: [0.4, 0.25, 3.5], light: [0, 2, 3, 1], shininess: 40 },
    { view: [2.3, -0.5, 3.1], light: [0, 2, 3, 1], shininess: 40 },
    { view: [-1.9, -0.25, 2.9], light: [0, 2, 3, 1], shininess: 40 },
    { view: [1.5, 0.9, 3.4], light: [0, 2, 3, 1], shininess: 40 },
    { view: [-1.6, 1.0, 3.0], light: [0, 2, 3, 1], shininess: 40 },
    { view: [-1.45, -0.1, 4.8], light: [0, 2, 3, 1], shininess: 40 },
  ]),
  tolerance: {
    ...TOLERANCE,
    why: {
      pt: 'A tolerância padrão (3 níveis, 0,2 % = 18 dos 9216 pixels) fica abaixo da linha da emenda: sem tratá-la, as verificações de frente para a emenda têm 58 a 109 pixels errados (0,63 a 1,18 %) no SwiftShader e 65 a 142 (0,71 a 1,54 %) no llvmpipe. Soluções corretas escritas de outro jeito (a menor derivada por eixo de dois ramos de atan; a normal no lugar da posição, v por acos, a escolha por step e mix) diferem de no máximo 0,44 nível no SwiftShader e 3 no llvmpipe, sem pixel errado; os outros erros conhecidos mudam mais de 20 % dos pixels. A derivada exata pela regra da cadeia no lugar de dFdx e dFdy difere perto dos polos (até 0,59 % dos pixels, 109 níveis): por isso a tarefa pede as derivadas de tela.',
      en: 'The default tolerance (3 levels, 0.2 % = 18 of the 9216 pixels) stays below the seam’s line: left unhandled, the checks facing the seam have 58 to 109 pixels off (0.63 to 1.18 %) on SwiftShader and 65 to 142 (0.71 to 1.54 %) on llvmpipe. Correct solutions written differently (per axis the smaller derivative of two atan branches; the normal for the position, v by acos, the choice by step and mix) differ by at most 0.44 levels on SwiftShader and 3 on llvmpipe, with no pixel off; the other known mistakes move more than 20 % of the pixels. The chain rule’s exact derivative in place of dFdx and dFdy differs near the poles (up to 0.59 % of the pixels, 109 levels): hence the task asks for the screen derivatives.',
    },
  },
  mistakes: [
    {
      id: 'seam',
      fragment: `${DIR}/mistake-seam.frag`,
      says: {
        pt: 'A emenda não foi tratada: onde u salta de 1 para 0, texture() vê derivadas enormes, lê o nível mais grosso do mipmap e desenha uma linha da cor média da textura; passe a textureGrad as derivadas de um u contínuo ali.',
        en: 'The seam is not handled: where u jumps from 1 to 0, texture() sees huge derivatives, reads the coarsest mip level and draws a line of the texture’s mean colour; give textureGrad the derivatives of a u that is continuous there.',
      },
      link: LINK,
    },
    {
      id: 'swapped',
      fragment: `${DIR}/mistake-swapped.frag`,
      says: {
        pt: 'u e v estão trocados: o u da textura vai de polo a polo e o v dá a volta no equador.',
        en: 'u and v are swapped: the texture’s u runs from pole to pole and its v around the equator.',
      },
      link: LINK,
    },
    {
      id: 'v-flipped',
      fragment: `${DIR}/mistake-v-flipped.frag`,
      says: {
        pt: 'v está invertido: acos(d.z)/π vale 0 no polo norte; a tarefa pede v = ½ + asin(d.z)/π = 1 − acos(d.z)/π, 0 no polo sul.',
        en: 'v is flipped: acos(d.z)/π is 0 at the north pole; the task asks for v = ½ + asin(d.z)/π = 1 − acos(d.z)/π, 0 at the south pole.',
      },
      link: LINK,
    },
    {
      id: 'mirrored',
      fragment: `${DIR}/mistake-mirrored.frag`,
      says: {
        pt: 'Os argumentos de atan estão trocados: atan(y, x) mede o ângulo a partir do eixo x; atan(x, y) o mede a partir de y, no sentido oposto, e a textura sai espelhada.',
        en: 'atan’s arguments are swapped: atan(y, x) measures the angle from the x axis; atan(x, y) measures it from y, the other way round, and the texture comes out mirrored.',
      },
      link: LINK,
    },
    {
      id: 'half-turn',
      fragment: `${DIR}/mistake-half-turn.frag`,
      says: {
        pt: 'Falta o ½ em u = ½ + atan(y, x)/(2π): atan devolve (−π, π], u fica em (−½, ½] e a textura gira meia volta; e fract(u + ½) − ½, feito para u em [0, 1), passa a ser o próprio u: a linha da emenda volta.',
        en: 'The ½ is missing from u = ½ + atan(y, x)/(2π): atan returns (−π, π], u lies in (−½, ½] and the texture turns half a turn; and fract(u + ½) − ½, made for a u in [0, 1), becomes u itself: the seam’s line comes back.',
      },
      link: LINK,
    },
    {
      id: 'mesh-uv',
      vertex: `${DIR}/mistake-mesh-uv.vert`,
      fragment: `${DIR}/mistake-mesh-uv.frag`,
      says: {
        pt: 'Foram usadas as coordenadas de textura da própria malha (vTexCoord): a convenção dela é outra (u = 0 em +x, v = 0 no polo norte), e a textura sai meia volta girada e de cabeça para baixo; calcule (u, v) da posição, como a tarefa diz.',
        en: 'The mesh’s own texture coordinates (vTexCoord) are used: its convention is another (u = 0 at +x, v = 0 at the north pole), and the texture comes out turned half a turn and upside down; compute (u, v) from the position, as the task says.',
      },
      link: {
        page: 'parametric',
        label: { pt: 'Superfícies paramétricas', en: 'Parametric surfaces' },
      },
    },
  ],
  alternatives: [
    {
      id: 'min-derivative',
      fragment: `${DIR}/alt-min-derivative.frag`,
      note: 'per axis the smaller derivative of u and of atan(-y, -x)/(2 pi); TAU; min/max for clamp',
    },
    {
      id: 'normal-acos',
      vertex: `${DIR}/alt-normal.vert`,
      fragment: `${DIR}/alt-acos.frag`,
      note: 'the model-space normal for the position; v = 1 - acos(d.z)/pi; the choice by step/mix',
    },
  ],
};
