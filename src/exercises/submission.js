/**
 * A submission: one small JSON file a student exports and a lecturer grades (npm run grade), and
 * the same as a share link. Pure (no DOM): parsed and checked here, by the page and the grader
 * alike. The result it carries is what the student's page computed; a grader never trusts it and
 * grades again.
 *
 *   { "format": "shading-lab-submission", "version": 1, "exercise": "<id>", "student": "<name>",
 *     "site": "<version>", "texts": { "<file>": "<GLSL>" }, "result": { ... }, "created": "<ISO>" }
 */

import { encodeShareLink } from '../app/editor/edits.js';

const FORMAT = 'shading-lab-submission';
const VERSION = 1;
/** The largest submission file accepted (bytes): a few shaders and a result, never more. */
export const MAX_SUBMISSION_BYTES = 64 * 1024;
/** The longest name kept. */
const MAX_NAME = 120;

/**
 * @typedef {{ format: string, version: number, exercise: string, student: string, site: string,
 *   texts: Record<string, string>, result: any, created: string }} Submission
 * @typedef {{ ok: true, submission: Submission } | { ok: false, reason: string,
 *   message: import('../app/ui/i18n.js').Msg }} Parsed
 */

/**
 * @param {{ exercise: string, student: string, site: string, texts: Record<string, string>,
 *   result: any, created?: string }} parts
 * @returns {Submission}
 */
export function makeSubmission({ exercise, student, site, texts, result, created }) {
  return {
    format: FORMAT,
    version: VERSION,
    exercise,
    student: cleanName(student),
    site,
    texts: { ...texts },
    result,
    created: created ?? new Date().toISOString(),
  };
}

/** A name as kept: control characters out, spaces collapsed, at most MAX_NAME characters. */
export function cleanName(/** @type {unknown} */ name) {
  return (
    String(name ?? '')
      // eslint-disable-next-line no-control-regex
      .replace(/[\u0000-\u001f\u007f]/g, ' ')
      .replace(/\s+/g, ' ')
      .trim()
      .slice(0, MAX_NAME)
  );
}

/**
 * Parse and check a submission's text. Refused, with the reason: too large, not JSON, not a
 * submission, another version, an exercise that does not exist, texts that are not strings or
 * name files the exercise does not let the student edit.
 * @param {string} text
 * @param {(id: string) => { files: string[] }|undefined} exerciseOf  the catalog's look-up
 * @returns {Parsed}
 */
export function parseSubmission(text, exerciseOf) {
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > MAX_SUBMISSION_BYTES)
    return refuse('too large', {
      pt: `O arquivo tem ${bytes} bytes; uma submissão tem no máximo ${MAX_SUBMISSION_BYTES}.`,
      en: `The file has ${bytes} bytes; a submission has at most ${MAX_SUBMISSION_BYTES}.`,
    });
  let value;
  try {
    value = JSON.parse(text.replace(/^\uFEFF/, ''));
  } catch {
    return refuse('not JSON', {
      pt: 'O arquivo não é JSON: não é uma submissão exportada por esta página.',
      en: 'The file is not JSON: it is not a submission this page exported.',
    });
  }
  if (!value || typeof value !== 'object' || value.format !== FORMAT)
    return refuse('not a submission', {
      pt: 'O arquivo não é uma submissão do Shading Lab (falta "format").',
      en: 'The file is not a Shading Lab submission (no "format").',
    });
  if (value.version !== VERSION)
    return refuse(`version ${value.version}`, {
      pt: `Submissão da versão ${value.version}; esta página lê a versão ${VERSION}.`,
      en: `A version ${value.version} submission; this page reads version ${VERSION}.`,
    });
  const exercise = typeof value.exercise === 'string' ? exerciseOf(value.exercise) : undefined;
  if (!exercise)
    return refuse('unknown exercise', {
      pt: `Não há exercício "${String(value.exercise).slice(0, 60)}" neste site.`,
      en: `There is no exercise "${String(value.exercise).slice(0, 60)}" on this site.`,
    });
  const texts = value.texts;
  if (!texts || typeof texts !== 'object' || Array.isArray(texts))
    return refuse('no texts', {
      pt: 'A submissão não tem os textos dos shaders.',
      en: "The submission holds no shaders' texts.",
    });
  for (const [file, t] of Object.entries(texts)) {
    if (typeof t !== 'string' || !exercise.files.includes(file))
      return refuse('foreign file', {
        pt: `A submissão traz "${file.slice(0, 60)}", que não é um arquivo deste exercício.`,
        en: `The submission carries "${file.slice(0, 60)}", which is not a file of this exercise.`,
      });
  }
  return {
    ok: true,
    submission: {
      format: FORMAT,
      version: VERSION,
      exercise: value.exercise,
      student: cleanName(value.student),
      site: String(value.site ?? ''),
      texts: /** @type {Record<string, string>} */ (texts),
      result: value.result ?? null,
      created: String(value.created ?? ''),
    },
  };
}

/** @param {string} reason @param {import('../app/ui/i18n.js').Msg} message @returns {Parsed} */
const refuse = (reason, message) => ({ ok: false, reason, message });

/**
 * The file name a submission is saved under: exercise, student, date; only safe characters.
 * @param {Submission} s
 */
export function submissionFileName(s) {
  const safe = (/** @type {string} */ x) =>
    x
      .normalize('NFD')
      .replace(/[\u0300-\u036f]/g, '')
      .replace(/[^A-Za-z0-9-]+/g, '-')
      .replace(/^-+|-+$/g, '')
      .slice(0, 40) || 'student';
  return `${safe(s.exercise)}--${safe(s.student)}--${s.created.slice(0, 10)}.json`;
}

/**
 * A submission as a share link's fragment (without '#'): the texts as the editor's share link
 * carries them (they open in the editor), and the student's name.
 * @param {Submission} s
 */
export function encodeSubmissionLink(s) {
  return `${encodeShareLink(s.texts)}&student=${encodeURIComponent(s.student)}`;
}
