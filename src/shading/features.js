/**
 * The one feature table: what a draw item asks for (its shading and features) becomes the shader
 * files, the `#define`s, the program's cache key and the mesh attributes to upload. The app's own
 * shaders (the lit pair, the environment map's, the bump map's, the unlit one) get their variants
 * from here and nowhere else, so a scene gets exactly what it asks for: one light compiles one
 * light, an unlit item reads no normals, uvs and tangents only where a feature samples them. (The
 * lecture's listings, full-screen passes and the playground are compiled as the files they are:
 * scene.programFiles.) Pure (no GL): tested in Node.
 */

/**
 * @typedef {'phong'|'gouraud'|'surface'|'unlit'|'environment'|'bump'|'onePhong'|'oneGouraud'} Shading
 *   phong, gouraud: the lights-and-materials programs (1 to 4 lights), per fragment or per vertex;
 *   surface: the geometry pages' one-light per-fragment program; unlit: one flat colour;
 *   onePhong, oneGouraud: the lecture's one-light pair as corrected (shaders/phong.*,
 *   gouraud.*: GLSL ES 1.00, the Blinn-Phong page and the shader-vs-reference test);
 *   environment: a cube map reflected (or refracted) on a surface (shaders/env/reflect.*);
 *   bump: the unit sphere's bump and displacement mapping (shaders/bump/bump.*)
 * @typedef {{ shading: Shading, lights?: number, attenuated?: boolean, doubleSided?: boolean,
 *   dense?: boolean, twoTone?: boolean, ambientAttenuated?: boolean, texture?: boolean,
 *   mediump?: boolean, patchNormals?: boolean,
 *   perVertex?: boolean, eyeSpace?: boolean, refract?: boolean, fresnel?: boolean,
 *   fresnelExact?: boolean,
 *   tangentFrame?: boolean, normalMap?: boolean, screenSpace?: boolean, displace?: boolean,
 *   bumpReference?: boolean, colorMap?: boolean, countOut?: boolean,
 *   normalOut?: boolean }} Features
 * @typedef {{ vertex: string, fragment: string, defines: Record<string, number|boolean>,
 *   attributes: string[], key: string }} ProgramSpec
 */

/**
 * The entry shaders of each shading, the defines that select it and the attributes every variant
 * of it reads. The app's lit shadings are one pair, shaders/lit.vert and lit.frag, composed from
 * chunks (chunks/lit_lights.glsl, chunks/blinn_phong.glsl); the lecture's listings stay as printed.
 * @type {Readonly<Record<Shading, { vertex: string, fragment: string,
 *   defines: Record<string, boolean>, attributes: string[] }>>}
 */
export const SHADINGS = Object.freeze({
  phong: {
    vertex: 'lit.vert',
    fragment: 'lit.frag',
    defines: { LIGHTS: true },
    attributes: ['positions', 'normals'],
  },
  gouraud: {
    vertex: 'lit.vert',
    fragment: 'lit.frag',
    defines: { LIGHTS: true, PER_VERTEX: true },
    attributes: ['positions', 'normals'],
  },
  surface: {
    vertex: 'lit.vert',
    fragment: 'lit.frag',
    defines: {},
    attributes: ['positions', 'normals'],
  },
  unlit: { vertex: 'unlit.vert', fragment: 'unlit.frag', defines: {}, attributes: ['positions'] },
  onePhong: {
    vertex: 'phong.vert',
    fragment: 'phong.frag',
    defines: {},
    attributes: ['positions', 'normals'],
  },
  oneGouraud: {
    vertex: 'gouraud.vert',
    fragment: 'gouraud.frag',
    defines: {},
    attributes: ['positions', 'normals'],
  },
  environment: {
    vertex: 'env/reflect.vert',
    fragment: 'env/reflect.frag',
    defines: {},
    attributes: ['positions', 'normals'],
  },
  bump: {
    vertex: 'bump/bump.vert',
    fragment: 'bump/bump.frag',
    defines: {},
    attributes: ['positions', 'normals', 'uvs'],
  },
});

export const MAX_LIGHTS = 4;

/** The one-colour shading's features, shared (there is one variant of it). @type {Features} */
export const UNLIT = Object.freeze({ shading: 'unlit' });

/**
 * One row per feature: the define it becomes, the shadings whose shaders implement it, the
 * attributes it adds, and what it means (the scene report shows this). `inverted`: the define is
 * set when the feature is off (NO_ATTENUATION). Asking for a feature on a shading whose shaders
 * do not implement it fails loudly.
 * @type {ReadonlyArray<{ key: keyof Features, define: string, shadings: Shading[], attributes?: string[],
 *   inverted?: boolean, count?: boolean, meaning: { pt: string, en: string } }>}
 */
export const FEATURE_TABLE = Object.freeze([
  {
    key: 'lights',
    define: 'NUM_LIGHTS',
    count: true,
    shadings: ['phong', 'gouraud'],
    meaning: { pt: 'luzes compiladas (só as ligadas)', en: 'lights compiled in (only those on)' },
  },
  {
    key: 'attenuated',
    define: 'NO_ATTENUATION',
    inverted: true,
    shadings: ['phong', 'gouraud'],
    meaning: {
      pt: 'sem atenuação por distância (nenhuma luz pontual a usa)',
      en: 'no distance attenuation (no point light uses it)',
    },
  },
  {
    key: 'ambientAttenuated',
    define: 'ATTENUATE_AMBIENT',
    shadings: ['phong', 'gouraud'],
    meaning: {
      pt: 'atenuação também no termo ambiente (OpenGL clássico)',
      en: 'attenuation on the ambient term too (classic OpenGL)',
    },
  },
  {
    key: 'doubleSided',
    define: 'DOUBLE_SIDED',
    shadings: ['phong', 'surface'],
    meaning: {
      pt: 'verso iluminado com a normal invertida',
      en: 'back faces lit with the normal turned',
    },
  },
  {
    key: 'dense',
    define: 'FRAGMENT_POSITION',
    shadings: ['phong'],
    meaning: {
      pt: 'malha densa: posição recuperada por fragmento (menos varyings)',
      en: 'dense mesh: position recovered per fragment (fewer varyings)',
    },
  },
  {
    key: 'mediump',
    define: 'EMULATE_MEDIUMP',
    // Per fragment: where a phone's fragment shader computes mediump in fp16.
    shadings: ['phong', 'onePhong'],
    meaning: {
      pt: 'mediump de celular emulado: cada passo do modelo arredondado a fp16',
      en: "a phone's mediump emulated: every step of the model rounded to fp16",
    },
  },
  {
    key: 'patchNormals',
    define: 'PATCH_NORMALS',
    // Per fragment only: the normal evaluated where the model is, from the patch's control points.
    shadings: ['phong'],
    attributes: ['patchCoords'],
    meaning: {
      pt: 'normal de cada fragmento pelo seu retalho de Bézier (dP/du × dP/dv), não interpolada',
      en: "each fragment's normal from its Bézier patch (dP/du × dP/dv), not interpolated",
    },
  },
  {
    key: 'twoTone',
    define: 'TWO_TONE',
    shadings: ['surface'],
    meaning: {
      pt: 'verso em outra cor (orientação)',
      en: 'back faces in their own colour (orientation)',
    },
  },
  {
    key: 'texture',
    define: 'USE_MAP',
    // Per fragment only: the texture modulates ambient and diffuse where the model is evaluated.
    shadings: ['phong'],
    attributes: ['uvs'],
    meaning: {
      pt: 'textura (uv): cor difusa e ambiente vezes a textura',
      en: 'texture (uv): diffuse and ambient colour times the texture',
    },
  },
  {
    key: 'perVertex',
    define: 'PER_VERTEX',
    shadings: ['environment'],
    meaning: {
      pt: 'vetores de reflexão nos vértices, interpolados (à maneira de Gouraud)',
      en: "reflection vectors at the vertices, interpolated (Gouraud's way)",
    },
  },
  {
    key: 'eyeSpace',
    define: 'EYE_SPACE',
    shadings: ['environment'],
    meaning: {
      pt: 'R em coordenadas do olho usado como direção do mundo (o engano do livro)',
      en: "R in eye space used as a world direction (the textbook's mistake)",
    },
  },
  {
    key: 'refract',
    define: 'REFRACT',
    shadings: ['environment'],
    meaning: { pt: 'só refração', en: 'refraction only' },
  },
  {
    key: 'fresnel',
    define: 'FRESNEL',
    shadings: ['environment'],
    meaning: {
      pt: 'reflexão e refração misturadas pelo fator de Fresnel (Schlick)',
      en: "reflection and refraction mixed by the Fresnel factor (Schlick's)",
    },
  },
  {
    key: 'fresnelExact',
    define: 'FRESNEL_EXACT',
    shadings: ['environment'],
    meaning: {
      pt: 'as equações de Fresnel em vez da aproximação de Schlick',
      en: "the Fresnel equations instead of Schlick's approximation",
    },
  },
  {
    key: 'tangentFrame',
    define: 'TANGENT_FRAME',
    shadings: ['bump'],
    attributes: ['tangents'],
    meaning: {
      pt: 'rugosidade no referencial tangente (tangentes da malha)',
      en: "bump in the tangent frame (the mesh's tangents)",
    },
  },
  {
    key: 'normalMap',
    define: 'NORMAL_MAP',
    shadings: ['bump'],
    attributes: ['tangents'],
    meaning: {
      pt: 'mapa de normais (tangentes MikkTSpace)',
      en: 'normal map (MikkTSpace tangents)',
    },
  },
  {
    key: 'screenSpace',
    define: 'SCREEN_SPACE',
    shadings: ['bump'],
    meaning: {
      pt: 'rugosidade pelas derivadas de tela, sem tangentes',
      en: 'bump from screen-space derivatives, no tangents',
    },
  },
  {
    key: 'displace',
    define: 'DISPLACE',
    shadings: ['bump'],
    meaning: {
      pt: 'deslocamento dos vértices pela altura',
      en: 'vertices displaced by the height',
    },
  },
  {
    key: 'bumpReference',
    define: 'REFERENCE',
    shadings: ['bump'],
    meaning: {
      pt: 'referência: a normal perturbada analítica (fórmula de Blinn, derivadas exatas)',
      en: "reference: the analytic perturbed normal (Blinn's formula, exact derivatives)",
    },
  },
  {
    key: 'colorMap',
    define: 'COLOR_MAP',
    shadings: ['bump'],
    meaning: {
      pt: 'albedo lido de uma textura (a casca)',
      en: 'albedo read from a texture (the peel)',
    },
  },
  {
    key: 'countOut',
    define: 'COUNT',
    shadings: ['bump'],
    meaning: {
      pt: 'escreve 1 por fragmento (conta quantos rodaram)',
      en: 'writes 1 a fragment (counts how many ran)',
    },
  },
  {
    key: 'normalOut',
    define: 'NORMAL_OUT',
    shadings: ['bump'],
    meaning: {
      pt: 'escreve a normal (para medir seu erro)',
      en: 'writes the normal (to measure its error)',
    },
  },
]);

/**
 * The program an item's features need: files, defines, cache key and attributes. Throws on a
 * feature the shading does not implement, and on a light count outside 1..MAX_LIGHTS.
 * @param {Features} f
 * @returns {ProgramSpec}
 */
export function programFor(f) {
  const shading = SHADINGS[f.shading];
  if (!shading) throw new Error(`unknown shading "${f.shading}"`);
  /** @type {Record<string, number|boolean>} */
  const defines = { ...shading.defines };
  const attributes = [...shading.attributes];
  for (const row of FEATURE_TABLE) {
    const v = f[row.key];
    const implemented = row.shadings.includes(f.shading);
    if (!implemented) {
      if (v) throw new Error(`feature "${row.key}" is not implemented by the ${f.shading} shaders`);
      continue;
    }
    if (row.count) {
      const n = Number(v);
      if (!Number.isInteger(n) || n < 1 || n > MAX_LIGHTS)
        throw new Error(`${row.key} must be 1..${MAX_LIGHTS}, not ${v}`);
      defines[row.define] = n;
    } else {
      defines[row.define] = row.inverted ? !v : !!v;
    }
    if (v) for (const a of row.attributes ?? []) if (!attributes.includes(a)) attributes.push(a);
  }
  return {
    vertex: shading.vertex,
    fragment: shading.fragment,
    defines,
    attributes,
    key: programKey(shading.vertex, shading.fragment, defines),
  };
}

const SHADING_NAMES = Object.keys(SHADINGS);

/**
 * The variant's number: the same for features of the same value, different for different ones
 * (the shading's index and one digit a row: a bit for a flag, three for the light count). A
 * scene finds an item's program by it on every draw, so a record changed in place draws its new
 * variant; it allocates nothing. -1 for features programFor refuses (an unknown shading, a light
 * count that is not a small integer): the caller asks programFor, which says why.
 * @param {Features} f
 */
export function featureCode(f) {
  const s = SHADING_NAMES.indexOf(f.shading);
  if (s < 0) return -1;
  let code = s;
  let scale = 8;
  for (let i = 0; i < FEATURE_TABLE.length; i++) {
    const row = FEATURE_TABLE[i];
    const v = f[row.key];
    if (row.count) {
      const n = v === undefined ? 0 : Number(v);
      if (!Number.isInteger(n) || n < 0 || n > 7) return -1;
      code += scale * n;
      scale *= 8;
    } else {
      if (v) code += scale;
      scale *= 2;
    }
  }
  return code;
}

/**
 * The cache key of a variant: its files and its sorted defines (false ones left out, as the
 * preprocessor leaves them out).
 * @param {string} vertex @param {string} fragment @param {Record<string, any>} defines
 */
export function programKey(vertex, fragment, defines) {
  const on = Object.keys(defines)
    .filter((k) => defines[k] !== false)
    .sort()
    .map((k) => (defines[k] === true ? k : `${k}=${defines[k]}`));
  return `${vertex}|${fragment}|${on.join(',')}`;
}

/** Mesh attribute names by the shaders' attribute names (program.js's fixed locations). */
const MESH_ATTRIBUTE = Object.freeze({
  vPosition: 'positions',
  vNormal: 'normals',
  vTexCoord: 'uvs',
  vTangent: 'tangents',
  vColor: 'colors',
  vPatch: 'patchCoords',
});

/**
 * The mesh attributes a linked program reads (its active attributes; the compiler drops unused
 * ones), in upload order.
 * @param {Iterable<string>} activeAttributes
 */
export function meshAttributes(activeAttributes) {
  const names = new Set();
  for (const a of activeAttributes) {
    const m = /** @type {Record<string, string>} */ (MESH_ATTRIBUTE)[a];
    if (m) names.add(m);
  }
  return ['positions', 'normals', 'uvs', 'tangents', 'colors', 'patchCoords'].filter(
    (n) => n === 'positions' || names.has(n),
  );
}
