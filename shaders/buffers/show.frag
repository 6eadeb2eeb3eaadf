// A render target on screen (slides "Buffer", "Onde estão estes buffers?", "Outros Buffers"):
// its colour (times a gain), or its depth: raw (the window depth w in [0, 1] as stored, shown
// from black at w = range.x to white at w = range.y: [0, 1] as stored, or a narrower range
// stretched, still linear in w), or linearised back to the eye distance
// d = n f / (f − w (f − n)) and shown between two distances (black at range.x, white at range.y).
precision highp float;

uniform sampler2D image;
uniform sampler2D other;  // mode 3: the image the difference is taken against
uniform int mode;         // 0: colour, 1: raw depth, 2: linearised depth, 3: |image − other|
uniform vec2 clipPlanes;  // near, far
uniform vec2 range;       // the raw w, or the linearised distances, shown as black and white
uniform float gain;       // colour: shown times this (a dim image's levels made visible)

varying vec2 ndc;

void main()
{
  vec4 c = texture2D(image, ndc * 0.5 + 0.5);
  if (mode == 3) {
    vec3 d = abs(c.rgb - texture2D(other, ndc * 0.5 + 0.5).rgb);
    gl_FragColor = vec4(clamp(d * gain, 0.0, 1.0), 1.0);
    return;
  }
  if (mode == 0) {
    gl_FragColor = vec4(clamp(c.rgb * gain, 0.0, 1.0), 1.0);
    return;
  }
  float w = c.r;
  // range.y > range.x (the page keeps them apart).
  if (mode == 1) {
    gl_FragColor = vec4(vec3(clamp((w - range.x) / (range.y - range.x), 0.0, 1.0)), 1.0);
    return;
  }
  float n = clipPlanes.x;
  float f = clipPlanes.y;
  // w in [0, 1] and n < f: the denominator is at least n > 0.
  float d = n * f / (f - w * (f - n));
  gl_FragColor = vec4(vec3(clamp((d - range.x) / (range.y - range.x), 0.0, 1.0)), 1.0);
}
