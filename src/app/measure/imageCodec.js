/**
 * The browser's image codecs on raw frame-buffer bytes (slide "Imagens": "o conteúdo do frame
 * buffer não possui formato ... WebGL não possui funções de conversão"): the bytes a readPixels
 * gives (RGBA, one byte each, rows bottom-up) put into a 2-D canvas and encoded by the browser as
 * PNG, JPEG or WebP; a file decoded back to bytes, for the error against the raw ones. The
 * GPU is not involved: this is the browser's own conversion, which WebGL lacks.
 */

/**
 * A 2-D canvas holding `bytes` (rows bottom-up, as readPixels gives them: flipped here).
 * @param {Uint8Array} bytes @param {number} width @param {number} height
 */
export function bytesToCanvas(bytes, width, height) {
  const c = document.createElement('canvas');
  c.width = width;
  c.height = height;
  const g = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
  const img = g.createImageData(width, height);
  for (let y = 0; y < height; y++) {
    const from = (height - 1 - y) * width * 4;
    img.data.set(bytes.subarray(from, from + width * 4), y * width * 4);
  }
  g.putImageData(img, 0, 0);
  return c;
}

/**
 * Encode a canvas. Throws when the browser cannot encode `type` (it then gives a PNG instead:
 * the blob's type says which it made).
 * @param {HTMLCanvasElement} canvas @param {'image/png'|'image/jpeg'|'image/webp'} type
 * @param {number} [quality]  0 to 1, for the lossy ones
 * @returns {Promise<Blob>}
 */
export function encode(canvas, type, quality) {
  return new Promise((resolve, reject) =>
    canvas.toBlob(
      (blob) => {
        if (!blob) reject(new Error(`this browser could not encode ${type}`));
        else if (blob.type !== type)
          reject(new Error(`this browser cannot encode ${type} (it made ${blob.type})`));
        else resolve(blob);
      },
      type,
      quality,
    ),
  );
}

/**
 * An image file as an ImageBitmap with its rows flipped: a texture's row 0 is the image's bottom
 * (v = 0 at the bottom, as GL's). WebGL ignores UNPACK_FLIP_Y_WEBGL for an ImageBitmap, so the
 * flip is the bitmap's own.
 * @param {Blob} blob
 */
export function textureBitmap(blob) {
  return createImageBitmap(blob, {
    imageOrientation: 'flipY',
    colorSpaceConversion: 'none',
    premultiplyAlpha: 'none',
  });
}

/**
 * Decode an image file into a texture's ImageBitmap (textureBitmap) and into RGBA bytes, rows
 * bottom-up (to compare with the raw ones). Colour management is off, so that bytes stay bytes.
 * @param {Blob} blob
 */
export async function decode(blob) {
  const bitmap = await textureBitmap(blob);
  const c = document.createElement('canvas');
  c.width = bitmap.width;
  c.height = bitmap.height;
  const g = /** @type {CanvasRenderingContext2D} */ (
    c.getContext('2d', { willReadFrequently: true })
  );
  g.drawImage(bitmap, 0, 0);
  // The bitmap is already flipped: its first row is the image's bottom one.
  const bytes = new Uint8Array(g.getImageData(0, 0, c.width, c.height).data.buffer);
  return { bitmap, bytes, width: c.width, height: c.height };
}
