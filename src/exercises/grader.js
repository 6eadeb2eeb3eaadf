/**
 * Grading an exercise on the GPU: the student's texts compiled as a program of their own (never
 * the page's live one), drawn with the solution over every check, read back and compared
 * (grade.js). When it fails, the known mistakes are drawn too: a text that matches one is named.
 * The one implementation: the page's "Check" and `npm run grade` both call `grade`.
 */
import { createHarness, CHECK_SIZE } from './harness.js';
import { compare, passes, whereWrong, score, regionsOf, disagreement } from './grade.js';
import { formatDiagnostic } from '../gl/preprocess.js';

/**
 * @typedef {import('./catalog.js').Exercise} Exercise
 * @typedef {{ id: string, shown: boolean, label: import('../app/ui/i18n.js').Msg, pass: boolean,
 *   share: number, off: number, nonFinite: number, maxError: number, capped: number }} CheckResult
 *   capped: pixels whose loops the guard stopped (the check fails)
 * @typedef {{ exercise: string, compiled: boolean, diagnostics: string[], pass: boolean,
 *   score: number, checks: CheckResult[], mistake: { id: string, says: import('../app/ui/i18n.js').Msg,
 *   link: { page: string, label: import('../app/ui/i18n.js').Msg } }|null,
 *   where: import('../app/ui/i18n.js').Msg|null, tolerance: import('./grade.js').Tolerance,
 *   size: number, capped: number }} Result  what a grading found (JSON: a submission carries
 *   it); capped: pixels whose loops the guard stopped (such a text never passes)
 */

/**
 * @param {import('../app/scene/scene.js').Scene} scene @param {Exercise} exercise
 */
export function createGrader(scene, exercise) {
  const harness = createHarness(scene, exercise);
  const tol = { levels: exercise.tolerance.levels, share: exercise.tolerance.share };
  const solved = scene.compileOnce(exercise.solution.vertex, exercise.solution.fragment);
  if (!solved.ok)
    throw new Error(
      `the solution of "${exercise.id}" does not compile: ${solved.diagnostics.map(formatDiagnostic).join('\n')}`,
    );
  const solution = solved.info;
  /** The solution's pictures and their regions, made on the first grading. */
  /** @type {{ picture: Float32Array, regions: Uint8Array }[]|null} */
  let expected = null;
  /** Each mistake's pictures, made when a grading first needs them. @type {Map<string, Float32Array[]|null>} */
  const mistakePictures = new Map();

  /**
   * The pictures of the program of these files, and how many of its pixels ran a loop into the
   * guard's cap (its texts' loops only; counted with the probe variant, drawn only when it has
   * a guarded loop). Not ok: it does not compile.
   */
  function picturesOf(/** @type {string} */ vertex, /** @type {string} */ fragment, texts = {}) {
    const r = scene.compileOnce(vertex, fragment, texts);
    /** @type {number[]} */
    const capped = exercise.checks.map(() => 0);
    if (!r.ok) return { ok: false, diagnostics: r.diagnostics, pictures: [], capped };
    try {
      const pictures = exercise.checks.map((c) => harness.picture(r.info, c));
      if (r.loops > 0) {
        const p = scene.compileOnce(vertex, fragment, texts, { probe: true });
        if (p.ok)
          try {
            exercise.checks.forEach((c, k) => {
              const px = harness.picture(p.info, c);
              for (let i = 0; i < px.length; i += 4)
                if (px[i] > 0.5 || px[i + 1] > 0.5) capped[k]++;
            });
          } finally {
            scene.dropProgram(p.info);
          }
      }
      return { ok: true, diagnostics: r.diagnostics, pictures, capped };
    } finally {
      scene.dropProgram(r.info);
    }
  }

  /** @param {import('./catalog.js').Mistake} m */
  function mistakeOf(m) {
    if (!mistakePictures.has(m.id)) {
      const p = picturesOf(
        m.vertex ?? exercise.student.vertex,
        m.fragment ?? exercise.student.fragment,
      );
      mistakePictures.set(m.id, p.ok ? p.pictures : null);
    }
    return mistakePictures.get(m.id) ?? null;
  }

  return {
    harness,
    solution,
    /**
     * Grade the student's texts (file -> text; the files the exercise lets them edit, the others
     * as the site has them).
     * @param {Record<string, string>} texts
     * @returns {Result & { heat: Uint8ClampedArray[] }}
     */
    grade(texts) {
      const want = (expected ??= exercise.checks.map((c) => {
        const picture = harness.picture(solution, c);
        return { picture, regions: regionsOf(picture, CHECK_SIZE, CHECK_SIZE) };
      }));
      /** @type {Record<string, string>} */
      const own = {};
      for (const f of exercise.files) if (typeof texts[f] === 'string') own[f] = texts[f];
      const mine = picturesOf(exercise.student.vertex, exercise.student.fragment, own);
      /** @type {Result & { heat: Uint8ClampedArray[] }} */
      const result = {
        exercise: exercise.id,
        compiled: mine.ok,
        diagnostics: mine.diagnostics.map(formatDiagnostic),
        pass: false,
        score: 0,
        checks: [],
        mistake: null,
        where: null,
        tolerance: tol,
        size: CHECK_SIZE,
        capped: mine.capped.reduce((a, b) => a + b, 0),
        heat: [],
      };
      if (!mine.ok) return result;
      const comparisons = exercise.checks.map((c, i) =>
        compare(mine.pictures[i], want[i].picture, CHECK_SIZE, CHECK_SIZE, tol, want[i].regions),
      );
      result.checks = exercise.checks.map((c, i) => ({
        id: c.id,
        shown: c.shown,
        label: c.label,
        // A loop the guard had to stop would not end on a GPU without the guard: never a pass.
        pass: passes(comparisons[i], tol) && mine.capped[i] === 0,
        capped: mine.capped[i],
        share: comparisons[i].share,
        off: comparisons[i].off,
        nonFinite: comparisons[i].nonFinite,
        maxError: comparisons[i].maxError,
      }));
      result.heat = comparisons.map((c) => c.heat);
      result.score = score(result.checks);
      result.pass = result.checks.every((c) => c.pass);
      if (result.pass) return result;
      for (const m of exercise.mistakes) {
        const pics = mistakeOf(m);
        if (
          pics &&
          pics.every((p, i) => disagreement(mine.pictures[i], p, tol.levels) <= tol.share)
        ) {
          result.mistake = { id: m.id, says: m.says, link: m.link };
          break;
        }
      }
      // Where the failing checks are wrong, all together.
      const worst = comparisons.filter((_, i) => !result.checks[i].pass);
      const sum = {
        off: 0,
        nonFinite: 0,
        regions: { background: 0, edge: 0, dark: 0, lit: 0, highlight: 0 },
      };
      for (const c of worst) {
        sum.off += c.off;
        sum.nonFinite += c.nonFinite;
        for (const k of /** @type {(keyof typeof sum.regions)[]} */ (Object.keys(sum.regions)))
          sum.regions[k] += c.regions[k];
      }
      result.where = whereWrong(sum, { lit: exercise.lit !== false });
      return result;
    },
    /** Free the programs (the scene's other resources go with it). */
    dispose() {
      scene.dropProgram(solution);
    },
  };
}
