/**
 * The course, in the lecture's order (Aula #6: Tonalização, Parte II). Each entry is one page;
 * `load` is absent for sections not built yet, which the index lists as "coming".
 * The screenshot tests read this list: every `captures` entry of a ready page is one reference image.
 */

/**
 * @typedef {{ pt: string, en: string }} Msg
 * @typedef {{ name: string, query?: string }} Capture  query: extra URL parameters for that state
 * @typedef {{ id: string, slides: Msg, title: Msg, summary: Msg,
 *   load?: () => Promise<{ default: import('./app/host/page.js').PageModule }>,
 *   captures?: Capture[], reading?: boolean, exercise?: string }} PageEntry
 *   reading: a slide that is a reading, not a page (listed in the index, never "coming");
 *   exercise: the id of the exercise the page is (src/exercises/catalog.js)
 */
import { exercises, exercisePageId } from './exercises/catalog.js';

/**
 * Every slide title of the lecture, in its order (from the lecture's own text, its repeated
 * titles once; "Onde estão estes buffers ?" without the space before "?"). Each one belongs to
 * an entry of `pages` below, which names it in `slides.pt`; tests hold that.
 */
export const LECTURE_SLIDES = Object.freeze([
  'Triângulos',
  'Indexação de triângulos',
  'Orientação consistente',
  'Normal de um triângulo',
  'Vetor normal à esfera',
  'Superfícies implícitas',
  'Equação paramétrica da elipsóide',
  'Superfícies paramétricas',
  'Klein bottle',
  'Outros exemplos',
  'Supertoróides',
  'Modelo Blinn-Phong',
  'Atenuação por distância',
  'Especificando fontes de luz',
  'Especificando materiais',
  'Processo de tonalização',
  'Vetor normal',
  'Tonalização suave',
  'Tonalização de malhas',
  'Gouraud e Phong',
  'Comparação',
  'Shaders de tonalização por vértice',
  'Shaders de tonalização por fragmento',
  'Exemplo com teapot',
  'Buffer',
  'WebGL Frame Buffer',
  'Onde estão estes buffers?',
  'Outros Buffers',
  'Imagens',
  'Renderizar em textura',
  'Modelagem geométrica',
  'Modelando uma laranja',
  'Exemplo',
  'Três tipos de mapeamento',
  'Mapeamento de textura',
  'Mapeamento de ambiente',
  'Mapeamento de rugosidade',
  'Mapeamento no pipeline',
  'Tarefa',
]);

/** @type {PageEntry[]} */
export const pages = [
  {
    id: 'meshes',
    slides: { pt: 'Triângulos · Indexação de triângulos', en: 'Triangles · Indexed triangles' },
    title: { pt: 'Malhas indexadas', en: 'Indexed meshes' },
    summary: {
      pt: 'Lista de triângulos contra verts + tInd, e quanto cada um ocupa.',
      en: 'Triangle soup against verts + tInd, and the bytes each takes.',
    },
    load: () => import('./pages/meshes.js'),
    captures: [{ name: 'default' }],
  },
  {
    id: 'orientation',
    slides: {
      pt: 'Orientação consistente · Normal de um triângulo',
      en: 'Consistent orientation · Triangle normal',
    },
    title: { pt: 'Orientação e normal do triângulo', en: 'Orientation and the triangle normal' },
    summary: {
      pt: 'Frente e verso, reparo da orientação, e quando ela é impossível.',
      en: 'Front and back, repairing orientation, and when it cannot be done.',
    },
    load: () => import('./pages/orientation.js'),
    captures: [
      { name: 'flipped' },
      { name: 'repaired', query: 'repaired' },
      { name: 'klein', query: 'model=klein&repaired' },
    ],
  },
  {
    id: 'implicit',
    slides: {
      pt: 'Vetor normal à esfera · Superfícies implícitas',
      en: 'Sphere normal · Implicit surfaces',
    },
    title: { pt: 'Normais de superfícies implícitas', en: 'Normals of implicit surfaces' },
    summary: {
      pt: 'A normal como gradiente de f, analítico ou por diferenças.',
      en: 'The normal as the gradient of f, analytic or by differences.',
    },
    load: () => import('./pages/implicit.js'),
    captures: [
      { name: 'sphere' },
      { name: 'torus', query: 'surface=torus' },
      { name: 'superquadric', query: 'surface=superquadric' },
    ],
  },
  {
    id: 'parametric',
    slides: {
      pt: 'Equação paramétrica da elipsóide · Superfícies paramétricas · Klein bottle · Outros exemplos · Supertoróides',
      en: "The ellipsoid's parametric equation · Parametric surfaces · Klein bottle · Other examples · Supertoroids",
    },
    title: { pt: 'Normais de superfícies paramétricas', en: 'Normals of parametric surfaces' },
    summary: {
      pt: 'n = dP/du × dP/dv, nos polos, emendas e expoentes extremos.',
      en: 'n = dP/du × dP/dv, at poles, seams and extreme exponents.',
    },
    load: () => import('./pages/parametric.js'),
    captures: [
      { name: 'ellipsoid' },
      { name: 'klein', query: 'surface=klein' },
      { name: 'supertoroid-0.05', query: 'surface=supertoroid&e1=0.05&e2=0.05' },
      { name: 'supertoroid-10', query: 'surface=supertoroid&e1=10&e2=10' },
      { name: 'glyphs', query: 'surface=glyphs' },
      { name: 'ellipsoid-vectors', query: 'vectors=1&resolution=12' },
    ],
  },
  {
    id: 'blinn-phong',
    slides: {
      pt: 'Modelo Blinn-Phong · Atenuação por distância · Especificando fontes de luz · Especificando materiais · Tonalização suave',
      en: 'Blinn-Phong model · Distance attenuation · Specifying light sources · Specifying materials · Smooth shading',
    },
    title: {
      pt: 'Blinn-Phong na esfera: por vértice e por fragmento',
      en: 'Blinn-Phong on a sphere: per vertex and per fragment',
    },
    summary: {
      pt: 'Os dois pares de shaders da aula, funcionando, com luz e material editáveis.',
      en: "The lecture's two shader pairs, working, with editable light and material.",
    },
    load: () => import('./pages/blinn-phong.js'),
    captures: [
      { name: 'studio' },
      { name: 'lecture', query: 'preset=lecture' },
      { name: 'lecture-clipped', query: 'preset=lecture&clipped=1' },
    ],
  },
  {
    id: 'shading-process',
    slides: {
      pt: 'Processo de tonalização · Vetor normal',
      en: 'The shading process · The normal vector',
    },
    title: {
      pt: 'Cor por vértice: atributo ou vertex shader; uma normal por triângulo',
      en: 'Colour per vertex: attribute or vertex shader; one normal per triangle',
    },
    summary: {
      pt: 'A cor calculada na CPU e enviada como atributo, contra a luz enviada ao shader; o varying interpolado; quando os cantos de um triângulo têm a mesma cor.',
      en: "The colour computed on the CPU and sent as an attribute, against the light sent to the shader; the interpolated varying; when a triangle's corners share one colour.",
    },
    load: () => import('./pages/shading-process.js'),
    captures: [{ name: 'default' }, { name: 'local-smooth', query: 'viewer=local&normals=vertex' }],
  },
  {
    id: 'mesh-normals',
    slides: { pt: 'Tonalização de malhas', en: 'Shading meshes' },
    title: {
      pt: 'Normais por vértice: a média de Gouraud',
      en: "Vertex normals: Gouraud's average",
    },
    summary: {
      pt: 'Média das normais das faces, ponderada por área ou ângulo, e ângulo de quina.',
      en: 'Averaged face normals, area- or angle-weighted, and a crease angle.',
    },
    load: () => import('./pages/mesh-normals.js'),
    captures: [
      { name: 'default' },
      { name: 'vectors', query: 'vectors=1' },
      { name: 'cube-crease', query: 'model=cube&crease=60&vectors=1' },
    ],
  },
  {
    id: 'compare',
    slides: { pt: 'Gouraud e Phong · Comparação', en: 'Gouraud and Phong · Comparison' },
    title: { pt: 'Plana, Gouraud e Phong lado a lado', en: 'Flat, Gouraud and Phong side by side' },
    summary: {
      pt: 'Onde Gouraud perde o brilho especular, e quanto Phong custa.',
      en: 'Where Gouraud loses the highlight, and what Phong costs.',
    },
    load: () => import('./pages/compare.js'),
    captures: [{ name: 'level-3' }, { name: 'level-8', query: 'level=8' }],
  },
  {
    id: 'lecture-shaders',
    slides: {
      pt: 'Shaders de tonalização por vértice · Shaders de tonalização por fragmento',
      en: 'Per-vertex shading shaders · Per-fragment shading shaders',
    },
    title: { pt: 'Os shaders da aula, corrigidos', en: "The lecture's shaders, corrected" },
    summary: {
      pt: 'As listagens impressas, o log real do compilador, e cada correção explicada.',
      en: "The printed listings, this browser's real compile log, and each correction explained.",
    },
    load: () => import('./pages/lecture-shaders.js'),
    captures: [{ name: 'default' }],
  },
  {
    id: 'teapot',
    slides: { pt: 'Exemplo com teapot', en: 'The teapot example' },
    title: { pt: 'O bule de Utah', en: 'The Utah teapot' },
    summary: {
      pt: 'Os 32 retalhos de Bézier de Newell, luzes e materiais.',
      en: "Newell's 32 Bézier patches, lights and materials.",
    },
    load: () => import('./pages/teapot.js'),
    captures: [
      { name: 'level-4', query: 'level=4' },
      { name: 'level-16', query: 'level=16' },
      { name: 'lecture', query: 'material=lecture&lights=lecture' },
      { name: 'chrome-four-lights', query: 'material=chrome&lights=four%20colours' },
      { name: 'gouraud-averaged', query: 'shading=gouraud&normals=averaged&level=6' },
      { name: 'level-60', query: 'level=60' },
    ],
  },
  {
    id: 'buffers',
    slides: {
      pt: 'Buffer · WebGL Frame Buffer · Onde estão estes buffers?',
      en: 'Buffer · WebGL frame buffer · Where are these buffers?',
    },
    title: {
      pt: 'Buffers de cor, profundidade e estêncil',
      en: 'Colour, depth and stencil buffers',
    },
    summary: {
      pt: 'Os buffers deste navegador, a profundidade crua e linear, sua precisão medida, e o estêncil.',
      en: "This browser's buffers, depth raw and linear, its precision measured, and the stencil.",
    },
    load: () => import('./pages/buffers.js'),
    captures: [
      { name: 'default' },
      { name: 'linear-16-outline', query: 'depth=d16&view=linear&stencil=outline&near=0.05' },
    ],
  },
  {
    id: 'float-buffers',
    slides: { pt: 'Outros Buffers', en: 'Other buffers' },
    title: {
      pt: 'Buffers de 8 bits e float, e o buffer de acumulação',
      en: '8-bit and float buffers, and the accumulation buffer',
    },
    summary: {
      pt: 'RGBA8, RGBA16F e RGBA32F medidos contra uma referência float64; a acumulação que para em 8 bits.',
      en: 'RGBA8, RGBA16F and RGBA32F measured against a float64 reference; accumulation that stalls in 8 bits.',
    },
    load: () => import('./pages/float-buffers.js'),
    captures: [{ name: 'default' }, { name: 'frames-4', query: 'frames=4&gain=32' }],
  },
  {
    id: 'images',
    slides: { pt: 'Imagens', en: 'Images' },
    title: {
      pt: 'Bytes do frame buffer e formatos de imagem',
      en: 'Frame-buffer bytes and image formats',
    },
    summary: {
      pt: 'readPixels em bytes crus, codificados em PNG, JPEG e WebP e medidos; um arquivo como textura.',
      en: 'readPixels as raw bytes, encoded as PNG, JPEG and WebP and measured; a file as a texture.',
    },
    load: () => import('./pages/images.js'),
    captures: [{ name: 'default' }, { name: 'difference-q10', query: 'quality=0.1&difference=1' }],
  },
  {
    id: 'render-to-texture',
    slides: { pt: 'Renderizar em textura', en: 'Render to texture' },
    title: { pt: 'Renderizar em textura (FBOs)', en: 'Render to texture (FBOs)' },
    summary: {
      pt: 'Uma cena desenhada numa textura, processada (desfoque, Sobel) e conferida; GPGPU.',
      en: 'A scene drawn into a texture, processed (blur, Sobel) and checked; GPGPU.',
    },
    load: () => import('./pages/render-to-texture.js'),
    captures: [{ name: 'blur' }, { name: 'sobel-half', query: 'filter=sobel&format=rgba16f' }],
  },
  {
    id: 'texture-mapping',
    slides: {
      pt: 'Três tipos de mapeamento · Mapeamento de textura',
      en: 'Three kinds of mapping · Texture mapping',
    },
    title: { pt: 'Mapeamento de textura e filtragem', en: 'Texture mapping and filtering' },
    summary: {
      pt: 'Coordenadas uv em quatro objetos; filtros e envoltório medidos num plano oblíquo.',
      en: 'uv coordinates on four objects; filters and wrapping measured on an oblique plane.',
    },
    load: () => import('./pages/texture-mapping.js'),
    captures: [
      { name: 'sphere-grid' },
      { name: 'teapot-nearest', query: 'object=teapot&texture=checker&filter=nearest' },
      { name: 'cube-overlay', query: 'object=cube&texture=orange&overlay=1&wrap=mirror' },
    ],
  },
  {
    id: 'environment-mapping',
    slides: { pt: 'Mapeamento de ambiente', en: 'Environment mapping' },
    title: {
      pt: 'Mapeamento de ambiente: reflexão, refração, Fresnel',
      en: 'Environment mapping: reflection, refraction, Fresnel',
    },
    summary: {
      pt: 'Mapa cúbico no espaço do mundo, por vértice e por fragmento; Schlick contra Fresnel exato; mapa dinâmico.',
      en: 'A cube map in world space, per vertex and per fragment; Schlick against exact Fresnel; a dynamic map.',
    },
    load: () => import('./pages/environment-mapping.js'),
    captures: [
      { name: 'teapot-reflect', query: 'object=teapot' },
      { name: 'sphere-fresnel-inside', query: 'object=sphere&divisions=4&mode=exact&inside=1' },
      { name: 'eye-space', query: 'space=eye&mode=refract' },
      { name: 'dynamic', query: 'object=sphere&divisions=16&environment=dynamic&orbit=60' },
    ],
  },
  {
    id: 'bump-mapping',
    slides: { pt: 'Mapeamento de rugosidade', en: 'Bump mapping' },
    title: {
      pt: 'Rugosidade e deslocamento',
      en: 'Bump and displacement mapping',
    },
    summary: {
      pt: 'Normal perturbada no referencial tangente e por derivadas em tela, medida; o deslocamento muda a silhueta.',
      en: 'The normal tilted in the tangent frame and from screen derivatives, measured; displacement moves the silhouette.',
    },
    load: () => import('./pages/bump-mapping.js'),
    captures: [{ name: 'default' }, { name: 'high', query: 'amplitude=0.08&divisions=64' }],
  },
  {
    id: 'orange',
    slides: {
      pt: 'Modelagem geométrica · Modelando uma laranja · Exemplo · Mapeamento no pipeline',
      en: 'Geometric modelling · Modelling an orange · Example · Mapping in the pipeline',
    },
    title: { pt: 'Modelando uma laranja', en: 'Modelling an orange' },
    summary: {
      pt: 'Esfera, textura, rugosidade, deslocamento; quantos triângulos a geometria precisaria.',
      en: 'Sphere, texture, bump, displacement; how many triangles geometry would need.',
    },
    load: () => import('./pages/orange.js'),
    captures: [{ name: 'default' }, { name: 'coarse-deep', query: 'divisions=24&amplitude=0.03' }],
  },
  {
    id: 'reading',
    slides: { pt: 'Tarefa', en: 'Assignment' },
    title: { pt: 'Tarefa: leitura', en: 'Assignment: reading' },
    summary: {
      pt: 'Shirley e Marschner, Fundamentals of Computer Graphics, 3ª ed., CRC Press, 2010: capítulos 2 a 4.',
      en: 'Shirley and Marschner, Fundamentals of Computer Graphics, 3rd ed., CRC Press, 2010: chapters 2 to 4.',
    },
    reading: true,
  },
  {
    id: 'lab',
    // Beyond the lecture, as the playground: the cost of every knob against its error.
    slides: { pt: 'nenhum: um laboratório além da aula', en: 'none: a lab beyond the lecture' },
    title: { pt: 'Laboratório: velocidade contra precisão', en: 'Lab: speed against accuracy' },
    summary: {
      pt: 'Tesselação e tonalização: tempo, bytes e erro contra uma referência superamostrada; a fronteira de Pareto e o padrão do site.',
      en: "Tessellation and shading: time, bytes and error against a supersampled reference; the Pareto front and the site's default.",
    },
    load: () => import('./pages/lab.js'),
    captures: [{ name: 'default' }, { name: 'gouraud-8', query: 'shading=gouraud&level=8' }],
  },
  {
    id: 'playground',
    // The lecture has no such slide: a lab beyond it, named as such.
    slides: { pt: 'nenhum: um laboratório além da aula', en: 'none: a lab beyond the lecture' },
    title: { pt: 'Playground de fragment shaders', en: 'Fragment shader playground' },
    summary: {
      pt: 'Um shader em tela cheia, nos estilos The Book of Shaders e Shadertoy.',
      en: 'A full-screen shader, in The Book of Shaders and Shadertoy styles.',
    },
    load: () => import('./pages/playground.js'),
    captures: [{ name: 'book-of-shaders' }, { name: 'shadertoy', query: 'example=shadertoy' }],
  },
];

/**
 * The Exercício-programa (the lecture's "Tarefa"): one page an exercise, in the lecture's order,
 * each naming the slide it practises. One module draws them all (src/exercises/page.js).
 * @type {PageEntry[]}
 */
export const exercisePages = exercises.map((e) => ({
  id: exercisePageId(e.id),
  slides: { pt: `Exercício-programa I · ${e.slide}`, en: `Programming exercise I · ${e.slideEn}` },
  title: { pt: `Exercício: ${e.title.pt}`, en: `Exercise: ${e.title.en}` },
  summary: {
    pt: `Pratica o slide “${e.slide}”; verificado aqui mesmo, com verificações ocultas.`,
    en: `Practises the slide “${e.slideEn}”; checked right here, with hidden checks.`,
  },
  load: () => import('./exercises/page.js'),
  captures: [{ name: 'default' }],
  exercise: e.id,
}));

/** @param {string|null} id */
export function findPage(id) {
  return pages.find((p) => p.id === id) ?? exercisePages.find((p) => p.id === id) ?? null;
}

/** Ready pages: the ones with a module, the exercises after the lecture's. */
export function readyPages() {
  return [...pages, ...exercisePages].filter((p) => p.load);
}

/** The exercises that practise what a page teaches. @param {string} pageId */
export function exercisesFor(pageId) {
  return exercises.filter((e) => e.page === pageId);
}
