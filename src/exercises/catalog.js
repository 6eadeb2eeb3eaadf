/**
 * The Exercício-programa: the exercises, in the lecture's order, as data. Each names the slide it
 * practises and the page that teaches it, the shader files the student edits (their starter texts
 * live in shaders/exercises/<id>/), the site's own solution, the checks it is graded on (some of
 * them not shown to the student), the tolerance with the measurement behind it, and the known
 * mistakes the page recognises and explains. Pure data and look-ups: tested in Node.
 */

/**
 * @typedef {import('../app/ui/i18n.js').Msg} Msg
 * @typedef {{ yaw: number, pitch: number, distance: number }} View  the camera on a sphere
 *   around the origin, looking at it (radians; distance in model units)
 * @typedef {{ position: number[], ambient: number[], diffuse: number[], specular: number[],
 *   attenuation: number[] }} CheckLight  world coordinates
 * @typedef {{ ambient: number[], diffuse: number[], specular: number[], shininess: number }} CheckMaterial
 * @typedef {{ id: string, shown: boolean, label: Msg, view: View, light: CheckLight,
 *   material: CheckMaterial, bumpHeight?: number }} Check
 * @typedef {{ vertex: string, fragment: string }} Pair  shader files below shaders/
 * @typedef {{ id: string, vertex?: string, fragment?: string, says: Msg,
 *   link: { page: string, label: Msg } }} Mistake  files in place of the student's (the others
 *   the student's starter ones); says: the sentence the page shows when a text matches it
 * @typedef {{ id: string, vertex?: string, fragment?: string, note: string }} Alternative
 *   a correct solution written differently (tests: it must pass)
 * @typedef {{ id: string, page: string, slide: string, slideEn: string, title: Msg,
 *   scene: 'sphere'|'corners'|'quad', segments?: number, textures?: string[], lit?: boolean,
 *   lesson?: string,
 *   student: Pair, files: string[], solution: Pair, checks: Check[],
 *   tolerance: import('./grade.js').Tolerance & { why: Msg }, mistakes: Mistake[],
 *   alternatives: Alternative[] }} Exercise
 *   student: the files the exercise draws with, as the student has them (the starter texts are
 *   the files' own); files: those the student may edit (a subset of student); lit: false for a
 *   picture that is not shaded (the page's advice then names no lighting term); lesson: the file
 *   the editor opens on (the last of `files` when absent)
 */

import triangleNormal from './list/triangle-normal.js';
import implicitNormal from './list/implicit-normal.js';
import attenuation from './list/attenuation.js';
import blinnPhong from './list/blinn-phong.js';
import textureSeam from './list/texture-seam.js';
import envReflection from './list/env-reflection.js';
import bumpTangent from './list/bump-tangent.js';

/**
 * In the lecture's order (the slide each practises): each file in list/ is one exercise.
 * @type {Exercise[]}
 */
export const exercises = [
  triangleNormal,
  implicitNormal,
  attenuation,
  blinnPhong,
  textureSeam,
  envReflection,
  bumpTangent,
];

/** @param {string} id */
export const exerciseOf = (id) => exercises.find((e) => e.id === id);

/** The page id of an exercise's page in the course (src/course.js). @param {string} id */
export const exercisePageId = (id) => `exercise-${id}`;

/** The exercise a page id shows, if it is one. @param {string|null} pageId */
export const exerciseOfPage = (pageId) =>
  pageId?.startsWith('exercise-') ? exerciseOf(pageId.slice('exercise-'.length)) : undefined;
