/**
 * A UV sphere with analytic normals: for a sphere centred at the origin, n = p / r (slide
 * "Tonalização suave"). Pure; returns typed arrays.
 *
 * Vertices at each pole are repeated once per longitude (so that uvs can differ along the seam);
 * their normals are exact (+-z), so nothing degenerates there.
 */

/**
 * @param {{ radius?: number, segments?: number, rings?: number }} [opts]
 *   segments: divisions in longitude (>= 3), rings: in latitude (>= 2)
 */
export function createSphere({ radius = 1, segments = 32, rings = 16 } = {}) {
  const seg = Math.max(3, Math.floor(segments));
  const rng = Math.max(2, Math.floor(rings));
  const nv = (seg + 1) * (rng + 1);
  const positions = new Float32Array(nv * 3);
  const normals = new Float32Array(nv * 3);
  const uvs = new Float32Array(nv * 2);
  let k = 0;
  for (let j = 0; j <= rng; j++) {
    const v = j / rng;
    const theta = v * Math.PI; // from +z (v = 0) to -z
    const st = Math.sin(theta);
    const ct = Math.cos(theta);
    for (let i = 0; i <= seg; i++) {
      const u = i / seg;
      const phi = u * 2 * Math.PI;
      const nx = st * Math.cos(phi);
      const ny = st * Math.sin(phi);
      const nz = ct;
      normals[k * 3] = nx;
      normals[k * 3 + 1] = ny;
      normals[k * 3 + 2] = nz;
      positions[k * 3] = radius * nx;
      positions[k * 3 + 1] = radius * ny;
      positions[k * 3 + 2] = radius * nz;
      uvs[k * 2] = u;
      uvs[k * 2 + 1] = 1 - v;
      k++;
    }
  }
  const indices = [];
  for (let j = 0; j < rng; j++) {
    for (let i = 0; i < seg; i++) {
      const a = j * (seg + 1) + i;
      const b = a + seg + 1;
      // Counter-clockwise seen from outside; the zero-area triangles at the poles are left out.
      if (j !== 0) indices.push(a, b, a + 1);
      if (j !== rng - 1) indices.push(a + 1, b, b + 1);
    }
  }
  return {
    positions,
    normals,
    uvs,
    indices: nv <= 65536 ? Uint16Array.from(indices) : Uint32Array.from(indices),
  };
}
