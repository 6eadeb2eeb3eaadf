/**
 * The lecture's parametric surfaces, for `tessellate` (parametric.js).
 */

const { sin, cos, abs, sign, log, exp, PI } = Math;

/**
 * Ellipsoid, slide "Equação paramétrica da elipsóide":
 * x = a sin v cos u, y = b sin v sin u, z = c cos v, 0 <= u <= 2 pi, 0 <= v <= pi,
 * with its analytic partial derivatives. In this parameter order Pu x Pv points inwards
 * (orientation -1), and it vanishes at the poles v = 0, pi (the tessellator takes the limit).
 * @param {number} [a] @param {number} [b] @param {number} [c]
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function ellipsoid(a = 1, b = 1, c = 1) {
  return {
    u: [0, 2 * PI],
    v: [0, PI],
    orientation: -1,
    position(out, u, v) {
      out[0] = a * sin(v) * cos(u);
      out[1] = b * sin(v) * sin(u);
      out[2] = c * cos(v);
    },
    partials(du, dv, u, v) {
      du[0] = -a * sin(v) * sin(u);
      du[1] = b * sin(v) * cos(u);
      du[2] = 0;
      dv[0] = a * cos(v) * cos(u);
      dv[1] = b * cos(v) * sin(u);
      dv[2] = -c * sin(v);
    },
  };
}

/**
 * The implicit gradient of the ellipsoid, (x/a^2, y/b^2, z/c^2): the reference normal.
 * @param {number[]|Float64Array} out @param {ArrayLike<number>} p
 * @param {number} a @param {number} b @param {number} c
 */
export function ellipsoidGradient(out, p, a, b, c) {
  out[0] = p[0] / (a * a);
  out[1] = p[1] / (b * b);
  out[2] = p[2] / (c * c);
  return out;
}

/**
 * Klein bottle exactly as the slide's code (Gray's), both branches of u < pi, 0 <= u, v <= 2 pi.
 * No derivatives given: the tessellator uses central differences. One-sided: render double-sided.
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function kleinBottle() {
  return {
    u: [0, 2 * PI],
    v: [0, 2 * PI],
    position(out, u, v) {
      const r = 4 * (1 - cos(u) / 2);
      if (u < PI) {
        out[0] = 6 * cos(u) * (1 + sin(u)) + r * cos(u) * cos(v);
        out[1] = 16 * sin(u) + r * sin(u) * cos(v);
      } else {
        out[0] = 6 * cos(u) * (1 + sin(u)) + r * cos(v + PI);
        out[1] = 16 * sin(u);
      }
      out[2] = r * sin(v);
    },
  };
}

/**
 * Barr's signed power: sign(x) |x|^p, as (sign, log of magnitude), so that products of powers that
 * overflow or blow up (|cos w|^(m - 1) at cos w = 0) can be formed and normalised safely.
 * |x|^0 is 1, also at x = 0.
 * @param {number} x @param {number} p
 */
function signedPowLog(x, p) {
  const s = x === 0 ? (p === 0 ? 1 : 0) : sign(x);
  const l = p === 0 ? 0 : p * log(abs(x));
  return { s, l };
}

/**
 * sin and cos that are exact at multiples of pi/2 (Math.sin(Math.PI) is 1.2e-16, and
 * |1.2e-16|^0.05 = 0.16 would open a crack in a supertoroid with exponent 0.05).
 */
const SNAP = 1e-12;
const cosS = (/** @type {number} */ w) => {
  const c = cos(w);
  return abs(c) < SNAP ? 0 : c;
};
const sinS = (/** @type {number} */ w) => {
  const s = sin(w);
  return abs(s) < SNAP ? 0 : s;
};

/** sign(x) |x|^p */
const spow = (/** @type {number} */ x, /** @type {number} */ p) =>
  x === 0 ? 0 : sign(x) * abs(x) ** p;

/**
 * A direction from components given as (sign, log magnitude), scaled by the largest: never NaN.
 * @param {Float64Array} out
 * @param {{ s: number, l: number }[]} c  three components
 */
function directionFromLogs(out, c) {
  let L = -Infinity;
  for (const { s, l } of c) if (s !== 0 && l > L) L = l;
  if (L === -Infinity || Number.isNaN(L)) return false;
  for (let k = 0; k < 3; k++) {
    const { s, l } = c[k];
    out[k] =
      s === 0 || Number.isNaN(l) ? 0 : L === Infinity ? (l === Infinity ? s : 0) : s * exp(l - L);
  }
  return true;
}

/**
 * Barr's closed-form normal shared by the superellipsoid and the supertoroid:
 * n = (c(eta, 2 - e1) c(w, 2 - e2) / a1, c(eta, 2 - e1) s(w, 2 - e2) / a2, s(eta, 2 - e1) / a3).
 * Finite for every exponent: computed in (sign, log) form and scaled by its largest component.
 * @param {Float64Array} out
 * @param {number} eta @param {number} w  the angles
 * @param {number} e1 @param {number} e2  the exponents
 * @param {number} a1 @param {number} a2 @param {number} a3  the scale factors
 */
function barrNormal(out, eta, w, e1, e2, a1, a2, a3) {
  const A = signedPowLog(cosS(eta), 2 - e1);
  const B = signedPowLog(sinS(eta), 2 - e1);
  const C = signedPowLog(cosS(w), 2 - e2);
  const S = signedPowLog(sinS(w), 2 - e2);
  return directionFromLogs(out, [
    { s: A.s * C.s, l: A.l + C.l - log(a1) },
    { s: A.s * S.s, l: A.l + S.l - log(a2) },
    { s: B.s, l: B.l - log(a3) },
  ]);
}

/**
 * Barr's supertoroid (slide "Supertoróides"): with signed powers c(w, e) = sign(cos w)|cos w|^e,
 * x = a1 (a4 + c(eta, e1)) c(w, e2), y = a2 (a4 + c(eta, e1)) s(w, e2), z = a3 s(eta, e1);
 * u = w in [-pi, pi], v = eta in [-pi, pi]. Normals from Barr's closed form (the cross product's
 * partials hold |cos w|^(m - 1): infinite at cos w = 0 for m < 1, zero for m > 1).
 * @param {{ e1?: number, e2?: number, a1?: number, a2?: number, a3?: number, a4?: number }} [p]
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function supertoroid({ e1 = 1, e2 = 1, a1 = 1, a2 = 1, a3 = 1, a4 = 2 } = {}) {
  return {
    u: [-PI, PI],
    v: [-PI, PI],
    position(out, w, eta) {
      const ring = a4 + spow(cosS(eta), e1);
      out[0] = a1 * ring * spow(cosS(w), e2);
      out[1] = a2 * ring * spow(sinS(w), e2);
      out[2] = a3 * spow(sinS(eta), e1);
    },
    normal(out, w, eta) {
      return barrNormal(out, eta, w, e1, e2, a1, a2, a3);
    },
  };
}

/**
 * Barr's superellipsoid: x = a1 c(eta, e1) c(w, e2), y = a2 c(eta, e1) s(w, e2), z = a3 s(eta, e1),
 * w in [-pi, pi], eta in [-pi/2, pi/2]; same closed-form normal.
 * @param {{ e1?: number, e2?: number, a1?: number, a2?: number, a3?: number }} [p]
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function superellipsoid({ e1 = 1, e2 = 1, a1 = 1, a2 = 1, a3 = 1 } = {}) {
  return {
    u: [-PI, PI],
    v: [-PI / 2, PI / 2],
    position(out, w, eta) {
      const ce = spow(cosS(eta), e1);
      out[0] = a1 * ce * spow(cosS(w), e2);
      out[1] = a2 * ce * spow(sinS(w), e2);
      out[2] = a3 * spow(sinS(eta), e1);
    },
    normal(out, w, eta) {
      return barrNormal(out, eta, w, e1, e2, a1, a2, a3);
    },
  };
}

/**
 * Torus with tube radius r around a circle of radius R in the xy plane, u, v in [0, 2 pi].
 * @param {number} [R] @param {number} [r]
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function torus(R = 1, r = 0.4) {
  return {
    u: [0, 2 * PI],
    v: [0, 2 * PI],
    position(out, u, v) {
      out[0] = (R + r * cos(v)) * cos(u);
      out[1] = (R + r * cos(v)) * sin(u);
      out[2] = r * sin(v);
    },
    partials(du, dv, u, v) {
      du[0] = -(R + r * cos(v)) * sin(u);
      du[1] = (R + r * cos(v)) * cos(u);
      du[2] = 0;
      dv[0] = -r * sin(v) * cos(u);
      dv[1] = -r * sin(v) * sin(u);
      dv[2] = r * cos(v);
    },
  };
}

/**
 * Möbius strip of half-width w around the unit circle, u in [0, 2 pi], v in [-w, w]:
 * the classic non-orientable surface with a boundary.
 * @param {number} [w]
 * @returns {import('./parametric.js').ParametricSurface}
 */
export function mobiusStrip(w = 0.4) {
  return {
    u: [0, 2 * PI],
    v: [-w, w],
    position(out, u, v) {
      out[0] = (1 + v * cos(u / 2)) * cos(u);
      out[1] = (1 + v * cos(u / 2)) * sin(u);
      out[2] = v * sin(u / 2);
    },
  };
}
