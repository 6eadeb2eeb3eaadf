// The lights of the lights-and-materials pages: NUM_LIGHTS of them (a #define: exactly the
// lights in use, src/shading/features.js), their products with the material made on the CPU as
// in the lecture, and their sum (slide "Modelo Blinn-Phong": contributions of all sources add).
uniform vec4 lightPosition[NUM_LIGHTS];
uniform vec4 ambientProduct[NUM_LIGHTS];
uniform vec4 diffuseProduct[NUM_LIGHTS];
uniform vec4 specularProduct[NUM_LIGHTS];
uniform vec3 attenuation[NUM_LIGHTS];
uniform float shininess;

// USE_MAP (slide "Mapeamento de textura"): the ambient and diffuse products times the texel
// (`albedo`, a vec4 the fragment shader reads before the lights); the highlight keeps its colour.
#ifdef USE_MAP
#define ALBEDO(k) ((k) * albedo)
#else
#define ALBEDO(k) (k)
#endif

// L = light - p for a point light (w = 1), the direction itself for w = 0: no branch.
#define LIGHT(i, p) color += blinnPhongUnit(n, e, \
    lightPosition[i].xyz - p * lightPosition[i].w, \
    lightPosition[i].w, ALBEDO(ambientProduct[i]), ALBEDO(diffuseProduct[i]), \
    specularProduct[i], shininess, attenuation[i]);

// One block per light in use, with constant indices (unrolled by the preprocessor: a loop with
// a dynamic index costs SwiftShader about twice the whole shader). Needs n, e and color.
#if NUM_LIGHTS > 3
#define ALL_LIGHTS(p) LIGHT(0, p) LIGHT(1, p) LIGHT(2, p) LIGHT(3, p)
#elif NUM_LIGHTS > 2
#define ALL_LIGHTS(p) LIGHT(0, p) LIGHT(1, p) LIGHT(2, p)
#elif NUM_LIGHTS > 1
#define ALL_LIGHTS(p) LIGHT(0, p) LIGHT(1, p)
#else
#define ALL_LIGHTS(p) LIGHT(0, p)
#endif
