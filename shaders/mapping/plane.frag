#version 300 es
// The plane's texture lookup (slide "Mapeamento de textura"), one of three ways:
//   default      texture(): the sampler's filter (nearest, bilinear, trilinear, anisotropic);
//   REFERENCE    the box-filtered truth the filters are measured against: 16 × 16 samples of
//                level 0 (bilinear) spread over the pixel's footprint in uv (its derivatives);
//   MIP_OVERLAY  which mip level each pixel reads: λ = 0.5·log2 of the largest squared uv
//                derivative in texels (the textbook's level of detail), as colour bands.
precision highp float;
precision highp sampler2D;

uniform sampler2D map;
in vec2 uv;
out vec4 fragColor;

void main()
{
#if defined(REFERENCE)
  vec2 dx = dFdx(uv);
  vec2 dy = dFdy(uv);
  vec4 sum = vec4(0.0);
  for (int j = 0; j < 16; j++) {
    for (int i = 0; i < 16; i++) {
      vec2 o = ((float(i) + 0.5) / 16.0 - 0.5) * dx + ((float(j) + 0.5) / 16.0 - 0.5) * dy;
      sum += textureLod(map, uv + o, 0.0);
    }
  }
  fragColor = vec4(sum.rgb / 256.0, 1.0);
#elif defined(MIP_OVERLAY)
  vec2 t = uv * vec2(textureSize(map, 0));
  vec2 a = dFdx(t);
  vec2 b = dFdy(t);
  float lambda = 0.5 * log2(max(max(dot(a, a), dot(b, b)), 1e-8));
  float level = clamp(lambda, 0.0, 8.0);
  // Level 0 blue, then cyan, green, yellow, red, magenta: one band a level.
  vec3 ramp[6] = vec3[6](vec3(0.1, 0.3, 1.0), vec3(0.0, 0.9, 0.9), vec3(0.1, 0.9, 0.2),
                         vec3(1.0, 0.9, 0.1), vec3(1.0, 0.3, 0.1), vec3(0.9, 0.2, 0.9));
  int k = int(min(floor(level), 5.0));
  vec3 texel = texture(map, uv).rgb;
  fragColor = vec4(mix(texel, ramp[k], 0.6), 1.0);
#else
  fragColor = vec4(texture(map, uv).rgb, 1.0);
#endif
}
