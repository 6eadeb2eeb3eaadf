/**
 * 2-D textures: one from pixel data, and an image (a student's upload) put into it, with mipmaps,
 * repeat wrapping and trilinear filtering.
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ width: number, height: number, data: Uint8Array }} pixels RGBA8, row 0 at the bottom
 */
export function createTexture(gl, { width, height, data }) {
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  finish(gl);
  return { texture, width, height, dispose: () => gl.deleteTexture(texture) };
}

/**
 * Put an image into `tex` (flipped so that v = 0 is the image's bottom row, as in Shadertoy).
 * An ImageBitmap is not flipped here (WebGL ignores UNPACK_FLIP_Y_WEBGL for bitmaps): make it
 * with imageOrientation 'flipY' (app/imageCodec.js, textureBitmap).
 * @param {WebGL2RenderingContext} gl
 * @param {{ texture: WebGLTexture, width: number, height: number }} tex
 * @param {ImageBitmap|HTMLImageElement|HTMLCanvasElement} image
 */
export function setTextureImage(gl, tex, image) {
  gl.bindTexture(gl.TEXTURE_2D, tex.texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, image);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  tex.width = image.width;
  tex.height = image.height;
  finish(gl);
}

function finish(/** @type {WebGL2RenderingContext} */ gl) {
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  gl.bindTexture(gl.TEXTURE_2D, null);
}
