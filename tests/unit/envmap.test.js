/**
 * Cube-map conventions and Fresnel reflectance (the environment-mapping page's JS side).
 */
import { describe, it, expect } from 'vitest';
import { cubeDirection, cubeLookup, skyCubeFaces } from '../../src/shading/envmap.js';
import {
  fresnelExact,
  fresnelSchlick,
  schlickNaive,
  fresnelCurves,
  transmittedCos,
} from '../../src/shading/fresnel.js';

describe('cube maps', () => {
  it('every face texel direction selects that face and texel again (GL’s table)', () => {
    for (let f = 0; f < 6; f++)
      for (const s of [-0.9, -0.3, 0, 0.5, 0.95])
        for (const t of [-0.8, 0.1, 0.7]) {
          const [x, y, z] = cubeDirection(f, s, t);
          const [g, s2, t2] = cubeLookup(x, y, z);
          expect([g, s2, t2]).toEqual([f, expect.closeTo(s, 12), expect.closeTo(t, 12)]);
        }
    expect(cubeLookup(0, 0, 0)).toEqual([0, 0, 0]);
  });

  it('the sky: blue above the horizon, brown below, six faces of the asked size', () => {
    const faces = skyCubeFaces(16);
    expect(faces.length).toBe(6);
    expect(faces[2].length).toBe(16 * 16 * 4);
    const centre = (/** @type {Uint8Array} */ f) =>
      Array.from(f.subarray((8 * 16 + 8) * 4, (8 * 16 + 8) * 4 + 3));
    const [r, , b] = centre(faces[2]); // +Y: the zenith
    expect(b).toBeGreaterThan(r);
    const [gr, , gb] = centre(faces[3]); // −Y: the ground
    expect(gr).toBeGreaterThan(gb);
  });
});

describe('Fresnel', () => {
  it('normal incidence is R0, grazing is 1, equal media reflect nothing', () => {
    expect(fresnelExact(1, 1, 1.5)).toBeCloseTo(0.04, 12);
    expect(fresnelSchlick(1, 1, 1.5)).toBeCloseTo(0.04, 12);
    expect(fresnelExact(0, 1, 1.5)).toBeCloseTo(1, 12);
    expect(fresnelExact(0.7, 1.33, 1.33)).toBe(0);
    expect(fresnelExact(-2, 1, 1.5)).toBeCloseTo(1, 12); // clamped
  });

  it('Schlick against the exact equations: worst about 0.04 for glass, either way', () => {
    for (const [n1, n2] of [
      [1, 1.5],
      [1.5, 1],
    ]) {
      const c = fresnelCurves(n1, n2, 900);
      const worst = Math.max(...c.exact.map((e, i) => Math.abs(e - c.schlick[i])));
      expect(worst).toBeGreaterThan(0.02);
      expect(worst).toBeLessThan(0.045);
    }
  });

  it('coming out of glass: total internal reflection past the critical angle, which naive Schlick misses', () => {
    const critical = Math.asin(1 / 1.5);
    const past = Math.cos(critical + 0.05);
    expect(Number.isNaN(transmittedCos(past, 1.5, 1))).toBe(true);
    expect(fresnelExact(past, 1.5, 1)).toBe(1);
    expect(fresnelSchlick(past, 1.5, 1)).toBe(1);
    expect(schlickNaive(past, 1.5, 1)).toBeLessThan(0.2);
    expect(fresnelExact(Math.cos(critical - 1e-9), 1.5, 1)).toBeGreaterThan(0.99);
  });
});

describe('dimples (the bump and orange height field)', () => {
  it('its analytic gradient is the central differences of the field', async () => {
    const { dimples, dimplesGradient } = await import('../../src/shading/dimples.js');
    const g = [0, 0, 0];
    for (const p of [
      [0.3, -0.5, 0.81],
      [0, 0, 1],
      [-0.7, 0.7, 0.1],
    ]) {
      dimplesGradient(p[0], p[1], p[2], g);
      const h = 1e-6;
      for (let k = 0; k < 3; k++) {
        const a = [...p];
        const b = [...p];
        a[k] += h;
        b[k] -= h;
        const fd = (dimples(a[0], a[1], a[2]) - dimples(b[0], b[1], b[2])) / (2 * h);
        expect(g[k]).toBeCloseTo(fd, 5);
      }
    }
  });

  it('baked over (u, v): the field of the surface point, so the seam and each pole carry one value', async () => {
    const { bakeDimples, dimples, spherePoint } = await import('../../src/shading/dimples.js');
    const w = 64;
    const h = 32;
    const t = bakeDimples(w, h);
    const [x, y, z] = spherePoint(5.5 / w, 9.5 / h);
    expect(t[(9 * w + 5) * 4]).toBeCloseTo(dimples(x, y, z), 6);
    // u and u + 1 are one point (the seam), and at v = 0 every u is the north pole.
    const h0 = (/** @type {number} */ u, /** @type {number} */ v) => {
      const p = spherePoint(u, v);
      return dimples(p[0], p[1], p[2]);
    };
    for (const u of [0, 0.3, 0.77]) {
      expect(h0(u, 0.4)).toBeCloseTo(h0(u + 1, 0.4), 12);
      expect(h0(u, 0)).toBeCloseTo(h0(0, 0), 12);
    }
    expect(t.every(Number.isFinite)).toBe(true);
  });
});

describe('the orange field', () => {
  it('seeded: the same orange every time, another with another seed; gradient = central differences', async () => {
    const { orangeField } = await import('../../src/shading/orangeField.js');
    const a = orangeField();
    const b = orangeField();
    const c = orangeField({ seed: 7 });
    expect(a.value(0.2, 0.5, 0.84)).toBe(b.value(0.2, 0.5, 0.84));
    expect(a.value(0.2, 0.5, 0.84)).not.toBe(c.value(0.2, 0.5, 0.84));
    const g = [0, 0, 0];
    const p = [0.6, -0.48, 0.64];
    a.gradient(p[0], p[1], p[2], g);
    const h = 1e-6;
    for (let k = 0; k < 3; k++) {
      const u = [...p];
      const v = [...p];
      u[k] += h;
      v[k] -= h;
      expect(g[k]).toBeCloseTo(
        (a.value(u[0], u[1], u[2]) - a.value(v[0], v[1], v[2])) / (2 * h),
        4,
      );
    }
  });
});
