/**
 * A cube of side s centred at the origin, 24 vertices (each face its own four, so normals are
 * the faces' and each face has the whole texture, uv (0, 0) at its lower left seen from
 * outside), counter-clockwise from outside. Pure; typed arrays.
 * @param {number} [size]
 */
export function createCube(size = 1.4) {
  const h = size / 2;
  // Each face: its normal, and the directions of u and v on it (u × v = n: CCW from outside).
  const faces = [
    [
      [1, 0, 0],
      [0, 0, -1],
      [0, 1, 0],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [1, 0, 0],
      [0, 0, -1],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, -1],
      [-1, 0, 0],
      [0, 1, 0],
    ],
  ];
  const positions = new Float32Array(24 * 3);
  const normals = new Float32Array(24 * 3);
  const uvs = new Float32Array(24 * 2);
  const indices = new Uint16Array(36);
  faces.forEach(([n, u, v], f) => {
    const corners = [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ];
    corners.forEach(([a, b], c) => {
      const k = f * 4 + c;
      for (let i = 0; i < 3; i++) {
        positions[k * 3 + i] = h * (n[i] + (2 * a - 1) * u[i] + (2 * b - 1) * v[i]);
        normals[k * 3 + i] = n[i];
      }
      uvs[k * 2] = a;
      uvs[k * 2 + 1] = b;
    });
    indices.set([f * 4, f * 4 + 1, f * 4 + 2, f * 4, f * 4 + 2, f * 4 + 3], f * 6);
  });
  return { positions, normals, uvs, indices };
}
