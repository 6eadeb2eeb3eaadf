/**
 * Textures made by code, as RGBA8 pixel arrays (row 0 at the bottom, as GL reads them): pure,
 * testable in Node.
 */

/**
 * The playground's default texture: an 8 x 8 checkerboard of two greys over a uv gradient (red
 * grows with u, green with v), so orientation, wrapping and filtering all show.
 * @param {number} size  width and height in pixels (a multiple of 8)
 * @returns {Uint8Array} size * size * 4 bytes
 */
export function uvChecker(size) {
  const out = new Uint8Array(size * size * 4);
  const cell = size / 8;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = (y * size + x) * 4;
      const dark = (Math.floor(x / cell) + Math.floor(y / cell)) % 2 === 0;
      const k = dark ? 0.55 : 1;
      out[i] = Math.round((k * (255 * (x + 0.5))) / size);
      out[i + 1] = Math.round((k * (255 * (y + 0.5))) / size);
      out[i + 2] = Math.round(k * 160);
      out[i + 3] = 255;
    }
  }
  return out;
}
