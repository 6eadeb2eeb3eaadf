/**
 * The exercises' test bench: the scene an exercise draws (its mesh and textures, built once and
 * only what it names), the uniforms of one check (camera, light, material), and a program drawn
 * into a float target and read back for grading (grade.js). Through the page's scene only: no GL
 * call here. Every program an exercise draws reads its inputs from this one uniform record, so a
 * student's shader, the solution and each known mistake see exactly the same values.
 *
 * The uniforms (what a task may use; a program ignores those it does not declare):
 *   modelMatrix, viewMatrix, projectionMatrix, modelViewMatrix, modelViewProjectionMatrix (mat4),
 *   normalMatrix (mat3, eye: inverse transpose of the model-view's 3 × 3), worldNormalMatrix
 *   (mat3, world), cameraPosition (vec3, world), inverseViewProjection (mat4: clip to world, for
 *   ray marching), lightPosition (vec4, eye; w = 0 a direction towards the light),
 *   lightWorldPosition (vec4, world), ambientProduct, diffuseProduct, specularProduct (vec4: the
 *   lecture's products of light and material), shininess (float), attenuation (vec3: a, b, c),
 *   bumpHeight (float: the check's amplitude of the height map), heightSize (vec2: the height
 *   texture's texels), cornerCount (int: texels in `corners`);
 *   samplers map (RGBA8, a uv grid), environment (a cube map, the sky), height (R32F over u, v),
 *   corners (RGBA32F: each triangle's three corners, in the mesh's stored order).
 */
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import { FULL_SCREEN_QUAD } from '../geometry/quad.js';
import { tessellate } from '../geometry/parametric.js';
import { ellipsoid } from '../geometry/surfaces.js';
import { uvChecker } from '../shading/patterns.js';
import { skyCubeFaces } from '../shading/envmap.js';
import { bakeDimples } from '../shading/dimples.js';
import { lightProducts, createLightTerms } from '../shading/blinnPhong.js';

/**
 * @typedef {import('./catalog.js').Exercise} Exercise
 * @typedef {import('./catalog.js').Check} Check
 * @typedef {import('../gl/program.js').ProgramInfo} ProgramInfo
 * @typedef {[number, number, number, number]} Rect
 */

/** Side of the square pictures a check is graded on (pixels). */
export const CHECK_SIZE = 96;
/** Where nothing is drawn: alpha 0, so that grade.js tells the background from the object. */
const CLEAR = Object.freeze([0, 0, 0, 0]);
const MAP_SIZE = 256;
const CUBE_SIZE = 128;
const HEIGHT_SIZE = [256, 128];
/** Both faces; a full-screen pass without the depth test. */
const GRADED = Object.freeze({ cull: false });
const QUAD = Object.freeze({ depth: false, cull: false });
/** On the canvas, a ray-marched miss (alpha 0) shows the page's background through. */
const QUAD_SHOWN = Object.freeze({
  depth: false,
  cull: false,
  blend: /** @type {const} */ ('alpha'),
});

/**
 * A sphere of radius 1, poles along y, as `tessellate` makes it: positions, normals, uvs and
 * tangents, `segments` around and half as many (at least 4) from pole to pole.
 * @param {number} segments
 */
function exerciseSphere(segments) {
  return tessellate(ellipsoid(1, 1, 1), {
    nu: segments,
    nv: Math.max(4, segments >> 1),
    tangents: true,
  });
}

/**
 * The corners of every triangle of an indexed mesh, in its stored order (verts + tInd), as an
 * RGBA32F texture's texels (3 a triangle) and the same mesh drawn without indices (each vertex
 * knows its triangle from gl_VertexID / 3). Pure.
 * @param {{ positions: Float32Array, indices?: Uint16Array|Uint32Array }} mesh
 */
function cornerTexture(mesh) {
  const idx = mesh.indices ?? Uint32Array.from({ length: mesh.positions.length / 3 }, (_, i) => i);
  const n = idx.length;
  const data = new Float32Array(n * 4);
  const positions = new Float32Array(n * 3);
  for (let k = 0; k < n; k++) {
    const v = idx[k];
    for (let c = 0; c < 3; c++) {
      data[k * 4 + c] = mesh.positions[v * 3 + c];
      positions[k * 3 + c] = mesh.positions[v * 3 + c];
    }
    data[k * 4 + 3] = 1;
  }
  return { pixels: { width: n, height: 1, data }, mesh: { positions } };
}

/**
 * @param {import('../app/scene/scene.js').Scene} scene
 * @param {Exercise} exercise
 */
export function createHarness(scene, exercise) {
  // A mesh turns its poles up (the tessellator's z axis to y); a ray-marched surface ('quad')
  // lives in world coordinates as it is.
  const model =
    exercise.scene === 'quad' ? mat4.create() : mat4.fromXRotation(mat4.create(), -Math.PI / 2);
  const view = mat4.create();
  const projection = mat4.create();
  const viewProjection = mat4.create();
  const modelView = mat4.create();
  const terms = createLightTerms();
  const values = {
    modelMatrix: model,
    viewMatrix: view,
    projectionMatrix: projection,
    modelViewMatrix: modelView,
    modelViewProjectionMatrix: mat4.create(),
    normalMatrix: mat3.create(),
    worldNormalMatrix: mat3.normalFromMat4(mat3.create(), model),
    cameraPosition: new Float32Array(3),
    inverseViewProjection: mat4.create(),
    lightPosition: terms.position,
    lightWorldPosition: new Float32Array(4),
    ambientProduct: terms.ambientProduct,
    diffuseProduct: terms.diffuseProduct,
    specularProduct: terms.specularProduct,
    shininess: 1,
    attenuation: terms.attenuation,
    bumpHeight: 0,
    heightSize: new Float32Array([HEIGHT_SIZE[0], HEIGHT_SIZE[1]]),
    cornerCount: 0,
  };
  // Only what this exercise draws: its mesh, and the textures it names.
  /** @type {import('../gl/buffers.js').Mesh} */
  let mesh;
  /** @type {Record<string, import('../gl/renderer.js').TextureLike>} */
  const textures = {};
  if (exercise.scene === 'quad') mesh = FULL_SCREEN_QUAD;
  else if (exercise.scene === 'corners') {
    const c = cornerTexture(exerciseSphere(exercise.segments ?? 12));
    mesh = c.mesh;
    textures.corners = scene.floatTexture(c.pixels, 'triangle corners');
    values.cornerCount = c.pixels.width;
  } else mesh = exerciseSphere(exercise.segments ?? 32);
  for (const name of exercise.textures ?? []) {
    if (name === 'map')
      textures.map = scene.texture(
        { width: MAP_SIZE, height: MAP_SIZE, data: uvChecker(MAP_SIZE) },
        'uv grid',
      );
    else if (name === 'environment')
      textures.environment = scene.cubeTexture(CUBE_SIZE, skyCubeFaces(CUBE_SIZE), 'sky');
    else if (name === 'height') {
      const [w, h] = HEIGHT_SIZE;
      textures.height = scene.floatTexture(
        { width: w, height: h, data: bakeDimples(w, h) },
        'height',
      );
    }
  }
  /** @type {import('../app/scene/scene.js').Item} */
  const item = {
    mesh,
    program: undefined,
    uniforms: values,
    state: GRADED,
    textures,
    viewport: [0, 0, CHECK_SIZE, CHECK_SIZE],
    target: null,
    label: exercise.scene === 'quad' ? 'full-screen quad' : 'exercise mesh',
  };
  const eye = vec3.create();
  const up = vec3.fromValues(0, 1, 0);
  const origin = vec3.create();

  /** The check's camera, light and material into the uniform record, for a view of `aspect`. */
  function setCheck(/** @type {Check} */ check, /** @type {number} */ aspect) {
    const { yaw, pitch, distance } = check.view;
    vec3.set(
      eye,
      distance * Math.cos(pitch) * Math.sin(yaw),
      distance * Math.sin(pitch),
      distance * Math.cos(pitch) * Math.cos(yaw),
    );
    mat4.lookAt(view, eye, origin, up);
    mat4.perspective(projection, Math.PI / 4, aspect, 0.1, 50);
    mat4.multiply(modelView, view, model);
    mat4.multiply(values.modelViewProjectionMatrix, projection, modelView);
    mat3.normalFromMat4(values.normalMatrix, modelView);
    mat4.multiply(viewProjection, projection, view);
    mat4.invert(values.inverseViewProjection, viewProjection);
    values.cameraPosition[0] = eye[0];
    values.cameraPosition[1] = eye[1];
    values.cameraPosition[2] = eye[2];
    const light = check.light;
    lightProducts(terms, /** @type {any} */ (light), /** @type {any} */ (check.material));
    vec4.copy(values.lightWorldPosition, /** @type {any} */ (light.position));
    vec4.transformMat4(terms.position, /** @type {any} */ (light.position), view);
    values.shininess = check.material.shininess;
    values.bumpHeight = check.bumpHeight ?? 0;
  }

  const target = () => scene.target('exercise check', CHECK_SIZE, CHECK_SIZE, { color: 'rgba32f' });
  const rect = /** @type {Rect} */ ([0, 0, CHECK_SIZE, CHECK_SIZE]);

  return {
    values,
    /**
     * Draw `program` for `check` into `rect` of the canvas (or of `into`).
     * @param {ProgramInfo} program @param {Check} check @param {Rect} viewport
     * @param {import('../gl/renderer.js').Target|null} [into]
     */
    draw(program, check, viewport, into = null) {
      setCheck(check, viewport[2] / Math.max(1, viewport[3]));
      item.program = program;
      item.viewport = viewport;
      item.target = into;
      item.state = exercise.scene !== 'quad' ? GRADED : into ? QUAD : QUAD_SHOWN;
      scene.draw(item);
    },
    /**
     * `program`'s picture of `check`, CHECK_SIZE square, read back as floats (RGBA).
     * @param {ProgramInfo} program @param {Check} check
     */
    picture(program, check) {
      const t = target();
      scene.clear(t, CLEAR);
      this.draw(program, check, rect, t);
      return /** @type {Float32Array} */ (
        scene.read(t, rect, new Float32Array(CHECK_SIZE * CHECK_SIZE * 4))
      );
    },
    /** Keep the mesh uploaded in a frame that grades without drawing it on the canvas. */
    keep() {
      scene.keep(mesh);
    },
  };
}
