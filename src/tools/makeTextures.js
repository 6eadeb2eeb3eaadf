/**
 * Makes the image files in public/textures/ from code (no downloaded photos): `npm run textures`.
 * - uv-grid.png: the uv checker of shading/patterns.js (256 × 256; red grows with u, green with
 *   v, an 8 × 8 checkerboard), the image file the images page loads as a texture (slide
 *   "Imagens": "WebGL ... entende estes formatos para utilização como texturas").
 * tests/unit/textures.test.js checks that the committed files are what this script makes.
 */
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { uvChecker } from '../shading/patterns.js';

const UV_GRID_SIZE = 256;

/** RGBA rows bottom-up (a texture's) to a PNG file's bytes (rows top-down). */
function encodePng(
  /** @type {Uint8Array} */ bottomUp,
  /** @type {number} */ width,
  /** @type {number} */ height,
) {
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) {
    const from = (height - 1 - y) * width * 4;
    png.data.set(bottomUp.subarray(from, from + width * 4), y * width * 4);
  }
  return PNG.sync.write(png);
}

/** The files this script writes: path below public/ and bytes. */
export function textureFiles() {
  return [
    {
      path: 'textures/uv-grid.png',
      bytes: encodePng(uvChecker(UV_GRID_SIZE), UV_GRID_SIZE, UV_GRID_SIZE),
    },
  ];
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const root = join(import.meta.dirname, '../../public');
  for (const f of textureFiles()) {
    mkdirSync(join(root, f.path, '..'), { recursive: true });
    writeFileSync(join(root, f.path), f.bytes);
    console.log(`wrote public/${f.path} (${f.bytes.length} bytes)`);
  }
}
