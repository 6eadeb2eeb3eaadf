/**
 * The extremes suite, listed on the lab page: each family of numerical extremes, what the tests
 * hold there, and the test that does (file and test name; tests/unit/lab.test.js checks every
 * entry names a test that exists, so the list cannot go stale). Trusted page text.
 */

/**
 * @type {ReadonlyArray<{ family: { pt: string, en: string }, holds: { pt: string, en: string },
 *   file: string, test: string }>}
 */
export const EXTREMES = Object.freeze([
  {
    family: { pt: 'polos', en: 'poles' },
    holds: {
      pt: 'a normal paramétrica é o gradiente, também onde dP/du se anula',
      en: 'the parametric normal is the gradient, also where dP/du vanishes',
    },
    file: 'tests/unit/surfaces.test.js',
    test: 'equals the normalised implicit gradient everywhere, poles included',
  },
  {
    family: { pt: 'emendas', en: 'seams' },
    holds: {
      pt: 'a emenda w = ±π fecha com expoentes minúsculos',
      en: 'the seam at w = ±π closes for tiny exponents',
    },
    file: 'tests/unit/surfaces.test.js',
    test: 'the seam at w = +-pi closes for tiny exponents',
  },
  {
    family: { pt: 'troca de ramo da garrafa de Klein', en: "the Klein bottle's branch switch" },
    holds: {
      pt: 'normais finitas e unitárias em u = π e na volta',
      en: 'finite unit normals at u = π and at the wrap',
    },
    file: 'tests/unit/surfaces.test.js',
    test: 'every normal is finite and unit, also at the branch switch u = pi and the wrap',
  },
  {
    family: {
      pt: 'expoentes de superquádricas 0,01 a 20 (o painel também)',
      en: 'superquadric exponents 0.01 to 20 (the panel too)',
    },
    holds: {
      pt: 'normais finitas e unitárias de supertoróides e superelipsóides, também onde cos w = 0 e sin w = 0 exatamente',
      en: 'finite unit normals of supertoroids and superellipsoids, also where cos w = 0 and sin w = 0 exactly',
    },
    file: 'tests/unit/surfaces.test.js',
    test: 'finite unit normals on grids that hit cos w = 0 and sin w = 0 exactly',
  },
  {
    family: { pt: 'escalas 10⁻⁶ e 10⁶', en: 'scales 1e-6 and 1e6' },
    holds: {
      pt: 'normais paramétricas e médias finitas e unitárias',
      en: 'parametric and averaged normals finite and unit',
    },
    file: 'tests/unit/surfaces.test.js',
    test: 'parametric normals stay finite and unit at scales 1e-6 and 1e6',
  },
  {
    family: {
      pt: 'triângulos de área zero, vértices isolados',
      en: 'zero-area triangles, isolated vertices',
    },
    holds: {
      pt: 'não contam na média; vértice isolado tem (0, 0, 1); sem NaN',
      en: 'they add nothing to the average; an isolated vertex gets (0, 0, 1); no NaN',
    },
    file: 'tests/unit/geometry.test.js',
    test: 'zero-area triangles contribute nothing; isolated vertices get (0, 0, 1); no NaN',
  },
  {
    family: {
      pt: 'triângulos finíssimos numa superfície fechada (o supertoróide)',
      en: 'sliver triangles on a closed surface (the supertoroid)',
    },
    holds: {
      pt: 'o fundo nunca aparece através dela',
      en: 'the background never shows through it',
    },
    file: 'tests/browser/extremes.test.js',
    test: 'supertoroid e1 = e2 = ',
  },
  {
    family: { pt: 'brilho 0 e 10⁴', en: 'shininess 0 and 1e4' },
    holds: {
      pt: 'x⁰ = 1 onde iluminado; 1 na direção do espelho, 0 fora',
      en: 'x⁰ = 1 where lit; 1 in the mirror direction, 0 off it',
    },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'shininess 10^4: 1 in the mirror direction, 0 (not NaN) off it',
  },
  {
    family: {
      pt: 'tolerância da normal, brilho 0 a 10⁶',
      en: "the normal's tolerance, shininess 0 to 1e6",
    },
    holds: {
      pt: 'inclinação 0 em s = 0, infinita abaixo de 1 (tolerância 0), √(s/e) em 10⁶; sem luzes, infinita',
      en: 'slope 0 at s = 0, infinite under 1 (tolerance 0), √(s/e) at 1e6; no lights, infinite',
    },
    file: 'tests/unit/adaptive-teapot.test.js',
    test: 'the tolerance of a shading, and the levels it asks for',
  },
  {
    family: { pt: 'n·h ≤ 0 com brilho minúsculo', en: 'n·h ≤ 0 at a tiny shininess' },
    holds: { pt: 'sem brilho especular ali (antes: 0,93)', en: 'no highlight there (it was 0.93)' },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'no highlight where n·h <= 0, however small the shininess',
  },
  {
    family: { pt: 'luz sobre o ponto', en: 'a light on the surface point' },
    holds: { pt: 'l = n, d = 0, atenuação 1/a', en: 'l = n, d = 0, attenuation 1/a' },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'light on the surface point: l = n, d = 0, attenuation 1/a',
  },
  {
    family: { pt: 'l = −v', en: 'l = −v' },
    holds: {
      pt: 'vetor médio indefinido: sem brilho, sem NaN',
      en: 'undefined half vector: no highlight, no NaN',
    },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'l = -v: no highlight, no NaN',
  },
  {
    family: { pt: 'a = b = c = 0 em d = 0', en: 'a = b = c = 0 at d = 0' },
    holds: {
      pt: 'denominador com piso, resultado finito',
      en: 'the denominator is floored, the result finite',
    },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'a = b = c = 0: the denominator is floored, result finite',
  },
  {
    family: { pt: 'luzes direcionais', en: 'directional lights' },
    holds: { pt: 'sem atenuação', en: 'no attenuation' },
    file: 'tests/unit/blinnPhong.test.js',
    test: 'directional lights are not attenuated',
  },
  {
    family: { pt: 'normal nula', en: 'a zero normal' },
    holds: {
      pt: 'voltada para o olho, no shader como na referência',
      en: 'faces the eye, in the shader as in the reference',
    },
    file: 'tests/browser/reference.test.js',
    test: 'zero normal at one vertex',
  },
  {
    family: { pt: 'NaN ou infinito vindo da URL', en: 'NaN or infinity from a URL' },
    holds: {
      pt: 'o padrão ou o limite, com mensagem; nenhum pixel NaN',
      en: 'the default or the limit, with a message; no NaN pixel',
    },
    file: 'tests/browser/site.test.js',
    test: 'a bad URL parameter gets a message and a sane value',
  },
  {
    family: {
      pt: 'valor fora do intervalo num link de vista',
      en: 'a value out of range in a view link',
    },
    holds: {
      pt: 'limitado ao intervalo do controle, com mensagem',
      en: "clamped to the control's range, with a message",
    },
    file: 'tests/browser/extremes.test.js',
    test: 'exponents 0.005 in a view link',
  },
  {
    family: { pt: 'brilho β = 10⁶', en: 'shininess β = 10⁶' },
    holds: {
      pt: 'aceito pelo painel e por um link; nenhum pixel NaN ou infinito',
      en: 'taken by the panel and a link; no NaN or infinite pixel',
    },
    file: 'tests/browser/extremes.test.js',
    test: 'shininess 10⁶ in a view link opens as asked',
  },
  {
    family: { pt: 'mediump de celular (fp16)', en: "a phone's mediump (fp16)" },
    holds: {
      pt: 'o shader emulado igual à referência arredondada',
      en: 'the emulated shader equals the rounded reference',
    },
    file: 'tests/browser/reference.test.js',
    test: 'emulated mediump (fp16), directional light, shininess 1000',
  },
]);
