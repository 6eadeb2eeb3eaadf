/**
 * Implicit surfaces f(x, y, z) = 0 and their normals as gradients (slides "Vetor normal à esfera",
 * "Superfícies implícitas"): analytic, or central differences with a step h.
 *
 * Central differences on float32 coordinates (as a shader or a float32 vertex buffer has them):
 * x +- h is rounded to float32 before f is evaluated, so the error is O(h^2 f''') (bias, large h)
 * plus O(eps32 |x| |f'| / h) (float noise, small h). The best h is near cbrt(eps32) |x| ~ 4e-3 at
 * |x| ~ 1: DEFAULT_STEP.
 */

const f32 = Math.fround;
export const DEFAULT_STEP = 2 ** -8;

/**
 * @typedef {{ name: string, f: (x: number, y: number, z: number) => number,
 *   grad: (out: Float64Array|number[], x: number, y: number, z: number) => void }} ImplicitSurface
 */

/** @returns {ImplicitSurface} f = x^2 + y^2 + z^2 - r^2, gradient 2p */
export function implicitSphere(r = 1) {
  return {
    name: 'sphere',
    f: (x, y, z) => x * x + y * y + z * z - r * r,
    grad(out, x, y, z) {
      out[0] = 2 * x;
      out[1] = 2 * y;
      out[2] = 2 * z;
    },
  };
}

/** @returns {ImplicitSurface} (x/a)^2 + (y/b)^2 + (z/c)^2 - 1 */
export function implicitEllipsoid(a = 1.2, b = 0.8, c = 0.6) {
  return {
    name: 'ellipsoid',
    f: (x, y, z) => (x / a) ** 2 + (y / b) ** 2 + (z / c) ** 2 - 1,
    grad(out, x, y, z) {
      out[0] = (2 * x) / (a * a);
      out[1] = (2 * y) / (b * b);
      out[2] = (2 * z) / (c * c);
    },
  };
}

/** @returns {ImplicitSurface} (sqrt(x^2 + y^2) - R)^2 + z^2 - r^2 */
export function implicitTorus(R = 1, r = 0.4) {
  return {
    name: 'torus',
    f: (x, y, z) => (Math.hypot(x, y) - R) ** 2 + z * z - r * r,
    grad(out, x, y, z) {
      const q = Math.hypot(x, y);
      // On the axis (q = 0) the gradient's xy part has no direction: take it as 0.
      const k = q > 0 ? (2 * (q - R)) / q : 0;
      out[0] = k * x;
      out[1] = k * y;
      out[2] = 2 * z;
    },
  };
}

/**
 * Superquadric (superellipsoid) (|x|^(2/e2) + |y|^(2/e2))^(e2/e1) + |z|^(2/e1) - 1.
 * The gradient holds |x|^(2/e2 - 1): zero at x = 0 for e2 < 2, infinite for e2 > 2 (not used
 * there: keep e2 <= 2 for an analytic gradient on the axes).
 * @returns {ImplicitSurface}
 */
export function implicitSuperquadric(e1 = 0.5, e2 = 0.5) {
  const p = 2 / e2;
  const q = 2 / e1;
  return {
    name: 'superquadric',
    f: (x, y, z) => (Math.abs(x) ** p + Math.abs(y) ** p) ** (e2 / e1) + Math.abs(z) ** q - 1,
    grad(out, x, y, z) {
      const s = Math.abs(x) ** p + Math.abs(y) ** p;
      const outer = s > 0 ? (e2 / e1) * s ** (e2 / e1 - 1) : 0;
      out[0] = outer * p * Math.sign(x) * Math.abs(x) ** (p - 1);
      out[1] = outer * p * Math.sign(y) * Math.abs(y) ** (p - 1);
      out[2] = q * Math.sign(z) * Math.abs(z) ** (q - 1);
    },
  };
}

/**
 * Central-difference gradient with step h, coordinates rounded to float32 as a GPU has them.
 * @param {Float64Array|number[]} out
 * @param {ImplicitSurface} s
 * @param {number} x @param {number} y @param {number} z
 * @param {number} [h]
 */
function gradientCD(out, s, x, y, z, h = DEFAULT_STEP) {
  const X = f32(x);
  const Y = f32(y);
  const Z = f32(z);
  out[0] = (f32(s.f(f32(X + h), Y, Z)) - f32(s.f(f32(X - h), Y, Z))) / (2 * h);
  out[1] = (f32(s.f(X, f32(Y + h), Z)) - f32(s.f(X, f32(Y - h), Z))) / (2 * h);
  out[2] = (f32(s.f(X, Y, f32(Z + h))) - f32(s.f(X, Y, f32(Z - h)))) / (2 * h);
  return out;
}

/**
 * Angular error of central differences against the analytic gradient, over `points` (3 floats
 * each), for each step: mean and max in degrees.
 * @param {ImplicitSurface} s
 * @param {ArrayLike<number>} points
 * @param {number[]} steps
 */
export function gradientErrorByStep(s, points, steps) {
  const a = new Float64Array(3);
  const b = new Float64Array(3);
  return steps.map((h) => {
    let sum = 0;
    let max = 0;
    let n = 0;
    for (let i = 0; i < points.length; i += 3) {
      s.grad(a, points[i], points[i + 1], points[i + 2]);
      gradientCD(b, s, points[i], points[i + 1], points[i + 2], h);
      const la = Math.hypot(a[0], a[1], a[2]);
      const lb = Math.hypot(b[0], b[1], b[2]);
      if (!(la > 0)) continue;
      let deg = 180;
      if (lb > 0) {
        const c = Math.hypot(
          a[1] * b[2] - a[2] * b[1],
          a[2] * b[0] - a[0] * b[2],
          a[0] * b[1] - a[1] * b[0],
        );
        deg = (Math.atan2(c, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * 180) / Math.PI;
      }
      sum += deg;
      if (deg > max) max = deg;
      n++;
    }
    return { h, mean: n ? sum / n : 0, max };
  });
}
