/**
 * GLSL ES for the shader editor: highlighting and completion for the language WebGL compiles
 * (ES 1.00, the lecture's `attribute`/`varying` dialect, and ES 3.00), instead of CodeMirror's
 * legacy `shader` mode, which is desktop GLSL 1.x and offers names WebGL rejects (`ftransform`,
 * `texture1D`, `gl_Vertex`, `noise1`) while missing `precision`, `highp`, `texture`, `texelFetch`.
 *
 * The tables are the built-in functions and variables of the GLSL ES specifications (1.00, rev. 17,
 * section 8 and 7; 3.00, rev. 6, sections 8 and 7), one representative overload each, written as
 * in the specification (genType: float or vecN; genIType, genUType, genBType: int, uint, bool and
 * their vectors; mat: matN; vec, bvec: vecN, bvecN). `tests/browser/glsl.test.js` compiles a call
 * of every function, with arguments of those types, in each version it is listed for.
 */
import { clike } from '@codemirror/legacy-modes/mode/clike';
import { lang } from '../ui/i18n.js';

/**
 * @typedef {object} GlslFunction
 * @property {string} sig  the signature, as in the specification
 * @property {('100'|'300')[]} versions  the GLSL ES versions that have it
 * @property {'vertex'} [stage]  only in vertex shaders (ES 1.00's explicit-lod lookups)
 */

const BOTH = /** @type {('100'|'300')[]} */ (['100', '300']);
const ES3 = /** @type {('100'|'300')[]} */ (['300']);
const ES1 = /** @type {('100'|'300')[]} */ (['100']);
const stage = /** @type {'vertex'} */ ('vertex');

/** @type {GlslFunction[]} */
export const GLSL_FUNCTIONS = [
  // Angle and trigonometry
  ...['radians(genType degrees)', 'degrees(genType radians)', 'sin(genType angle)']
    .concat(['cos(genType angle)', 'tan(genType angle)', 'asin(genType x)', 'acos(genType x)'])
    .concat(['atan(genType y, genType x)'])
    .map((s) => ({ sig: `genType ${s}`, versions: BOTH })),
  ...['sinh', 'cosh', 'tanh', 'asinh', 'acosh', 'atanh'].map((f) => ({
    sig: `genType ${f}(genType x)`,
    versions: ES3,
  })),
  // Exponential
  { sig: 'genType pow(genType x, genType y)', versions: BOTH },
  ...['exp', 'log', 'exp2', 'log2', 'sqrt', 'inversesqrt'].map((f) => ({
    sig: `genType ${f}(genType x)`,
    versions: BOTH,
  })),
  // Common
  ...['abs', 'sign', 'floor', 'ceil', 'fract'].map((f) => ({
    sig: `genType ${f}(genType x)`,
    versions: BOTH,
  })),
  ...['trunc', 'round', 'roundEven'].map((f) => ({
    sig: `genType ${f}(genType x)`,
    versions: ES3,
  })),
  { sig: 'genType mod(genType x, genType y)', versions: BOTH },
  { sig: 'genType modf(genType x, out genType i)', versions: ES3 },
  { sig: 'genType min(genType x, genType y)', versions: BOTH },
  { sig: 'genType max(genType x, genType y)', versions: BOTH },
  { sig: 'genType clamp(genType x, genType minVal, genType maxVal)', versions: BOTH },
  { sig: 'genType mix(genType x, genType y, genType a)', versions: BOTH },
  { sig: 'genType step(genType edge, genType x)', versions: BOTH },
  { sig: 'genType smoothstep(genType edge0, genType edge1, genType x)', versions: BOTH },
  { sig: 'genBType isnan(genType x)', versions: ES3 },
  { sig: 'genBType isinf(genType x)', versions: ES3 },
  { sig: 'genIType floatBitsToInt(genType value)', versions: ES3 },
  { sig: 'genUType floatBitsToUint(genType value)', versions: ES3 },
  { sig: 'genType intBitsToFloat(genIType value)', versions: ES3 },
  { sig: 'genType uintBitsToFloat(genUType value)', versions: ES3 },
  // Floating-point pack and unpack
  ...['Snorm2x16', 'Unorm2x16', 'Half2x16'].flatMap((k) => [
    { sig: `uint pack${k}(vec2 v)`, versions: ES3 },
    { sig: `vec2 unpack${k}(uint p)`, versions: ES3 },
  ]),
  // Geometric
  { sig: 'float length(genType x)', versions: BOTH },
  { sig: 'float distance(genType p0, genType p1)', versions: BOTH },
  { sig: 'float dot(genType x, genType y)', versions: BOTH },
  { sig: 'vec3 cross(vec3 x, vec3 y)', versions: BOTH },
  { sig: 'genType normalize(genType x)', versions: BOTH },
  { sig: 'genType faceforward(genType N, genType I, genType Nref)', versions: BOTH },
  { sig: 'genType reflect(genType I, genType N)', versions: BOTH },
  { sig: 'genType refract(genType I, genType N, float eta)', versions: BOTH },
  // Matrix
  { sig: 'mat matrixCompMult(mat x, mat y)', versions: BOTH },
  { sig: 'mat3 outerProduct(vec3 c, vec3 r)', versions: ES3 },
  { sig: 'mat transpose(mat m)', versions: ES3 },
  { sig: 'float determinant(mat m)', versions: ES3 },
  { sig: 'mat inverse(mat m)', versions: ES3 },
  // Vector relational
  ...['lessThan', 'lessThanEqual', 'greaterThan', 'greaterThanEqual', 'equal', 'notEqual'].map(
    (f) => ({ sig: `bvec ${f}(vec x, vec y)`, versions: BOTH }),
  ),
  { sig: 'bool any(bvec x)', versions: BOTH },
  { sig: 'bool all(bvec x)', versions: BOTH },
  { sig: 'bvec not(bvec x)', versions: BOTH },
  // Texture lookup, ES 1.00
  { sig: 'vec4 texture2D(sampler2D sampler, vec2 coord)', versions: ES1 },
  { sig: 'vec4 texture2DProj(sampler2D sampler, vec3 coord)', versions: ES1 },
  { sig: 'vec4 texture2DLod(sampler2D sampler, vec2 coord, float lod)', versions: ES1, stage },
  { sig: 'vec4 texture2DProjLod(sampler2D sampler, vec3 coord, float lod)', versions: ES1, stage },
  { sig: 'vec4 textureCube(samplerCube sampler, vec3 coord)', versions: ES1 },
  { sig: 'vec4 textureCubeLod(samplerCube sampler, vec3 coord, float lod)', versions: ES1, stage },
  // Texture lookup, ES 3.00 (each also for the other sampler types; sampler2D shown)
  ...[
    'ivec2 textureSize(sampler2D sampler, int lod)',
    'vec4 texture(sampler2D sampler, vec2 P)',
    'vec4 textureProj(sampler2D sampler, vec3 P)',
    'vec4 textureLod(sampler2D sampler, vec2 P, float lod)',
    'vec4 textureOffset(sampler2D sampler, vec2 P, ivec2 offset)',
    'vec4 texelFetch(sampler2D sampler, ivec2 P, int lod)',
    'vec4 texelFetchOffset(sampler2D sampler, ivec2 P, int lod, ivec2 offset)',
    'vec4 textureProjOffset(sampler2D sampler, vec3 P, ivec2 offset)',
    'vec4 textureLodOffset(sampler2D sampler, vec2 P, float lod, ivec2 offset)',
    'vec4 textureProjLod(sampler2D sampler, vec3 P, float lod)',
    'vec4 textureProjLodOffset(sampler2D sampler, vec3 P, float lod, ivec2 offset)',
    'vec4 textureGrad(sampler2D sampler, vec2 P, vec2 dPdx, vec2 dPdy)',
    'vec4 textureGradOffset(sampler2D sampler, vec2 P, vec2 dPdx, vec2 dPdy, ivec2 offset)',
    'vec4 textureProjGrad(sampler2D sampler, vec3 P, vec2 dPdx, vec2 dPdy)',
    'vec4 textureProjGradOffset(sampler2D sampler, vec3 P, vec2 dPdx, vec2 dPdy, ivec2 offset)',
  ].map((sig) => ({ sig, versions: ES3 })),
  // Fragment processing (ES 1.00 has them only through OES_standard_derivatives)
  ...['dFdx', 'dFdy', 'fwidth'].map((f) => ({ sig: `genType ${f}(genType p)`, versions: ES3 })),
];

/** Built-in variables: name, type, stage, versions (ES 1.00 section 7; ES 3.00 section 7). */
export const GLSL_VARIABLES = /** @type {const} */ ([
  ['gl_Position', 'vec4', 'vertex', BOTH],
  ['gl_PointSize', 'float', 'vertex', BOTH],
  ['gl_VertexID', 'int', 'vertex', ES3],
  ['gl_InstanceID', 'int', 'vertex', ES3],
  ['gl_FragCoord', 'vec4', 'fragment', BOTH],
  ['gl_FrontFacing', 'bool', 'fragment', BOTH],
  ['gl_PointCoord', 'vec2', 'fragment', BOTH],
  ['gl_FragColor', 'vec4', 'fragment', ES1],
  ['gl_FragData', 'vec4[]', 'fragment', ES1],
  ['gl_FragDepth', 'float', 'fragment', ES3],
]);

const KEYWORDS_BOTH =
  'attribute const uniform varying break continue do for while if else in out inout ' +
  'lowp mediump highp precision invariant discard return struct';
const KEYWORDS_ES3 = 'layout centroid flat smooth switch case default';
const TYPES_BOTH =
  'float int bool void vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 ' +
  'sampler2D samplerCube';
const TYPES_ES3 =
  'uint uvec2 uvec3 uvec4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 ' +
  'sampler3D samplerCubeShadow sampler2DShadow sampler2DArray sampler2DArrayShadow ' +
  'isampler2D isampler3D isamplerCube isampler2DArray usampler2D usampler3D usamplerCube ' +
  'usampler2DArray';

const words = (/** @type {string} */ s) => s.split(' ');
const set = (/** @type {string[]} */ w) => Object.fromEntries(w.map((x) => [x, true]));

/** The function's name in a signature. */
export const functionName = (/** @type {string} */ sig) =>
  /** @type {string} */ (/(\w+)\(/.exec(sig)?.[1]);

const versionText = (/** @type {readonly string[]} */ v) =>
  `GLSL ES ${v.map((x) => (x === '100' ? '1.00' : '3.00')).join(', ')}`;

/** Where a built-in lives, in the page's language. */
const STAGE_TEXT = {
  pt: { vertex: 'no vertex shader', fragment: 'no fragment shader', only: 'só no vertex shader' },
  en: {
    vertex: 'in the vertex shader',
    fragment: 'in the fragment shader',
    only: 'vertex shaders only',
  },
};

/**
 * Completion options, for CodeMirror's autocompletion: functions with their signature, built-in
 * variables with their type, keywords and types; each says which ES versions (and, where it
 * matters, which shader stage) have it, in `language`.
 * @param {'pt'|'en'} [language]
 * @returns {{ label: string, type: string, detail?: string, info: string }[]}
 */
function glslCompletions(language = 'en') {
  const stages = STAGE_TEXT[language];
  /** @type {{ label: string, type: string, detail?: string, info: string }[]} */
  const out = [];
  const seen = new Set();
  for (const f of GLSL_FUNCTIONS) {
    const label = functionName(f.sig);
    if (seen.has(label)) continue;
    seen.add(label);
    const only = f.stage ? `; ${stages.only}` : '';
    out.push({ label, type: 'function', detail: f.sig, info: versionText(f.versions) + only });
  }
  for (const [label, type, stage, versions] of GLSL_VARIABLES)
    out.push({
      label,
      type: 'variable',
      detail: type,
      info: `${versionText(versions)}; ${stages[stage]}`,
    });
  for (const [list, versions] of /** @type {const} */ ([
    [KEYWORDS_BOTH, BOTH],
    [KEYWORDS_ES3, ES3],
  ]))
    for (const label of words(list))
      out.push({ label, type: 'keyword', info: versionText(versions) });
  for (const [list, versions] of /** @type {const} */ ([
    [TYPES_BOTH, BOTH],
    [TYPES_ES3, ES3],
  ]))
    for (const label of words(list)) out.push({ label, type: 'type', info: versionText(versions) });
  out.push({ label: 'true', type: 'constant', info: versionText(BOTH) });
  out.push({ label: 'false', type: 'constant', info: versionText(BOTH) });
  return out;
}

const config = {
  name: 'glsl-es',
  keywords: set(words(`${KEYWORDS_BOTH} ${KEYWORDS_ES3}`)),
  types: set(words(`${TYPES_BOTH} ${TYPES_ES3}`)),
  blockKeywords: set(words('for while do if else struct switch')),
  builtin: set([
    ...GLSL_FUNCTIONS.map((f) => functionName(f.sig)),
    ...GLSL_VARIABLES.map((v) => v[0]),
  ]),
  atoms: set(['true', 'false']),
  // A preprocessor line (#version, #define, the site's #include ...) is one token.
  hooks: {
    '#': (/** @type {{ skipToEnd: () => void }} */ stream) => {
      stream.skipToEnd();
      return 'meta';
    },
  },
  languageData: { autocomplete: glslCompletionSource },
};

/** @type {Partial<Record<'pt'|'en', ReturnType<typeof glslCompletions>>>} built once per language */
const optionsByLanguage = {};

/**
 * CodeMirror completion source: the word before the cursor, completed from the tables in the
 * page's current language.
 * @param {{ matchBefore: (re: RegExp) => { from: number, to: number } | null, explicit: boolean }} context
 */
function glslCompletionSource(context) {
  const word = context.matchBefore(/\w*/);
  if (!word || (word.from === word.to && !context.explicit)) return null;
  const l = lang();
  return {
    from: word.from,
    options: (optionsByLanguage[l] ??= glslCompletions(l)),
    validFor: /^\w*$/,
  };
}

/** The stream parser for StreamLanguage.define. */
export const glslEs = clike(config);
