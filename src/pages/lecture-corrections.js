/**
 * Each slip in the lecture's shader listings and its correction, in one or two sentences.
 * (Trusted page text: it may hold markup.)
 */
export const CORRECTIONS = [
  {
    pt: '<code>modelViewMatrix * vPosition.xyz</code> multiplica uma <code>mat4</code> por um <code>vec3</code>, o que não existe em GLSL: o certo é <code>(modelViewMatrix * vPosition).xyz</code>.',
    en: '<code>modelViewMatrix * vPosition.xyz</code> multiplies a <code>mat4</code> by a <code>vec3</code>, which GLSL does not define: write <code>(modelViewMatrix * vPosition).xyz</code>.',
  },
  {
    pt: '<code>Vec4</code> não é um tipo: GLSL diferencia maiúsculas, o tipo é <code>vec4</code>.',
    en: '<code>Vec4</code> is not a type: GLSL is case-sensitive, the type is <code>vec4</code>.',
  },
  {
    pt: '<code>AmbientProduct</code>, <code>DiffuseProduct</code>, <code>SpecularProduct</code> e <code>Shininess</code> não foram declarados; os uniformes declarados são <code>ambientProduct</code>, <code>diffuseProduct</code>, <code>specularProduct</code>, <code>shininess</code>.',
    en: '<code>AmbientProduct</code>, <code>DiffuseProduct</code>, <code>SpecularProduct</code> and <code>Shininess</code> are undeclared; the declared uniforms are <code>ambientProduct</code>, <code>diffuseProduct</code>, <code>specularProduct</code>, <code>shininess</code>.',
  },
  {
    pt: 'No shader por vértice falta <code>void main() {</code> (escondido pelo “...” do slide); no de fragmento, sobra um <code>;</code> depois de <code>main</code>.',
    en: 'The per-vertex listing lacks <code>void main() {</code> (hidden by the slide\'s "..."); the per-fragment vertex shader has a stray <code>;</code> after <code>main</code>.',
  },
  {
    pt: '<code>L = normalize(pos - light)</code> aponta da luz para a superfície e <code>E = normalize(pos)</code> do olho para a superfície; o modelo precisa de superfície→luz (<code>light - pos</code>) e superfície→olho (<code>-pos</code>). Com os dois invertidos, o lado iluminado fica escuro.',
    en: '<code>L = normalize(pos - light)</code> points from the light to the surface and <code>E = normalize(pos)</code> from the eye to the surface; the model needs surface→light (<code>light - pos</code>) and surface→eye (<code>-pos</code>). With both reversed, the lit side goes dark.',
  },
  {
    pt: 'A normal não se transforma pela model-view, e sim pela matriz normal (inversa transposta da parte 3×3); além disso, <code>vNormal</code> vindo com 3 componentes tem <code>w = 1</code>, e a translação da model-view entra na normal.',
    en: "Normals transform by the normal matrix (the inverse transpose of the upper 3×3), not the model-view; and a 3-component <code>vNormal</code> arrives with <code>w = 1</code>, so the model-view's translation leaks into the normal.",
  },
  {
    pt: 'O termo especular não é cortado onde <code>dot(L, N) &lt; 0</code>: aparece brilho no lado não iluminado. O corrigido usa <code>Ks = 0</code> ali.',
    en: 'The specular term is not cut where <code>dot(L, N) &lt; 0</code>: a highlight shows on the unlit side. The corrected shader sets <code>Ks = 0</code> there.',
  },
  {
    pt: 'O shader de fragmento não renormaliza <code>N</code>, <code>L</code>, <code>E</code> interpolados (vetores unitários interpolados ficam mais curtos). O corrigido passa <code>L = light - pos</code> e <code>E = -pos</code> sem normalizar (funções afins, interpoladas exatamente) e normaliza por fragmento.',
    en: 'The fragment shader does not renormalise the interpolated <code>N</code>, <code>L</code>, <code>E</code> (interpolated unit vectors are shorter). The corrected one passes <code>L = light - pos</code> and <code>E = -pos</code> unnormalised (affine, so interpolated exactly) and normalises per fragment.',
  },
  {
    pt: '<code>precision mediump</code> não basta para iluminação (expoentes, posições): usamos <code>highp</code>. Este navegador calcula mediump em fp32, então o erro não aparece aqui, mas aparece em celulares.',
    en: '<code>precision mediump</code> is not enough for lighting (exponents, positions): we use <code>highp</code>. This browser computes mediump in fp32, so the error does not show here, but it does on phones.',
  },
  {
    pt: 'Não é um erro, mas depende da leitura. A normal do slide, <code>(p2 − p0) × (p1 − p0)</code>: se p0, p1, p2 são os vértices <code>verts[0..2]</code> das tabelas do slide, cujo primeiro triângulo é guardado <code>tInd[0] = 0, 2, 1</code> (anti-horário visto de fora), ela é a normal externa desse triângulo. Se p0, p1, p2 são os cantos na ordem guardada, ela aponta para dentro, e a externa é <code>(p1 − p0) × (p2 − p0)</code>. O código deste site usa a segunda leitura.',
    en: "Not a slip, but it depends on the reading. The slide's normal <code>(p2 − p0) × (p1 − p0)</code>: if p0, p1, p2 are the vertices <code>verts[0..2]</code> of the slide's tables, whose first triangle is stored <code>tInd[0] = 0, 2, 1</code> (counter-clockwise from outside), it is that triangle's outward normal. If p0, p1, p2 are the corners in stored order, it points inwards, and the outward one is <code>(p1 − p0) × (p2 − p0)</code>. This site's code uses the second reading.",
  },
  {
    pt: 'Guardas contra NaN: vetores nulos, luz sobre a superfície, <code>l = −v</code>, <code>pow(0, 0)</code> e a = b = c = 0 têm resultados definidos (veja o trecho incluído).',
    en: 'NaN guards: zero vectors, a light on the surface, <code>l = −v</code>, <code>pow(0, 0)</code> and a = b = c = 0 have defined results (see the included chunk).',
  },
];
