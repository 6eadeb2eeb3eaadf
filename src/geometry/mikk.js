/**
 * MikkTSpace tangents (Mikkelsen's standard, the one normal-map bakers and glTF use) through the
 * `mikktspace` package (WebAssembly), rather than home-made ones. MikkTSpace needs unwelded
 * triangles: the indexed mesh is expanded to a triangle soup (positions, normals, uvs), and the
 * tangents come back one a corner, xyz unit and w the handedness (bitangent = w · n × t).
 * The generator is passed in (the page loads the WebAssembly build, Node tests the CommonJS one).
 */

/**
 * @param {import('../gl/buffers.js').Mesh & { normals: Float32Array, uvs: Float32Array }} mesh
 *   indexed, with normals and uvs
 * @param {(p: Float32Array, n: Float32Array, t: Float32Array) => Float32Array} generateTangents
 * @returns {import('../gl/buffers.js').Mesh}  unindexed, with tangents
 */
export function mikkTangents(mesh, generateTangents) {
  const idx = mesh.indices;
  if (!idx) throw new Error('mikkTangents: an indexed mesh is expected');
  const n = idx.length;
  const positions = new Float32Array(n * 3);
  const normals = new Float32Array(n * 3);
  const uvs = new Float32Array(n * 2);
  for (let k = 0; k < n; k++) {
    const v = idx[k];
    positions.set(mesh.positions.subarray(v * 3, v * 3 + 3), k * 3);
    normals.set(mesh.normals.subarray(v * 3, v * 3 + 3), k * 3);
    uvs.set(mesh.uvs.subarray(v * 2, v * 2 + 2), k * 2);
  }
  const tangents = generateTangents(positions, normals, uvs);
  if (tangents.length !== n * 4) throw new Error('mikktspace gave the wrong number of tangents');
  return { positions, normals, uvs, tangents };
}
