import { describe, it, expect } from 'vitest';
import {
  programFor,
  programKey,
  featureCode,
  meshAttributes,
  FEATURE_TABLE,
  SHADINGS,
} from '../../src/shading/features.js';

describe('the feature table', () => {
  it('one light compiles one light; only the features asked for are defined', () => {
    const p = programFor({ shading: 'phong', lights: 1, attenuated: false });
    expect(p.vertex).toBe('lit.vert');
    expect(p.fragment).toBe('lit.frag');
    expect(p.defines).toEqual({
      LIGHTS: true,
      NUM_LIGHTS: 1,
      NO_ATTENUATION: true,
      ATTENUATE_AMBIENT: false,
      DOUBLE_SIDED: false,
      FRAGMENT_POSITION: false,
      EMULATE_MEDIUMP: false,
      PATCH_NORMALS: false,
      USE_MAP: false,
    });
    expect(p.key).toBe('lit.vert|lit.frag|LIGHTS,NO_ATTENUATION,NUM_LIGHTS=1');
    // The patch's own normal per fragment: per fragment only, and it reads (u, v, patch).
    const pn = programFor({ shading: 'phong', lights: 1, attenuated: false, patchNormals: true });
    expect([pn.defines.PATCH_NORMALS, pn.attributes]).toEqual([
      true,
      ['positions', 'normals', 'patchCoords'],
    ]);
    expect(() => programFor({ shading: 'gouraud', lights: 1, patchNormals: true })).toThrow();
    expect(meshAttributes(['vPosition', 'vPatch'])).toEqual(['positions', 'patchCoords']);
    // A phone's mediump, emulated: per fragment only.
    const h = programFor({ shading: 'phong', lights: 1, attenuated: false, mediump: true });
    expect(h.defines.EMULATE_MEDIUMP).toBe(true);
    expect(h.key).toBe('lit.vert|lit.frag|EMULATE_MEDIUMP,LIGHTS,NO_ATTENUATION,NUM_LIGHTS=1');
    expect(() => programFor({ shading: 'gouraud', lights: 1, mediump: true })).toThrow();
    expect(programFor({ shading: 'phong', lights: 3, attenuated: true }).defines.NUM_LIGHTS).toBe(
      3,
    );
  });

  it('per vertex has no per-fragment features; asking for one fails loudly', () => {
    const g = programFor({ shading: 'gouraud', lights: 2, attenuated: true });
    expect(g.defines).toEqual({
      LIGHTS: true,
      PER_VERTEX: true,
      NUM_LIGHTS: 2,
      NO_ATTENUATION: false,
      ATTENUATE_AMBIENT: false,
    });
    expect(
      programFor({ shading: 'gouraud', lights: 1, attenuated: true, ambientAttenuated: true })
        .defines.ATTENUATE_AMBIENT,
    ).toBe(true);
    // The geometry pages' one-light variant is the same pair without LIGHTS.
    expect(programFor({ shading: 'surface', twoTone: true }).key).toBe(
      'lit.vert|lit.frag|TWO_TONE',
    );
    expect(() => programFor({ shading: 'gouraud', lights: 1, doubleSided: true })).toThrow(
      /doubleSided.*gouraud/,
    );
    expect(() => programFor({ shading: 'surface', texture: true })).toThrow(/texture/);
    expect(() => programFor({ shading: 'gouraud', lights: 1, texture: true })).toThrow(/texture/);
    // A texture on the per-fragment shading: USE_MAP and the uvs, nothing else.
    const t = programFor({ shading: 'phong', lights: 1, texture: true });
    expect(t.defines.USE_MAP).toBe(true);
    expect(t.attributes).toEqual(['positions', 'normals', 'uvs']);
    expect(() => programFor({ shading: 'phong', lights: 1, eyeSpace: true })).toThrow(/eyeSpace/);
  });

  it('light counts outside 1..4 and unknown shadings are refused', () => {
    expect(() => programFor({ shading: 'phong', lights: 0 })).toThrow(/1\.\.4/);
    expect(() => programFor({ shading: 'phong', lights: 5 })).toThrow(/1\.\.4/);
    expect(() => programFor({ shading: 'phong', lights: 1.5 })).toThrow();
    expect(() => programFor(/** @type {any} */ ({ shading: 'toon' }))).toThrow(/unknown shading/);
  });

  it('attributes: unlit reads positions only, lit ones normals too', () => {
    expect(programFor({ shading: 'unlit' }).attributes).toEqual(['positions']);
    expect(programFor({ shading: 'surface', twoTone: true }).attributes).toEqual([
      'positions',
      'normals',
    ]);
    // A feature that reads the tangent frame adds the tangents to the bump shading's uvs.
    expect(programFor({ shading: 'bump', tangentFrame: true }).attributes).toEqual([
      'positions',
      'normals',
      'uvs',
      'tangents',
    ]);
    expect(programFor({ shading: 'bump', screenSpace: true }).attributes).toEqual([
      'positions',
      'normals',
      'uvs',
    ]);
  });

  it('the cache key is the files and the sorted defines that are on', () => {
    const a = programKey('a.vert', 'b.frag', { B: true, A: 2, C: false });
    const b = programKey('a.vert', 'b.frag', { A: 2, C: false, B: true });
    expect(a).toBe(b);
    expect(a).toBe('a.vert|b.frag|A=2,B');
    // Distinct feature sets never share a key.
    const keys = new Set();
    for (const shading of /** @type {const} */ (['phong', 'gouraud']))
      for (let lights = 1; lights <= 4; lights++)
        for (const attenuated of [false, true])
          keys.add(programFor({ shading, lights, attenuated }).key);
    expect(keys.size).toBe(16);
  });

  it("the mesh attributes of a program come from its active attributes (the compiler's list)", () => {
    expect(meshAttributes(['vPosition'])).toEqual(['positions']);
    expect(meshAttributes(['vNormal', 'vPosition'])).toEqual(['positions', 'normals']);
    expect(meshAttributes(['vTangent', 'vTexCoord', 'vPosition'])).toEqual([
      'positions',
      'uvs',
      'tangents',
    ]);
    // Positions always: a program that reads none still needs a vertex count.
    expect(meshAttributes([])).toEqual(['positions']);
    expect(Object.keys(SHADINGS)).toEqual([
      'phong',
      'gouraud',
      'surface',
      'unlit',
      'onePhong',
      'oneGouraud',
      'environment',
      'bump',
    ]);
  });

  it('the mapping pages and the lecture pair: their variants are rows of the table', () => {
    // The defines the environment, bump and orange pages once wrote by hand, now from rows.
    expect(
      programFor({ shading: 'environment', perVertex: true, fresnel: true, fresnelExact: true })
        .key,
    ).toBe('env/reflect.vert|env/reflect.frag|FRESNEL,FRESNEL_EXACT,PER_VERTEX');
    expect(programFor({ shading: 'environment', eyeSpace: true, refract: true }).key).toBe(
      'env/reflect.vert|env/reflect.frag|EYE_SPACE,REFRACT',
    );
    expect(programFor({ shading: 'bump', normalMap: true, normalOut: true }).key).toBe(
      'bump/bump.vert|bump/bump.frag|NORMAL_MAP,NORMAL_OUT',
    );
    expect(programFor({ shading: 'bump', colorMap: true, countOut: true }).key).toBe(
      'bump/bump.vert|bump/bump.frag|COLOR_MAP,COUNT',
    );
    expect(programFor({ shading: 'onePhong', mediump: true }).key).toBe(
      'phong.vert|phong.frag|EMULATE_MEDIUMP',
    );
    expect(() => programFor({ shading: 'oneGouraud', mediump: true })).toThrow(/mediump/);
    expect(() => programFor({ shading: 'bump', perVertex: true })).toThrow(/perVertex/);
    // No row is reserved: every feature is implemented by some shading.
    for (const row of FEATURE_TABLE) expect(row.shadings.length, row.key).toBeGreaterThan(0);
  });

  it("a variant's number follows the features' value, not the record", () => {
    /** @type {import('../../src/shading/features.js').Features} */
    const f = { shading: 'surface', doubleSided: false };
    const before = featureCode(f);
    expect(featureCode({ shading: 'surface' })).toBe(before);
    f.doubleSided = true;
    expect(featureCode(f)).not.toBe(before);
    expect(featureCode(f)).toBe(featureCode({ shading: 'surface', doubleSided: true }));
    // Equal numbers exactly for equal keys, over many combinations of the lit shadings.
    /** @type {Map<number, string>} */
    const byCode = new Map();
    for (const shading of /** @type {const} */ (['phong', 'gouraud']))
      for (let lights = 1; lights <= 4; lights++)
        for (let bits = 0; bits < 64; bits++) {
          /** @type {import('../../src/shading/features.js').Features} */
          const g = { shading, lights, attenuated: !!(bits & 1), ambientAttenuated: !!(bits & 2) };
          if (shading === 'phong') {
            g.doubleSided = !!(bits & 4);
            g.texture = !!(bits & 8);
            g.mediump = !!(bits & 16);
            g.patchNormals = !!(bits & 32);
          } else if (bits >= 4) continue;
          const key = programFor(g).key;
          const code = featureCode(g);
          if (byCode.has(code)) expect(byCode.get(code)).toBe(key);
          byCode.set(code, key);
        }
    expect(new Set(byCode.values()).size).toBe(byCode.size);
    expect(byCode.size).toBe(4 * 64 + 4 * 4);
    // What programFor refuses numbers -1, so the scene asks programFor, which says why.
    expect(featureCode(/** @type {any} */ ({ shading: 'toon' }))).toBe(-1);
    expect(featureCode({ shading: 'phong', lights: 1.5 })).toBe(-1);
  });
});
