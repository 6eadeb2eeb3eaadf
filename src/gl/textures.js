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

/**
 * @typedef {'nearest'|'bilinear'|'trilinear'|'aniso2'|'aniso4'|'aniso8'|'aniso16'} Filter
 *   nearest: the texel; bilinear: four texels of level 0 (no mipmaps); trilinear: bilinear in
 *   the two nearest mip levels; anisoN: trilinear with up to N samples along the footprint's
 *   long axis (EXT_texture_filter_anisotropic)
 * @typedef {'repeat'|'clamp'|'mirror'} Wrap
 */

/**
 * The context's largest anisotropy, asked once: `getParameter` waits for the GPU to finish what it
 * was given (a round trip to Chromium's GPU process), so asking at every change of sampling held
 * the page for as long as the frame before it took (178 ms on texture-mapping's measurement).
 * @type {WeakMap<WebGL2RenderingContext, number>}
 */
const maxAnisotropy = new WeakMap();

/**
 * How a texture is sampled (slide "Mapeamento de textura"): its filter and wrapping. Throws when
 * an anisotropic filter is asked for and the extension is missing (the caller says so).
 * @param {WebGL2RenderingContext} gl
 * @param {{ texture: WebGLTexture }} tex
 * @param {{ filter: Filter, wrap: Wrap }} s
 */
export function setSampling(gl, tex, { filter, wrap }) {
  const aniso = filter.startsWith('aniso') ? Number(filter.slice(5)) : 1;
  const ext = gl.getExtension('EXT_texture_filter_anisotropic');
  if (aniso > 1 && !ext)
    throw new Error('EXT_texture_filter_anisotropic is not available: no anisotropic filtering');
  gl.bindTexture(gl.TEXTURE_2D, tex.texture);
  const min =
    filter === 'nearest' ? gl.NEAREST : filter === 'bilinear' ? gl.LINEAR : gl.LINEAR_MIPMAP_LINEAR;
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min);
  gl.texParameteri(
    gl.TEXTURE_2D,
    gl.TEXTURE_MAG_FILTER,
    filter === 'nearest' ? gl.NEAREST : gl.LINEAR,
  );
  const w =
    wrap === 'clamp' ? gl.CLAMP_TO_EDGE : wrap === 'mirror' ? gl.MIRRORED_REPEAT : gl.REPEAT;
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, w);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, w);
  if (ext) {
    let max = maxAnisotropy.get(gl);
    if (max === undefined) {
      max = /** @type {number} */ (gl.getParameter(ext.MAX_TEXTURE_MAX_ANISOTROPY_EXT));
      maxAnisotropy.set(gl, max);
    }
    gl.texParameterf(gl.TEXTURE_2D, ext.TEXTURE_MAX_ANISOTROPY_EXT, Math.min(aniso, max));
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
}

/**
 * A cube map from six RGBA8 faces (GL's order +X, −X, +Y, −Y, +Z, −Z), mipmapped, trilinear,
 * clamped at the edges (slide "Mapeamento de ambiente").
 * @param {WebGL2RenderingContext} gl @param {number} size @param {Uint8Array[]} faces
 */
export function createCubeTexture(gl, size, faces) {
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
  for (let f = 0; f < 6; f++)
    gl.texImage2D(
      gl.TEXTURE_CUBE_MAP_POSITIVE_X + f,
      0,
      gl.RGBA8,
      size,
      size,
      0,
      gl.RGBA,
      gl.UNSIGNED_BYTE,
      faces[f],
    );
  gl.generateMipmap(gl.TEXTURE_CUBE_MAP);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
  return {
    texture,
    width: size,
    height: size,
    cube: true,
    dispose: () => gl.deleteTexture(texture),
  };
}

/**
 * A float texture (RGBA32F) from data, bilinear where OES_texture_float_linear allows (else
 * nearest), no mipmaps; wrapping repeats in u and clamps in v (a sphere's (u, v): the seam
 * wraps, the poles do not). A height field needs more than 8 bits: its differences are taken.
 * @param {WebGL2RenderingContext} gl
 * @param {{ width: number, height: number, data: Float32Array }} pixels  RGBA, row 0 at the bottom
 */
export function createFloatTexture(gl, { width, height, data }) {
  const linear = !!gl.getExtension('OES_texture_float_linear');
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, data);
  const f = linear ? gl.LINEAR : gl.NEAREST;
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, f);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, f);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { texture, width, height, linear, dispose: () => gl.deleteTexture(texture) };
}
