import { describe, it, expect } from 'vitest';
import {
  blinnPhong,
  addLight,
  attenuation,
  lightProducts,
  createLightTerms,
  MIN_ATTENUATION_DENOMINATOR,
} from '../../src/shading/blinnPhong.js';

/** Terms for one light with simple products. */
function terms({ position = [0, 0, 0, 1], att = [1, 0, 0], ka = 0.1, kd = 0.5, ks = 0.4 } = {}) {
  const t = createLightTerms();
  t.ambientProduct.set([ka, ka, ka, 1]);
  t.diffuseProduct.set([kd, kd, kd, 1]);
  t.specularProduct.set([ks, ks, ks, 1]);
  t.position.set(position);
  t.attenuation.set(att);
  return t;
}

const out = () => new Float64Array(4);

describe('Blinn-Phong reference, hand-computed values', () => {
  it('light at the eye, surface facing it: ambient + att * (diffuse + specular)', () => {
    // P = (0,0,-2), N = +z, light at the origin: l = v = h = n, d = 2.
    const t = terms({ att: [1, 0.5, 0.25] }); // att = 1 / (1 + 1 + 1) = 1/3
    const c = blinnPhong(out(), [0, 0, -2], [0, 0, 1], [t], 50);
    expect(c[0]).toBeCloseTo(0.1 + (0.5 + 0.4) / 3, 6);
    expect(c[3]).toBe(1);
  });

  it('45 degree directional light: diffuse cos 45, specular cos(22.5)^beta', () => {
    const t = terms({ position: [1, 0, 1, 0] });
    const c = blinnPhong(out(), [0, 0, -5], [0, 0, 1], [t], 8);
    const cos45 = Math.SQRT1_2;
    const cos225 = Math.cos(Math.PI / 8);
    expect(c[1]).toBeCloseTo(0.1 + 0.5 * cos45 + 0.4 * cos225 ** 8, 6);
  });

  it('directional lights are not attenuated', () => {
    const far = terms({ position: [0, 0, 1, 0], att: [1, 1, 1] });
    const c = blinnPhong(out(), [0, 0, -100], [0, 0, 1], [far], 1);
    expect(c[2]).toBeCloseTo(0.1 + 0.5 + 0.4, 6);
  });

  it('adds several lights', () => {
    const a = terms({ position: [0, 0, 1, 0] });
    const one = blinnPhong(out(), [0, 0, -1], [0, 0, 1], [a], 10)[0];
    const two = blinnPhong(out(), [0, 0, -1], [0, 0, 1], [a, a], 10)[0];
    expect(two).toBeCloseTo(2 * one, 9);
  });

  it('products are component-wise La * Ka, and so on', () => {
    const t = lightProducts(
      createLightTerms(),
      {
        position: [1, 2, 3, 1],
        ambient: [1, 0, 0, 1],
        diffuse: [1, 0, 0, 1],
        specular: [1, 0, 0, 1],
        attenuation: [1, 0, 0],
      },
      { ambient: [1, 0, 1, 1], diffuse: [1, 0.8, 0, 1], specular: [1, 0.8, 0, 1], shininess: 100 },
    );
    expect([...t.ambientProduct]).toEqual([1, 0, 0, 1]);
    expect([...t.diffuseProduct]).toEqual([1, 0, 0, 1]);
    expect([...t.position]).toEqual([1, 2, 3, 1]);
  });

  it('attenuation 1/(a + b d + c d^2)', () => {
    expect(attenuation([1, 0, 0], 7)).toBe(1);
    expect(attenuation([1, 2, 3], 2)).toBeCloseTo(1 / 17, 12);
  });
});

describe('Blinn-Phong reference at the extremes: finite, documented results', () => {
  const finite = (/** @type {ArrayLike<number>} */ c) => Array.from(c).every(Number.isFinite);

  it('shininess 0: the specular factor is 1 wherever the point is lit, also where n.h = 0', () => {
    // n = +z, l = (0.6, 0, 0.8), e = (0.6, 0, -0.8): l + e is perpendicular to n.
    const t = terms({ position: [0.6, 0, 0.8, 0], kd: 0, ka: 0 });
    const c = addLight(new Float64Array(3), [0, 0, 1], [0.6, 0, 0.8], [0.6, 0, -0.8], 0, t, 0);
    expect(c[0]).toBeCloseTo(0.4, 6);
    const c10 = addLight(new Float64Array(3), [0, 0, 1], [0.6, 0, 0.8], [0.6, 0, -0.8], 0, t, 10);
    expect(c10[0]).toBeCloseTo(0, 12);
  });

  it('shininess 10^4: 1 in the mirror direction, 0 (not NaN) off it', () => {
    const t = terms({ position: [0, 0, 1, 0], kd: 0, ka: 0 });
    expect(blinnPhong(out(), [0, 0, -1], [0, 0, 1], [t], 1e4)[0]).toBeCloseTo(0.4, 6);
    const off = terms({ position: [1, 0, 1, 0], kd: 0, ka: 0 });
    const c = blinnPhong(out(), [0, 0, -1], [0, 0, 1], [off], 1e4);
    expect(finite(c)).toBe(true);
    expect(c[0]).toBe(0);
    expect(finite(blinnPhong(out(), [0, 0, -1], [0, 0, 1], [off], 1e30))).toBe(true);
  });

  it('light on the surface point: l = n, d = 0, attenuation 1/a', () => {
    const t = terms({ position: [0, 0, -2, 1], att: [2, 5, 5] });
    const c = blinnPhong(out(), [0, 0, -2], [0, 0, 1], [t], 20);
    expect(finite(c)).toBe(true);
    // l = n = v: diffuse 1, specular 1, attenuation 1/2.
    expect(c[0]).toBeCloseTo(0.1 + (0.5 + 0.4) / 2, 6);
  });

  it('l = -v: no highlight, no NaN', () => {
    // Eye direction +z; light straight behind the point, seen from the eye: l = -z.
    const t = terms({ position: [0, 0, -1, 0], ka: 0 });
    const c = blinnPhong(out(), [0, 0, -2], [1, 0, 0], [t], 10); // n.l = 0
    expect(finite(c)).toBe(true);
    expect(c[0]).toBe(0);
    const back = blinnPhong(out(), [0, 0, -2], [0, 0, -1], [t], 10); // back face lit from behind
    expect(back[0]).toBeCloseTo(0.5, 9); // diffuse only: the half vector is undefined
  });

  it('no highlight where n·h <= 0, however small the shininess; shininess 0 gives 1 there', () => {
    // Light grazing from +x (n·l > 0), eye along -x behind the point: h tilts away from n.
    const lightRight = [1, 0, 0.05, 0];
    for (const s of [1e-3, 1e-6, 0.5, 40]) {
      const c = addLight(
        [0, 0, 0],
        [0, 0, 1],
        lightRight,
        [-1, 0, -0.5],
        0,
        terms({ ka: 0, kd: 0 }),
        s,
      );
      expect(c[0], `shininess ${s}`).toBe(0);
    }
    const flat = addLight(
      [0, 0, 0],
      [0, 0, 1],
      lightRight,
      [-1, 0, -0.5],
      0,
      terms({ ka: 0, kd: 0 }),
      0,
    );
    expect(flat[0]).toBeCloseTo(0.4, 6);
    // Just inside n·h > 0 the tiny exponent gives almost 1, continuously.
    const near = addLight(
      [0, 0, 0],
      [0, 0, 1],
      lightRight,
      [-1, 0, 0.2],
      0,
      terms({ ka: 0, kd: 0 }),
      1e-3,
    );
    expect(near[0]).toBeGreaterThan(0.39);
  });

  it('a = b = c = 0: the denominator is floored, result finite', () => {
    const t = terms({ position: [0, 0, 0, 1], att: [0, 0, 0], ka: 0, ks: 0 });
    const c = blinnPhong(out(), [0, 0, -2], [0, 0, 1], [t], 1);
    expect(c[0]).toBeCloseTo(0.5 / MIN_ATTENUATION_DENOMINATOR, 3);
    const onSurface = terms({ position: [0, 0, -2, 1], att: [0, 0, 0] });
    expect(finite(blinnPhong(out(), [0, 0, -2], [0, 0, 1], [onSurface], 1))).toBe(true);
  });

  it('zero normal faces the eye; zero eye vector uses +z', () => {
    const t = terms({ position: [0, 0, 0, 1] });
    const c = blinnPhong(out(), [0, 0, -2], [0, 0, 0], [t], 5);
    expect(c[0]).toBeCloseTo(0.1 + 0.5 + 0.4, 6);
    const atEye = blinnPhong(out(), [0, 0, 0], [0, 0, 1], [terms({ position: [0, 0, 1, 0] })], 5);
    expect(atEye[0]).toBeCloseTo(1, 6);
  });

  it('no NaN over random and extreme inputs', () => {
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    const pick = [0, 1e-30, -1e-8, 1e-3, 1, 1e6];
    for (let i = 0; i < 2000; i++) {
      const v = () => (i % 3 === 0 ? pick[Math.floor(Math.abs(rnd()) * pick.length)] : rnd());
      const t = terms({
        position: [v(), v(), v(), i % 2],
        att: [Math.abs(v()), Math.abs(v()), Math.abs(v())],
      });
      const c = blinnPhong(out(), [v(), v(), v()], [v(), v(), v()], [t], [0, 1, 100, 1e4][i % 4]);
      expect(finite(c), `case ${i}`).toBe(true);
    }
  });
});

describe('ambient attenuation: both conventions', () => {
  it("the lecture's text keeps the ambient term; classic OpenGL attenuates it with the rest", () => {
    const t = createLightTerms();
    t.ambientProduct.set([0.4, 0.4, 0.4, 1]);
    t.diffuseProduct.set([0, 0, 0, 1]);
    t.specularProduct.set([0, 0, 0, 1]);
    t.position.set([0, 0, 0, 1]);
    t.attenuation.set([1, 1, 0]); // 1/(1 + d), d = 3 here: 1/4
    const kept = blinnPhong(new Float64Array(4), [0, 0, -3], [0, 0, 1], [t], 10);
    const att = blinnPhong(new Float64Array(4), [0, 0, -3], [0, 0, 1], [t], 10, {
      ambientAttenuated: true,
    });
    expect(kept[0]).toBeCloseTo(0.4, 6);
    expect(att[0]).toBeCloseTo(0.1, 6);
    // A directional light has no distance: nothing to attenuate either way.
    t.position.set([0, 0, 1, 0]);
    expect(
      blinnPhong(new Float64Array(4), [0, 0, -3], [0, 0, 1], [t], 10, {
        ambientAttenuated: true,
      })[0],
    ).toBeCloseTo(0.4, 6);
  });
});
