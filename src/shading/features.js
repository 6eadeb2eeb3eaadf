/**
 * The one feature table: what a draw item asks for (its shading and features) becomes the shader
 * files, the `#define`s, the program's cache key and the mesh attributes to upload. Nothing else
 * decides which variant compiles, so a scene gets exactly what it asks for: one light compiles one
 * light, an unlit item reads no normals, uvs and tangents only where a feature samples them.
 * Pure (no GL): tested in Node.
 */

/**
 * @typedef {'phong'|'gouraud'|'surface'|'unlit'} Shading
 *   phong, gouraud: the lights-and-materials programs (1 to 4 lights), per fragment or per vertex;
 *   surface: the geometry pages' one-light per-fragment program; unlit: one flat colour
 * @typedef {{ shading: Shading, lights?: number, attenuated?: boolean, doubleSided?: boolean,
 *   dense?: boolean, twoTone?: boolean, ambientAttenuated?: boolean, texture?: boolean,
 *   environment?: boolean, bump?: boolean, mediump?: boolean,
 *   patchNormals?: boolean }} Features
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
});

export const MAX_LIGHTS = 4;

/** The one-colour shading's features, shared (there is one variant of it). @type {Features} */
export const UNLIT = Object.freeze({ shading: 'unlit' });

/**
 * One row per feature: the define it becomes, the shadings whose shaders implement it, the
 * attributes it adds, and what it means (the scene report shows this). `inverted`: the define is
 * set when the feature is off (NO_ATTENUATION). A feature whose `shadings` is empty is reserved:
 * asking for it fails loudly until the pages that need it bring its shader chunk.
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
    shadings: ['phong'],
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
    key: 'environment',
    define: 'USE_ENVMAP',
    shadings: [],
    meaning: { pt: 'mapa de ambiente', en: 'environment map' },
  },
  {
    key: 'bump',
    define: 'USE_BUMPMAP',
    shadings: [],
    attributes: ['uvs', 'tangents'],
    meaning: { pt: 'mapa de rugosidade (tangentes)', en: 'bump map (tangents)' },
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
export const MESH_ATTRIBUTE = Object.freeze({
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
