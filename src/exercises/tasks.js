/**
 * Each exercise's task, in the lecture's words: Markdown, one file a language, beside the
 * exercise (list/<id>/text.pt.md, text.en.md), rendered at build time (src/tools/lectureText.js).
 * Apart from the catalog, so that the grader, which runs the catalog in Node, never reads them.
 */
import attenuation from './list/attenuation/text.md';
import blinnPhong from './list/blinn-phong/text.md';
import bumpTangent from './list/bump-tangent/text.md';
import envReflection from './list/env-reflection/text.md';
import implicitNormal from './list/implicit-normal/text.md';
import textureSeam from './list/texture-seam/text.md';
import triangleNormal from './list/triangle-normal/text.md';

/** The task by exercise id. @type {Readonly<Record<string, import('../app/ui/lecture.js').LectureText>>} */
export const TASKS = Object.freeze({
  attenuation: attenuation,
  'blinn-phong': blinnPhong,
  'bump-tangent': bumpTangent,
  'env-reflection': envReflection,
  'implicit-normal': implicitNormal,
  'texture-seam': textureSeam,
  'triangle-normal': triangleNormal,
});
