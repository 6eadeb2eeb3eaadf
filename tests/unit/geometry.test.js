import { describe, it, expect } from 'vitest';
import { weld, unweld, layoutBytes } from '../../src/geometry/mesh.js';
import { checkOrientation, orient, signedVolume } from '../../src/geometry/orientation.js';
import {
  triangleNormal,
  lectureTriangleNormal,
  faceNormals,
  vertexNormals,
  splitByCrease,
  angularError,
} from '../../src/geometry/normals.js';
import { createSphere } from '../../src/geometry/sphere.js';
import { tessellate } from '../../src/geometry/parametric.js';
import { kleinBottle } from '../../src/geometry/surfaces.js';

/** A unit cube as a triangle list, counter-clockwise seen from outside. */
function cubeSoup() {
  const q = [
    // +x, -x, +y, -y, +z, -z faces as quads (CCW from outside)
    [
      [1, 0, 0],
      [1, 1, 0],
      [1, 1, 1],
      [1, 0, 1],
    ],
    [
      [0, 0, 0],
      [0, 0, 1],
      [0, 1, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [0, 1, 1],
      [1, 1, 1],
      [1, 1, 0],
    ],
    [
      [0, 0, 0],
      [1, 0, 0],
      [1, 0, 1],
      [0, 0, 1],
    ],
    [
      [0, 0, 1],
      [1, 0, 1],
      [1, 1, 1],
      [0, 1, 1],
    ],
    [
      [0, 0, 0],
      [0, 1, 0],
      [1, 1, 0],
      [1, 0, 0],
    ],
  ];
  return q.flatMap(([a, b, c, d]) => [
    [a, b, c],
    [a, c, d],
  ]);
}

/** A Möbius strip as an indexed mesh. */
function mobius(n = 24) {
  const tris = [];
  const P = (/** @type {number} */ t, /** @type {number} */ s) => {
    const a = (t / n) * 2 * Math.PI;
    return [
      (1 + s * Math.cos(a / 2)) * Math.cos(a),
      (1 + s * Math.cos(a / 2)) * Math.sin(a),
      s * Math.sin(a / 2),
    ];
  };
  for (let i = 0; i < n; i++) {
    const a = P(i, -0.3);
    // At t = n the half twist makes P(n, s) = P(0, -s): welding by position glues it.
    const b = P(i + 1, -0.3);
    const c = P(i + 1, 0.3);
    const d = P(i, 0.3);
    tris.push([a, b, c], [a, c, d]);
  }
  return weld(tris, { tolerance: 1e-6 });
}

describe('indexed meshes', () => {
  it('welds a triangle list into verts + tInd and back', () => {
    const soup = cubeSoup();
    const mesh = weld(soup);
    expect(mesh.positions.length / 3).toBe(8);
    expect(mesh.indices.length).toBe(36);
    expect(mesh.indices).toBeInstanceOf(Uint16Array);
    expect(Array.from(unweld(mesh))).toEqual(soup.flat(2));
  });

  it('welds bit-equal positions at tolerance 0 (-0 is 0), and far from the origin', () => {
    const exact = weld([0, 0, 0, 1, 0, 0, 0, 1, 0, -0, 0, 0, 1, 0, -0, 1, 1e-7, 0], {
      tolerance: 0,
    });
    expect(Array.from(exact.indices)).toEqual([0, 1, 2, 0, 1, 3]);
    // 1e6 with a tolerance of 1e-6 puts cells at 1e12: past 32 bits, still welded right.
    const big = Float64Array.from([1e6, 2e6, -3e6, 1e6 + 5e-7, 2e6, -3e6, 1e6 + 3e-6, 2e6, -3e6]);
    expect(Array.from(weld(big, { tolerance: 1e-6 }).indices)).toEqual([0, 0, 1]);
  });

  it('welds within the stated tolerance, also across grid cells, and not beyond', () => {
    const near = weld(
      [
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
        ],
        [
          [0.99999999, 0, 0],
          [0, 0.9999995, 0],
          [1, 1, 0],
        ],
      ],
      {
        tolerance: 1e-6,
      },
    );
    expect(near.positions.length / 3).toBe(4);
    const far = weld(
      [
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
        ],
        [
          [1.00001, 0, 0],
          [0, 1, 0],
          [1, 1, 0],
        ],
      ],
      { tolerance: 1e-6 },
    );
    expect(far.positions.length / 3).toBe(5);
  });

  it('reports the bytes of each layout', () => {
    expect(layoutBytes(2, 4)).toEqual({ triangleList: 72, indexed: 48 + 12, indexBytes: 2 });
    expect(layoutBytes(2e6, 1e6).indexBytes).toBe(4);
  });
});

describe('orientation', () => {
  it('a consistent closed mesh passes; flipped triangles are found and repaired outward', () => {
    const cube = weld(cubeSoup());
    expect(checkOrientation(cube.indices)).toMatchObject({
      consistent: true,
      boundaryEdges: 0,
      nonManifoldEdges: 0,
    });
    const broken = cube.indices.slice();
    for (const t of [1, 4, 7])
      [broken[t * 3 + 1], broken[t * 3 + 2]] = [broken[t * 3 + 2], broken[t * 3 + 1]];
    expect(checkOrientation(broken).consistent).toBe(false);
    const fixed = orient(broken, cube.positions);
    expect(fixed.orientable).toBe(true);
    expect(checkOrientation(fixed.indices).consistent).toBe(true);
    expect(signedVolume(cube.positions, fixed.indices)).toBeCloseTo(1, 6);
    expect(Array.from(fixed.indices)).toEqual(Array.from(cube.indices));
  });

  it('an inside-out closed mesh is turned outward', () => {
    const cube = weld(cubeSoup());
    const inside = cube.indices.slice();
    for (let t = 0; t < inside.length; t += 3)
      [inside[t + 1], inside[t + 2]] = [inside[t + 2], inside[t + 1]];
    expect(signedVolume(cube.positions, orient(inside, cube.positions).indices)).toBeCloseTo(1, 6);
  });

  it('the Möbius strip cannot be oriented', () => {
    const m = mobius();
    const r = orient(m.indices, m.positions);
    expect(r.orientable).toBe(false);
    expect(r.conflicts).toBeGreaterThan(0);
  });

  it("the Klein bottle (the slide's code) cannot be oriented", () => {
    const k = tessellate(kleinBottle(), { nu: 48, nv: 24, normals: false });
    const welded = weld(
      Array.from(k.indices, (i) => [
        k.positions[i * 3],
        k.positions[i * 3 + 1],
        k.positions[i * 3 + 2],
      ]).flat(),
      { tolerance: 1e-4 },
    );
    const report = checkOrientation(welded.indices);
    expect(report.boundaryEdges).toBe(0);
    expect(orient(welded.indices).orientable).toBe(false);
  });

  it('reports non-manifold edges', () => {
    const fin = weld([
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [1, 0, 0],
        [0, 0, 0],
        [0, -1, 0],
      ],
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
    ]);
    expect(checkOrientation(fin.indices).nonManifoldEdges).toBe(1);
    expect(orient(fin.indices).nonManifoldEdges).toBe(1);
  });
});

describe('triangle normals', () => {
  it('(p1 - p0) x (p2 - p0) is outward for CCW; the slide order gives the inward one', () => {
    const p0 = [0, 0, 0];
    const p1 = [1, 0, 0];
    const p2 = [0, 1, 0]; // CCW seen from +z
    expect(triangleNormal([0, 0, 0], p0, p1, p2).map(Math.abs)).toEqual([0, 0, 1]);
    expect(triangleNormal([0, 0, 0], p0, p1, p2)[2]).toBe(1);
    expect(lectureTriangleNormal([0, 0, 0], p0, p1, p2)[2]).toBe(-1);
  });

  it("on the slide's own tables the slide's formula is the outward normal: p_k = verts[k], tInd[0] = 0, 2, 1", () => {
    // The slide's two triangles tInd[0] = 0, 2, 1 and tInd[1] = 0, 3, 2, with positions that make
    // both counter-clockwise seen from +z (the outside): a fan around verts[0].
    const verts = [
      [0, 0, 0],
      [0, 1, 0],
      [1, 0, 0],
      [1, -1, 0],
    ];
    const tInd = [
      [0, 2, 1],
      [0, 3, 2],
    ];
    expect(checkOrientation(new Uint16Array(tInd.flat())).consistent).toBe(true);
    const [p0, p1, p2] = verts;
    // Reading 1, labels: p0, p1, p2 are verts[0..2], the slide's formula gives +z, outwards.
    expect(lectureTriangleNormal([0, 0, 0], p0, p1, p2)).toEqual([0, 0, 1]);
    // ... which is the outward normal of the stored, counter-clockwise order (0, 2, 1).
    const stored = tInd[0].map((i) => verts[i]);
    expect(triangleNormal([0, 0, 0], stored[0], stored[1], stored[2])).toEqual([0, 0, 1]);
    // Reading 2, storage order: p0, p1, p2 are the stored corners (verts[0], verts[2], verts[1]):
    // then the same formula gives the inward normal.
    expect(lectureTriangleNormal([0, 0, 0], stored[0], stored[1], stored[2])).toEqual([0, 0, -1]);
  });

  it('a zero-area triangle has a zero normal, at any scale', () => {
    expect(triangleNormal([9, 9, 9], [0, 0, 0], [1, 1, 1], [2, 2, 2])).toEqual([0, 0, 0]);
    expect(triangleNormal([9, 9, 9], [0, 0, 0], [0, 0, 0], [1, 0, 0])).toEqual([0, 0, 0]);
    for (const s of [1e-6, 1e6]) {
      const n = triangleNormal([0, 0, 0], [0, 0, 0], [s, 0, 0], [0, s, 0]);
      expect(n[2]).toBeCloseTo(1, 12);
    }
  });
});

describe('vertex normals', () => {
  const finiteUnit = (/** @type {Float32Array} */ n) => {
    for (let i = 0; i < n.length; i += 3) {
      const len = Math.hypot(n[i], n[i + 1], n[i + 2]);
      if (!Number.isFinite(len) || Math.abs(len - 1) > 1e-6) return false;
    }
    return true;
  };

  it("Gouraud's unweighted average, as on the slide: (n1 + ... + n4) / |...|", () => {
    // A pyramid apex shared by 4 faces: the average is +z.
    const p = new Float32Array([0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0]);
    const idx = new Uint16Array([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1]);
    const n = vertexNormals(p, idx);
    expect([n[0], n[1], n[2]].map((x) => Math.abs(Math.round(x * 1e6) / 1e6))).toEqual([0, 0, 1]);
    const fnrm = faceNormals(p, idx);
    const sum = [0, 1, 2].map((k) => fnrm[k] + fnrm[3 + k] + fnrm[6 + k] + fnrm[9 + k]);
    const len = Math.hypot(...sum);
    expect(n[2]).toBeCloseTo(sum[2] / len, 6);
  });

  it('unweighted, area and angle weighting differ where triangle sizes differ', () => {
    // Vertex 0 shared by a big triangle in z=0 and a small one tilted up.
    const p = new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, -1, 0, 0, 0, 1]);
    const idx = new Uint16Array([0, 1, 2, 0, 3, 4]);
    const u = vertexNormals(p, idx, { weighting: 'unweighted' });
    const a = vertexNormals(p, idx, { weighting: 'area' });
    const g = vertexNormals(p, idx, { weighting: 'angle' });
    expect(a[2]).toBeGreaterThan(u[2]); // the big face pulls the area-weighted normal to +z
    expect(g[2]).toBeCloseTo(u[2], 6); // both corners are right angles
    expect(finiteUnit(u) && finiteUnit(a) && finiteUnit(g)).toBe(true);
  });

  it('zero-area triangles contribute nothing; isolated vertices get (0, 0, 1); no NaN', () => {
    const p = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 5, 5, 5]);
    // triangle 2 is degenerate (collinear), vertex 4 is isolated
    const idx = new Uint16Array([0, 1, 2, 0, 1, 3]);
    for (const weighting of /** @type {const} */ (['unweighted', 'area', 'angle'])) {
      const n = vertexNormals(p, idx, { weighting });
      expect(finiteUnit(n)).toBe(true);
      expect([n[0], n[1], n[2]]).toEqual([0, 0, 1]);
      expect([n[9], n[10], n[11]]).toEqual([0, 0, 1]);
      expect([n[12], n[13], n[14]]).toEqual([0, 0, 1]);
    }
  });

  it('works at scales 1e-6 and 1e6', () => {
    for (const s of [1e-6, 1e6]) {
      const sph = createSphere({ radius: s, segments: 16, rings: 8 });
      const n = vertexNormals(sph.positions, sph.indices, { weighting: 'area' });
      expect(finiteUnit(n)).toBe(true);
    }
  });

  it('measures angular error against analytic normals: weighted beats nothing on a sphere', () => {
    const sph = createSphere({ segments: 24, rings: 12 });
    // The UV sphere repeats seam vertices: weld for averaging, compare on the welded vertices.
    const welded = weld(
      Array.from(sph.indices, (i) => [...sph.positions.subarray(i * 3, i * 3 + 3)]).flat(),
      {
        tolerance: 1e-6,
      },
    );
    const ref = new Float32Array(welded.positions.length);
    for (let i = 0; i < ref.length; i += 3) {
      const l = Math.hypot(welded.positions[i], welded.positions[i + 1], welded.positions[i + 2]);
      ref.set(
        [welded.positions[i] / l, welded.positions[i + 1] / l, welded.positions[i + 2] / l],
        i,
      );
    }
    for (const weighting of /** @type {const} */ (['unweighted', 'area', 'angle'])) {
      const e = angularError(vertexNormals(welded.positions, welded.indices, { weighting }), ref);
      expect(e.max).toBeLessThan(3);
      expect(e.mean).toBeLessThan(e.max + 1e-9);
    }
  });

  it('splits vertices along creases above the crease angle', () => {
    const cube = weld(cubeSoup());
    const sharp = splitByCrease(cube, 30);
    expect(sharp.positions.length / 3).toBe(24); // each corner: 3 faces, 3 normals
    const smooth = splitByCrease(cube, 100);
    expect(smooth.positions.length / 3).toBe(8);
    expect(finiteUnit(sharp.normals) && finiteUnit(smooth.normals)).toBe(true);
  });
});

describe('mesh helpers', () => {
  it('dropDegenerate removes triangles that repeat a vertex', async () => {
    const { dropDegenerate } = await import('../../src/geometry/mesh.js');
    expect(Array.from(dropDegenerate(new Uint16Array([0, 1, 2, 3, 3, 4, 5, 6, 5])))).toEqual([
      0, 1, 2,
    ]);
  });

  it('fitToSphere centres and scales', async () => {
    const { fitToSphere } = await import('../../src/geometry/mesh.js');
    const p = fitToSphere(new Float32Array([10, 10, 10, 14, 10, 10]), 1);
    expect(Array.from(p)).toEqual([-1, 0, 0, 1, 0, 0]);
  });
});

describe('flat shading', () => {
  it('gives every corner its face normal, and zero-area faces the fallback', async () => {
    const { flatShaded } = await import('../../src/geometry/normals.js');
    const f = flatShaded({
      positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0]),
      indices: new Uint16Array([0, 1, 2, 0, 1, 3]),
    });
    expect(f.positions.length).toBe(18);
    expect(Array.from(f.normals.slice(0, 9)).map(Math.abs)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
    expect(Array.from(f.normals.slice(9))).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });
});
