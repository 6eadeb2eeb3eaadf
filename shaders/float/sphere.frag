#version 300 es
// A lit sphere per pixel, no mesh (slide "Outros Buffers"): the smooth lighting the float-buffers
// page stores in RGBA8, RGBA16F and RGBA32F; its float64 twin is src/shading/analyticSphere.js
// (the same formulas, so a read-back can be measured against it). With `count` above 0, it is a
// step of the accumulation buffer rebuilt with render targets: the running mean of jittered
// frames, mean_n = mean_(n−1) + (sample − mean_(n−1)) / n, read from the previous target.
// GLSL ES 3.00 for a highp output and sampler: ES 1.00's gl_FragColor is mediump, and Mesa's
// llvmpipe then rounds every RGBA32F pixel to a half float (measured: the 32F error equalled
// the 16F one).
precision highp float;
precision highp sampler2D;

uniform vec2 resolution;   // the target's pixels
uniform vec2 jitter;       // the sample inside its pixel, in [0, 1)^2 (0.5, 0.5: the centre)
uniform float radius;
uniform vec3 lightDirection;  // unit
uniform vec3 color;
uniform vec4 terms;        // ambient, diffuse, specular, intensity
uniform float shininess;
uniform float count;       // 0: the sample alone; n > 0: the n-th step of the running mean
uniform sampler2D previous;

in vec2 ndc;
out vec4 fragColor;

vec3 radiance(vec2 p)
{
  float q = radius * radius - dot(p, p);
  if (q <= 0.0) return vec3(0.0);
  vec3 n = vec3(p, sqrt(q)) / radius;
  vec3 h = lightDirection + vec3(0.0, 0.0, 1.0);
  float hl = length(h);
  float ndl = max(0.0, dot(n, lightDirection));
  float ndh = hl > 0.0 ? max(0.0, dot(n, h) / hl) : 0.0;
  float spec = ndl > 0.0 ? terms.z * pow(ndh, shininess) : 0.0;
  return terms.w * (color * (terms.x + terms.y * ndl) + spec);
}

void main()
{
  vec2 pixel = floor(gl_FragCoord.xy) + jitter;
  float m = min(resolution.x, resolution.y);
  vec3 c = radiance((pixel * 2.0 - resolution) / m);
  if (count > 0.0) {
    vec3 mean = texture(previous, ndc * 0.5 + 0.5).rgb;
    c = mean + (c - mean) / count;
  }
  fragColor = vec4(c, 1.0);
}
