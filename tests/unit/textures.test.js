/**
 * The image files in public/ are made by the project's own script (src/tools/makeTextures.js):
 * each committed file decodes to what the script makes now.
 */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { textureFiles } from '../../src/tools/makeTextures.js';

describe('textures made by code', () => {
  it('every file in public/textures is what `npm run textures` makes', () => {
    for (const f of textureFiles()) {
      const committed = PNG.sync.read(
        readFileSync(join(import.meta.dirname, '../../public', f.path)),
      );
      const made = PNG.sync.read(f.bytes);
      expect([committed.width, committed.height], f.path).toEqual([made.width, made.height]);
      expect(Buffer.compare(committed.data, made.data), f.path).toBe(0);
    }
  });
});
