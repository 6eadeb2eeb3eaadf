import { describe, it, expect } from 'vitest';
import {
  programFor,
  programKey,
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
    expect(() => programFor({ shading: 'phong', lights: 1, environment: true })).toThrow(
      /environment/,
    );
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
    // Every reserved feature that samples a map adds the attribute it needs.
    const bump = FEATURE_TABLE.find((r) => r.key === 'bump');
    expect(bump?.attributes).toEqual(['uvs', 'tangents']);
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
    expect(Object.keys(SHADINGS)).toEqual(['phong', 'gouraud', 'surface', 'unlit']);
  });
});
