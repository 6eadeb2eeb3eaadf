/**
 * Frame time of the per-fragment (Phong) teapot at 512x512 with one point light: this site's
 * renderer against three.js MeshPhongMaterial drawing the same mesh (same positions, normals and
 * indices), and the site's Gouraud against its Phong. Timed by the site's one harness
 * (gl/frameTimer.js, interleaved rounds), each frame forced to completion by a one-pixel
 * readPixels (gl.finish() returns at once on SwiftShader); the median of `frames` is kept.
 */
import * as THREE from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import { mat4, vec3 } from 'gl-matrix';
import { createContext } from '/src/gl/context.js';
import { createScene } from '/src/app/scene/scene.js';
import { createTeapot } from '/src/geometry/teapot.js';
import { createAdaptiveTeapot, patchLevels, maxDeviationPx } from '/src/geometry/adaptiveTeapot.js';
import { vertexShaderRuns } from '/src/geometry/vertexCache.js';
import { createFrameUniforms, updateMatrices, updateLight } from '/src/shading/frame.js';
import { material } from '/src/shading/materials.js';
import { patchControlTexture } from '/src/app/scene/patchControl.js';
import { interiorError } from '/src/app/measure/defaults.js';
import { createFrameTimer } from '/src/gl/frameTimer.js';

/**
 * Above this many triangles the bench's "site" path draws the dense variant (FRAGMENT_POSITION:
 * the position recovered per fragment from depth). The app takes it for no mesh (its measured
 * cost, README's bench figures), so neither does the bench unless a case forces it.
 */
const DENSE_TRIANGLES = Infinity;

const SIZE = 512;
/** @type {import('/src/shading/blinnPhong.js').Light} */
const LIGHT = {
  position: [3, 4, 5, 1],
  ambient: [0.15, 0.15, 0.15, 1],
  diffuse: [0.9, 0.9, 0.9, 1],
  specular: [1, 1, 1, 1],
  attenuation: [1, 0, 0],
};
const MAT = material('gold');
const EYE = [0, 1.5, 5];

function median(/** @type {number[]} */ t) {
  const s = [...t].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** z-up table coordinates to y-up around the origin (as the teapot page does). */
function modelMatrix() {
  const m = mat4.create();
  mat4.scale(m, m, [0.55, 0.55, 0.55]);
  mat4.rotateX(m, m, -Math.PI / 2);
  mat4.translate(m, m, [-0.2, 0, -1.55]);
  return m;
}

/**
 * The lit programs' uniforms for the bench's light and material, the camera at `eye` looking at
 * the origin and the teapot placed by `model`: `u` (shading/frame.js) updated, `out` filled.
 * @param {ReturnType<typeof createFrameUniforms>} u @param {ArrayLike<number>} eye
 * @param {mat4} model @param {Record<string, any>} [out]
 */
function litValues(u, eye, model, out = {}) {
  mat4.lookAt(u.view, /** @type {any} */ (eye), [0, 0, 0], [0, 1, 0]);
  mat4.copy(u.model, model);
  updateMatrices(u, 1);
  const t = updateLight(u, 0, LIGHT, MAT);
  return Object.assign(out, {
    modelViewMatrix: u.modelViewMatrix,
    projectionMatrix: u.projectionMatrix,
    modelViewProjectionMatrix: u.modelViewProjectionMatrix,
    inverseProjectionMatrix: mat4.invert(mat4.create(), u.projectionMatrix),
    viewport: [0, 0, SIZE, SIZE],
    normalMatrix: u.normalMatrix,
    lightPosition: t.position,
    ambientProduct: t.ambientProduct,
    diffuseProduct: t.diffuseProduct,
    specularProduct: t.specularProduct,
    attenuation: t.attenuation,
    shininess: MAT.shininess,
    color: [0.8, 0.6, 0.2, 1],
  });
}

function oursRenderer(/** @type {any} */ teapot, forceDense = /** @type {boolean|null} */ (null)) {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('ours'));
  const gl = createContext(canvas, { preserveDrawingBuffer: true });
  // The site's own path: one scene, items with features, the renderer's state record.
  const scene = createScene(gl);
  const u = createFrameUniforms(1);
  const values = litValues(u, EYE, modelMatrix());
  // The features the teapot page builds for this light and mesh.
  const dense = forceDense ?? teapot.indices.length / 3 > DENSE_TRIANGLES;
  /** @type {Record<string, import('/src/shading/features.js').Features>} */
  const features = {
    phong: { shading: 'phong', lights: 1, attenuated: false, dense },
    gouraud: { shading: 'gouraud', lights: 1, attenuated: false },
    // The same mesh with no lighting and no varyings: what every frame costs before shading.
    floor: { shading: 'unlit' },
  };
  /** @type {import('/src/app/scene/scene.js').Item} */
  const item = {
    mesh: teapot,
    features: features.phong,
    uniforms: values,
    viewport: [0, 0, SIZE, SIZE],
  };
  const one = new Uint8Array(4);
  const pixel = /** @type {[number, number, number, number]} */ ([0, 0, 1, 1]);
  return (/** @type {'phong'|'gouraud'|'floor'} */ mode) => {
    scene.begin();
    scene.clear();
    item.features = features[mode];
    scene.draw(item);
    scene.read(null, pixel, one);
    scene.end();
  };
}

/** Our mesh as a three.js geometry (the same positions, normals and indices). */
function threeGeometry(/** @type {any} */ teapot) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(teapot.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(teapot.normals, 3));
  geometry.setIndex(new THREE.BufferAttribute(teapot.indices, 1));
  return geometry;
}

/**
 * three.js drawing `geometry` with MeshPhongMaterial under the bench's light, each frame forced
 * by a one-pixel read-back; `matrix` places it (none: three.js's own placement).
 * @param {THREE.BufferGeometry} geometry @param {mat4|null} matrix
 */
function threeRenderer(geometry, matrix) {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('three'));
  const renderer = new THREE.WebGLRenderer({
    canvas,
    antialias: false,
    powerPreference: 'high-performance',
  });
  renderer.setPixelRatio(1);
  renderer.setSize(SIZE, SIZE, false);
  const m = MAT;
  const mat = new THREE.MeshPhongMaterial({
    color: new THREE.Color(m.diffuse[0], m.diffuse[1], m.diffuse[2]),
    specular: new THREE.Color(m.specular[0], m.specular[1], m.specular[2]),
    shininess: m.shininess,
  });
  const mesh = new THREE.Mesh(geometry, mat);
  if (matrix) {
    mesh.matrixAutoUpdate = false;
    mesh.matrix.fromArray(matrix);
  }
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.06, 0.07, 0.08);
  scene.add(mesh);
  const light = new THREE.PointLight(0xffffff, 1, 0, 0);
  light.position.set(3, 4, 5);
  scene.add(light);
  scene.add(new THREE.AmbientLight(0x262626));
  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
  camera.position.set(EYE[0], EYE[1], EYE[2]);
  camera.lookAt(0, 0, 0);
  const gl = renderer.getContext();
  const one = new Uint8Array(4);
  return {
    camera,
    frame() {
      renderer.render(scene, camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
    },
  };
}

/**
 * Each frame function timed once a round, in turn, for `frames` rounds after `warm` untimed
 * ones, by the site's one harness (gl/frameTimer.js: interleaved rounds, so that drift and load
 * hit all alike): one array of wall-clock times a function, rounds aligned. Each function forces
 * its own frame to finish (a one-pixel read-back on its own context). Wall clock only: three.js
 * draws on a context of its own, which the site's timer queries do not see.
 * @param {WebGL2RenderingContext} gl @param {(() => void)[]} fns @param {number} frames
 * @param {number} warm @returns {Promise<number[][]>}
 */
async function rounds(gl, fns, frames, warm) {
  const t = await createFrameTimer(gl).time(
    fns.map((draw, i) => ({ name: String(i), draw, finish: () => {} })),
    { rounds: frames, warmup: warm },
  );
  return fns.map((_, i) => t.wall[String(i)]);
}

/**
 * Frames are timed in rounds (ours Phong, three.js, ours Gouraud, ours unlit) one after the other,
 * so that drift and load hit all alike; the ratios are medians of the per-round ratios.
 * @param {{ level: number, frames?: number }} opts
 */
window.runBench = async ({ level, frames = 61 }) => {
  const teapot = createTeapot({ level });
  const ours = oursRenderer(teapot);
  const three = threeRenderer(threeGeometry(teapot), modelMatrix()).frame;
  const [phong, threeT, gouraud, floor] = await rounds(
    oursContext(),
    [() => ours('phong'), three, () => ours('gouraud'), () => ours('floor')],
    frames,
    5,
  );
  // Per round: the ratios, and what shading adds above the unlit floor.
  const ratio = phong.map((p, i) => p / threeT[i]);
  const gRatio = gouraud.map((g, i) => g / phong[i]);
  const phongShading = phong.map((p, i) => p - floor[i]);
  const gouraudShading = gouraud.map((g, i) => g - floor[i]);
  const cache = vertexShaderRuns(teapot.indices);
  const carried = vertexShaderRuns(teapot.indices, { batch: Infinity });
  return {
    triangles: teapot.indices.length / 3,
    vertices: teapot.positions.length / 3,
    // SwiftShader's vertex cache, modelled (vertexCache.js): shader lanes per distinct vertex.
    // Between the cache cleared every batch and kept for the whole draw (see the cache probe).
    vertexShaderLanesPerVertex: `${cache.lanesPerVertex.toFixed(2)} .. ${carried.lanesPerVertex.toFixed(2)}`,
    oursPhongMs: median(phong),
    threePhongMs: median(threeT),
    oursGouraudMs: median(gouraud),
    // Frame time above the unlit floor: what per-fragment and per-vertex shading each add.
    phongShadingMs: median(phongShading),
    gouraudShadingMs: median(gouraudShading),
    oursOverThree: median(ratio),
    gouraudOverPhong: median(gRatio),
  };
};
/**
 * The Phong teapot's pixels with the position interpolated or recovered per fragment
 * (FRAGMENT_POSITION), for the test that the two agree.
 * @param {{ level: number, dense: boolean }} opts
 */
/**
 * Where the dense path pays (DENSE_TRIANGLES above): the Phong teapot at each level with
 * the eye-space position interpolated as a varying, against recovered per fragment from the depth
 * buffer (FRAGMENT_POSITION), in interleaved rounds on the one harness.
 * @param {{ levels?: number[], frames?: number }} [opts]
 */
window.runDenseBench = async ({ levels = [16, 24, 32, 40, 48, 56, 64], frames = 21 } = {}) => {
  const rows = [];
  for (const level of levels) {
    const teapot = createTeapot({ level });
    const interpolated = oursRenderer(teapot, false);
    const recovered = oursRenderer(teapot, true);
    const [a, b] = await rounds(
      oursContext(),
      [() => interpolated('phong'), () => recovered('phong')],
      frames,
      3,
    );
    const ratio = b.map((x, i) => x / a[i]);
    rows.push({
      level,
      triangles: teapot.indices.length / 3,
      interpolatedMs: median(a),
      recoveredMs: median(b),
      recoveredOverInterpolated: median(ratio),
    });
  }
  // A string: Infinity (the path off) does not survive the trip out of the page as a number.
  return { rows, denseTriangles: String(DENSE_TRIANGLES) };
};
/** The site's context on the bench's canvas (the one oursRenderer made). */
function oursContext() {
  return /** @type {WebGL2RenderingContext} */ (
    /** @type {HTMLCanvasElement} */ (document.getElementById('ours')).getContext('webgl2')
  );
}
window.renderTeapot = ({ level, dense }) => {
  const draw = oursRenderer(createTeapot({ level }), dense);
  draw('phong');
  const gl = oursContext();
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return Array.from(px);
};
/**
 * Adaptive tessellation against uniform, along a camera path (issue 13): at each distance the
 * teapot by the view (each patch's level for half a pixel, geometry/adaptiveTeapot.js) against
 * the one uniform level that keeps every patch within the same half pixel at every view of the
 * path (the finest level the adaptive one uses anywhere: the uniform tessellation of equal
 * maximum error), drawn by this site, and three.js's own TeapotGeometry at that level with
 * MeshPhongMaterial. Rounds interleave the three; each frame forced by a one-pixel read-back.
 * @param {{ distances?: number[], frames?: number, tolerancePx?: number }} [opts]
 */
window.runAdaptiveBench = async ({
  distances = [3, 5, 8, 13, 21],
  frames = 31,
  tolerancePx = 0.5,
} = {}) => {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('ours'));
  const gl = createContext(canvas, { preserveDrawingBuffer: true });
  const scene = createScene(gl);
  const u = createFrameUniforms(1);
  const model = modelMatrix();
  const inverse = mat4.invert(mat4.create(), model);
  const scale = 0.55;
  const f = SIZE / 2 / Math.tan(Math.PI / 8);
  const dir = [0, 0.3, 1];
  const len = Math.hypot(...dir);
  const eyes = distances.map((d) => dir.map((x) => (x / len) * d));
  const views = eyes.map((eye) => {
    const local = Array.from(vec3.transformMat4(vec3.create(), /** @type {any} */ (eye), inverse));
    return { eye: local, pixelsPerUnit: f * scale };
  });
  const levels = views.map((v) => patchLevels({ ...v, tolerancePx }));
  const uniformLevel = Math.max(...levels.map((l) => Math.max(...l)));
  const adaptive = levels.map((l) => createAdaptiveTeapot(l));
  const uniform = createTeapot({ level: uniformLevel });
  /** @type {Record<string, any>} */
  const values = {};
  const setEye = (/** @type {number[]} */ eye) => litValues(u, eye, model, values);
  const one = new Uint8Array(4);
  const pixel = /** @type {[number, number, number, number]} */ ([0, 0, 1, 1]);
  const ours = (/** @type {any} */ mesh) => {
    /** @type {import('/src/app/scene/scene.js').Item} */
    const item = {
      mesh,
      features: {
        shading: 'phong',
        lights: 1,
        attenuated: false,
        dense: mesh.indices.length / 3 > DENSE_TRIANGLES,
      },
      uniforms: values,
      viewport: [0, 0, SIZE, SIZE],
    };
    return () => {
      scene.begin();
      scene.clear();
      scene.draw(item);
      scene.read(null, pixel, one);
      scene.end();
    };
  };
  // three.js: its own teapot, at the uniform level, at the site's size (its own placement).
  const geometry = new TeapotGeometry(scale * (3.15 / 2), uniformLevel, true, true, true, false);
  const { frame: three, camera } = threeRenderer(geometry, null);
  /** @type {Record<string, any>[]} */
  const rows = [];
  for (let i = 0; i < views.length; i++) {
    const view = views[i];
    setEye(eyes[i]);
    camera.position.set(eyes[i][0], eyes[i][1], eyes[i][2]);
    camera.lookAt(0, 0, 0);
    const [ta, tu, tt] = await rounds(gl, [ours(adaptive[i]), ours(uniform), three], frames, 3);
    rows.push({
      distance: distances[i],
      adaptiveTriangles: adaptive[i].indices.length / 3,
      levels: `${Math.min(...levels[i])}..${Math.max(...levels[i])}`,
      adaptiveDeviationPx: maxDeviationPx(levels[i], view),
      uniformDeviationPx: maxDeviationPx(new Array(levels[i].length).fill(uniformLevel), view),
      adaptiveMs: median(ta),
      uniformMs: median(tu),
      threeMs: median(tt),
    });
  }
  const sum = (/** @type {string} */ k) => rows.reduce((s, r) => s + r[k], 0);
  return {
    rows,
    uniformLevel,
    uniformTriangles: uniform.indices.length / 3,
    threeTriangles: (geometry.index?.count ?? 0) / 3,
    maxAdaptiveDeviationPx: Math.max(...rows.map((r) => r.adaptiveDeviationPx)),
    maxUniformDeviationPx: Math.max(...rows.map((r) => r.uniformDeviationPx)),
    // One level coarser, the uniform tessellation is past the half pixel somewhere on the path:
    // uniformLevel is the coarsest uniform level of that maximum error.
    oneCoarserUniformDeviationPx: Math.max(
      ...views.map((v) => maxDeviationPx(new Array(levels[0].length).fill(uniformLevel - 1), v)),
    ),
    adaptiveOverUniform: sum('adaptiveMs') / sum('uniformMs'),
    adaptiveOverThree: sum('adaptiveMs') / sum('threeMs'),
  };
};
/**
 * Normals at each fragment (PATCH_NORMALS: the patch's dP/du x dP/dv evaluated in the fragment
 * shader) against interpolated normals, at the bench's view. The error of interpolating is
 * measured on one mesh drawn both ways, so that only the normal differs: pixels away from the
 * background by 2 (the outline is the same), the largest difference and the share over one
 * level. "Within 1/255" is the lab's: at most 1 % of those pixels over one level. Timed against
 * each other: the half-pixel mesh with the normal per fragment (no interpolation error by
 * construction), the coarsest uniform level whose interpolated normals are within 1/255, and the
 * half-pixel mesh with interpolated normals (what the exact normal costs), and the coarsest uniform
 * level whose interpolated normals are nowhere more than one level off (the stricter reading), and
 * three.js's own TeapotGeometry at that level with MeshPhongMaterial.
 * @param {{ levels?: number[], frames?: number }} [opts]
 */
window.runPatchNormalBench = async ({ levels = [8, 12, 16, 24, 32, 48, 64], frames = 21 } = {}) => {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('ours'));
  const gl = createContext(canvas, { preserveDrawingBuffer: true });
  const scene = createScene(gl);
  const u = createFrameUniforms(1);
  const model = modelMatrix();
  const values = { ...litValues(u, EYE, model), patchCount: 32 };
  const control = patchControlTexture(scene);
  const inverse = mat4.invert(mat4.create(), model);
  const eye = Array.from(vec3.transformMat4(vec3.create(), /** @type {any} */ (EYE), inverse));
  const f = (SIZE / 2 / Math.tan(Math.PI / 8)) * 0.55;
  const halfPixel = patchLevels({ eye, pixelsPerUnit: f });
  const adaptive = createAdaptiveTeapot(halfPixel, { patchCoords: true });
  /** @type {import('/src/shading/features.js').Features} */
  const base = { shading: 'phong', lights: 1, attenuated: false, dense: false };
  /** @type {Record<string, import('/src/shading/features.js').Features>} */
  const features = { interpolated: base, fragment: { ...base, patchNormals: true } };
  const textures = { patchControl: control };
  const one = new Uint8Array(4);
  const pixel = /** @type {[number, number, number, number]} */ ([0, 0, 1, 1]);
  const full = /** @type {[number, number, number, number]} */ ([0, 0, SIZE, SIZE]);
  const draw = (/** @type {any} */ mesh, /** @type {'interpolated'|'fragment'} */ way) => {
    scene.begin();
    scene.clear();
    scene.draw({
      mesh,
      features: features[way],
      uniforms: values,
      textures: way === 'fragment' ? textures : null,
      viewport: full,
    });
  };
  const image = (/** @type {any} */ mesh, /** @type {'interpolated'|'fragment'} */ way) => {
    draw(mesh, way);
    const px = new Uint8Array(SIZE * SIZE * 4);
    scene.read(null, full, px);
    scene.end();
    return px;
  };
  const error = (/** @type {Uint8Array} */ a, /** @type {Uint8Array} */ b) => {
    const d = interiorError(a, b, SIZE, SIZE, { margin: 2 });
    return { max: d.max, overShare: d.share };
  };
  const uniform = levels.map((level) => {
    const mesh = createTeapot({ level, patchCoords: true });
    return {
      level,
      mesh,
      triangles: mesh.indices.length / 3,
      ...error(image(mesh, 'interpolated'), image(mesh, 'fragment')),
    };
  });
  const halfPixelError = error(image(adaptive, 'interpolated'), image(adaptive, 'fragment'));
  const within = uniform.find((r) => r.overShare <= 0.01) ?? uniform[uniform.length - 1];
  // The stricter reading: no pixel more than one level off (the largest difference at most 1).
  const withinMax = uniform.find((r) => r.max <= 1) ?? uniform[uniform.length - 1];
  const timed = (/** @type {any} */ mesh, /** @type {'interpolated'|'fragment'} */ way) => () => {
    draw(mesh, way);
    scene.read(null, pixel, one);
    scene.end();
  };
  // three.js: its own teapot at that stricter level, MeshPhongMaterial, from the same eye.
  const geometry = new TeapotGeometry(0.55 * (3.15 / 2), withinMax.level, true, true, true, false);
  const { frame: three } = threeRenderer(geometry, null);
  const [tf, tu, ti, tm, tt] = await rounds(
    gl,
    [
      timed(adaptive, 'fragment'),
      timed(within.mesh, 'interpolated'),
      timed(adaptive, 'interpolated'),
      timed(withinMax.mesh, 'interpolated'),
      three,
    ],
    frames,
    3,
  );
  return {
    halfPixelLevels: `${Math.min(...halfPixel)}..${Math.max(...halfPixel)}`,
    halfPixelTriangles: adaptive.indices.length / 3,
    halfPixelInterpolatedError: halfPixelError,
    uniform: uniform.map(({ mesh: _, ...r }) => r),
    withinLevel: within.level,
    withinTriangles: within.triangles,
    fragmentMs: median(tf),
    withinMs: median(tu),
    interpolatedMs: median(ti),
    withinMaxLevel: withinMax.level,
    withinMaxTriangles: withinMax.triangles,
    withinMaxMs: median(tm),
    fragmentOverWithin: median(tf) / median(tu),
    fragmentOverWithinMax: median(tf) / median(tm),
    threeMs: median(tt),
    fragmentOverThree: median(tf) / median(tt),
    fragmentOverInterpolated: median(tf) / median(ti),
  };
};
window.benchReady = true;
