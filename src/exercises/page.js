/**
 * An exercise's page (the course's "Exercício-programa"): the task, the student's shader beside
 * the expected picture (one of the shown checks at a time), the editor on the exercise's files,
 * and "Check": every check graded (grader.js), each with its verdict, the share of pixels off,
 * the largest error, the non-finite pixels and a heat map; a known mistake named, or where the
 * picture is wrong. The last result and the student's name stay in the browser; the texts stay
 * with the editor's stored edits. "Export" writes a submission file (submission.js), "Copy link"
 * the same as a share link; "Start again" puts the starter texts back.
 */
import { exerciseOfPage, exercisePageId } from './catalog.js';
import { createGrader } from './grader.js';
import { TASKS } from './tasks.js';
import { makeSubmission, submissionFileName, encodeSubmissionLink } from './submission.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbersIn } from '../app/ui/i18n.js';
import { createViews } from '../app/scene/viewports.js';
import { originalText } from '../app/scene/programs.js';
import { LOOP_CAP } from '../gl/loopGuard.js';

/** The site's version, written into a submission (package.json, at build time). */
const SITE_VERSION = import.meta.env?.VITE_SITE_VERSION ?? 'dev';

const storeKey = (/** @type {string} */ id) => `shading-lab:exercise:${id}`;

/**
 * @param {string} id
 * @returns {{ name: string, result: any }}
 */
function loadProgress(id) {
  try {
    const v = JSON.parse(localStorage.getItem(storeKey(id)) ?? 'null');
    if (v && typeof v === 'object') return { name: String(v.name ?? ''), result: v.result ?? null };
  } catch {
    /* blocked storage or a damaged record: start without it */
  }
  return { name: '', result: null };
}
/** @param {string} id @param {{ name: string, result: any }} p */
function saveProgress(id, p) {
  try {
    localStorage.setItem(storeKey(id), JSON.stringify(p));
  } catch {
    /* full or blocked storage: the result still shows, it is just not remembered */
  }
}

/** A result without its heat maps (what is stored and exported). @param {any} r */
const plainResult = (r) => {
  if (!r) return null;
  const rest = { ...r };
  delete rest.heat;
  return rest;
};

/** @type {import('../app/host/page.js').PageModule} */
export default {
  camera: false,
  mount(ctx) {
    const exercise = exerciseOfPage(ctx.params.get('p'));
    if (!exercise) throw new Error(`no exercise for page ${ctx.params.get('p')}`);
    const { scene } = ctx;
    const grader = createGrader(scene, exercise);
    const shown = exercise.checks.filter((c) => c.shown);
    const { values: params } = ctx.declare(
      [
        {
          key: 'check',
          type: 'choice',
          value: shown[0].id,
          options: shown.map((c) => ({ value: c.id, label: c.label })),
          label: { pt: 'vista mostrada', en: 'view shown' },
        },
      ],
      { changed: () => ctx.invalidate() },
    );
    const student = () => scene.programFiles(exercise.student.vertex, exercise.student.fragment);
    const views = createViews(ctx, 2, 1, [
      { pt: 'o seu shader', en: 'your shader' },
      { pt: 'o esperado', en: 'expected' },
    ]);

    // The text column: the task, the checks, the buttons, the result.
    const text = ctx.text;
    text.className = 'text exercise';
    const head = el('p', { class: 'exercise-slide' }, text);
    const back = el('a', { href: `page.html?p=${encodeURIComponent(exercise.page)}` }, head);
    ctx.bindText(back, {
      pt: `Slide “${exercise.slide}”: a página que o ensina`,
      en: `Slide “${exercise.slideEn}”: the page that teaches it`,
    });
    ctx.bindLecture(text, TASKS[exercise.id]).classList.add('task');
    const actions = el('div', { class: 'exercise-actions' }, text);
    const edit = el('button', { type: 'button', 'data-testid': 'open-editor' }, actions);
    ctx.bindText(edit, { pt: 'Editar o shader', en: 'Edit the shader' });
    edit.addEventListener('click', () => ctx.edits.openEditor(), { signal: ctx.signal });
    const check = el('button', { type: 'button', class: 'check', 'data-testid': 'check' }, actions);
    ctx.bindText(check, { pt: 'Verificar', en: 'Check' });
    const nameLabel = el('label', { class: 'student-name' }, actions);
    const nameText = el('span', {}, nameLabel);
    ctx.bindText(nameText, { pt: 'seu nome (na submissão)', en: 'your name (for the submission)' });
    const name = /** @type {HTMLInputElement} */ (
      el(
        'input',
        { type: 'text', maxlength: '120', autocomplete: 'name', 'data-testid': 'student' },
        nameLabel,
      )
    );
    const exportButton = el('button', { type: 'button', 'data-testid': 'export' }, actions);
    ctx.bindText(exportButton, { pt: 'Exportar submissão', en: 'Export submission' });
    const linkButton = el('button', { type: 'button', 'data-testid': 'submission-link' }, actions);
    ctx.bindText(linkButton, { pt: 'Copiar link da submissão', en: 'Copy submission link' });
    const resetButton = el('button', { type: 'button', 'data-testid': 'start-again' }, actions);
    ctx.bindText(resetButton, { pt: 'Recomeçar', en: 'Start again' });
    const verdict = el('p', { class: 'verdict', role: 'status', 'data-testid': 'verdict' }, text);
    const advice = el('p', { class: 'advice', 'data-testid': 'advice' }, text);
    const table = el('table', { class: 'results', 'data-testid': 'results' }, text);
    const filesLine = el('p', { class: 'exercise-files' }, text);
    ctx.bindText(filesLine, {
      pt: `Você edita: ${exercise.files.map((f) => `shaders/${f}`).join(', ')} (botão “Editar o shader”).`,
      en: `You edit: ${exercise.files.map((f) => `shaders/${f}`).join(', ')} (the “Edit the shader” button).`,
    });
    // For the student, the rule in one sentence; how it was set, for the lecturer, folded.
    const share = (100 * exercise.tolerance.share).toFixed(1);
    const tol = el('p', { class: 'tolerance' }, text);
    ctx.bindText(
      tol,
      numbersIn({
        pt: `Uma verificação passa quando no máximo ${share} % dos pixels diferem da solução por mais de ${exercise.tolerance.levels} níveis (de 255) num canal, e nenhum é NaN ou infinito. As verificações ocultas não são mostradas: um shader ajustado só às vistas visíveis não passa.`,
        en: `A check passes when at most ${share} % of the pixels differ from the solution's by more than ${exercise.tolerance.levels} levels (of 255) in a channel, and none is NaN or infinite. The hidden checks are not shown: a shader tuned to the visible views does not pass.`,
      }),
    );
    const how = el('details', { class: 'tolerance' }, text);
    ctx.bindText(el('summary', {}, how), {
      pt: 'Como essa tolerância foi medida (para o professor)',
      en: 'How this tolerance was measured (for the lecturer)',
    });
    // (Written in each language's own numbers.)
    ctx.bindText(el('p', {}, how), exercise.tolerance.why);

    const progress = loadProgress(exercise.id);
    // A submission link carries the name beside the texts (the texts open in the editor).
    name.value = new URLSearchParams(location.hash.slice(1)).get('student') ?? progress.name;
    name.addEventListener(
      'input',
      () => saveProgress(exercise.id, { ...loadProgress(exercise.id), name: name.value }),
      { signal: ctx.signal },
    );
    /** The last result shown (with heat maps when computed on this load). @type {any} */
    let last = progress.result;

    /** The texts graded: the exercise's files as the student has them now. */
    const texts = () =>
      Object.fromEntries(
        exercise.files.map((f) => /** @type {[string, string]} */ ([f, ctx.edits.text(f)])),
      );

    function show(/** @type {any} */ r, { stale = false } = {}) {
      table.replaceChildren();
      advice.replaceChildren();
      if (!r) {
        ctx.bindText(verdict, {
          pt: 'Ainda não verificado: escreva o shader e aperte “Verificar”.',
          en: 'Not checked yet: write the shader and press “Check”.',
        });
        verdict.className = 'verdict';
        return;
      }
      if (!r.compiled) {
        verdict.className = 'verdict fail';
        ctx.bindText(verdict, {
          pt: `Não compila: ${r.diagnostics.join(' · ')}`,
          en: `Does not compile: ${r.diagnostics.join(' · ')}`,
        });
        return;
      }
      const passed = r.checks.filter((/** @type {any} */ c) => c.pass).length;
      verdict.className = `verdict ${r.pass ? 'pass' : 'fail'}`;
      ctx.bindText(
        verdict,
        r.pass
          ? {
              pt: `Correto: ${passed} de ${r.checks.length} verificações passam (nota ${r.score}).${stale ? ' (resultado guardado)' : ''}`,
              en: `Correct: ${passed} of ${r.checks.length} checks pass (score ${r.score}).${stale ? ' (stored result)' : ''}`,
            }
          : {
              pt: `Ainda não: ${passed} de ${r.checks.length} verificações passam (nota ${r.score}).${stale ? ' (resultado guardado)' : ''}`,
              en: `Not yet: ${passed} of ${r.checks.length} checks pass (score ${r.score}).${stale ? ' (stored result)' : ''}`,
            },
      );
      if (r.capped) {
        ctx.bindText(el('span', { 'data-testid': 'capped' }, advice), {
          pt: `Um laço seu passou de ${LOOP_CAP} iterações em ${r.capped} pixels: o site o interrompeu (numa GPU ele não terminaria, e o navegador travaria). Dê ao laço um fim. `,
          en: `A loop of yours ran past ${LOOP_CAP} iterations at ${r.capped} pixels: the site stopped it (on a GPU it would not end, and the browser would hang). Give the loop an end. `,
        });
      }
      if (r.mistake) {
        const s = el('span', { 'data-testid': 'mistake', 'data-mistake': r.mistake.id }, advice);
        ctx.bindText(s, r.mistake.says);
        advice.append(' ');
        const a = el(
          'a',
          { href: `page.html?p=${encodeURIComponent(r.mistake.link.page)}` },
          advice,
        );
        ctx.bindText(a, r.mistake.link.label);
      } else if (r.where) {
        ctx.bindText(el('span', {}, advice), r.where);
      }
      tableHead(ctx, table, [
        { pt: 'verificação', en: 'check' },
        { pt: 'resultado', en: 'result' },
        { pt: 'pixels errados', en: 'pixels off' },
        { pt: 'maior erro (níveis)', en: 'largest error (levels)' },
        { pt: 'NaN/inf', en: 'NaN/inf' },
        { pt: 'onde difere', en: 'where it differs' },
      ]);
      r.checks.forEach((/** @type {any} */ c, /** @type {number} */ i) => {
        const tr = el('tr', { 'data-check': c.id, 'data-pass': String(c.pass) }, table);
        ctx.bindText(el('td', {}, tr), c.label);
        ctx.bindText(
          el('td', { class: c.pass ? 'pass' : 'fail' }, tr),
          c.pass ? { pt: 'passa', en: 'pass' } : { pt: 'falha', en: 'fail' },
        );
        numberCell(ctx, tr, `${(100 * c.share).toFixed(2)} %`);
        numberCell(ctx, tr, c.maxError.toFixed(1));
        numberCell(ctx, tr, String(c.nonFinite));
        const td = el('td', {}, tr);
        const heat = r.heat?.[i];
        if (heat) {
          const cv = /** @type {HTMLCanvasElement} */ (
            el(
              'canvas',
              { width: String(r.size), height: String(r.size), class: 'heat', role: 'img' },
              td,
            )
          );
          cv.setAttribute(
            'aria-label',
            ctx.t({
              pt: 'mapa de erro: vermelho onde difere, magenta NaN',
              en: 'error map: red where it differs, magenta NaN',
            }),
          );
          const g = cv.getContext('2d');
          // The picture was read bottom row first (GL): drawn the right way up.
          const img = new ImageData(r.size, r.size);
          for (let y = 0; y < r.size; y++)
            img.data.set(
              heat.subarray((r.size - 1 - y) * r.size * 4, (r.size - y) * r.size * 4),
              y * r.size * 4,
            );
          g?.putImageData(img, 0, 0);
        } else ctx.bindText(td, { pt: '(verifique de novo)', en: '(check again)' });
      });
    }
    show(last, { stale: true });

    /** Grade the texts now (the page's Check, the grader's call). @param {Record<string, string>} t */
    const gradeTexts = (t) => grader.grade(t);
    check.addEventListener(
      'click',
      () => {
        const r = gradeTexts(texts());
        last = r;
        saveProgress(exercise.id, { name: name.value, result: plainResult(r) });
        show(r);
        ctx.invalidate();
      },
      { signal: ctx.signal },
    );
    const submission = () =>
      makeSubmission({
        exercise: exercise.id,
        student: name.value,
        site: SITE_VERSION,
        texts: texts(),
        result: plainResult(last),
      });
    exportButton.addEventListener(
      'click',
      () => {
        const s = submission();
        const blob = new Blob([JSON.stringify(s, null, 2)], { type: 'application/json' });
        const a = /** @type {HTMLAnchorElement} */ (
          el('a', { href: URL.createObjectURL(blob), download: submissionFileName(s) })
        );
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 1000);
      },
      { signal: ctx.signal },
    );
    linkButton.addEventListener(
      'click',
      async () => {
        const url = new URL(location.href);
        url.hash = encodeSubmissionLink(submission());
        try {
          await navigator.clipboard.writeText(url.href);
          ctx.status({ pt: 'Link da submissão copiado.', en: 'Submission link copied.' }, 'info');
        } catch {
          ctx.status(
            { pt: `Link da submissão: ${url.href}`, en: `Submission link: ${url.href}` },
            'info',
          );
        }
      },
      { signal: ctx.signal },
    );
    resetButton.addEventListener(
      'click',
      () => {
        ctx.edits.set(Object.fromEntries(exercise.files.map((f) => [f, originalText(f)])));
        last = null;
        saveProgress(exercise.id, { name: name.value, result: null });
        show(null);
        ctx.invalidate();
      },
      { signal: ctx.signal },
    );
    // The student's program is a live handle from the start: the editor lists its files even
    // when opened before the first frame.
    student();

    const checkOf = () => shown.find((c) => c.id === params.check) ?? shown[0];
    return {
      params,
      lessonFile: () => exercise.lesson ?? exercise.files[exercise.files.length - 1],
      draw() {
        scene.clear();
        const rects = views.layout();
        const c = checkOf();
        grader.harness.draw(student(), c, rects[0]);
        grader.harness.draw(grader.solution, c, rects[1]);
        views.place();
      },
      /** For tests and the grader: grade these texts, without heat maps. */
      grade: (/** @type {Record<string, string>} */ t) => plainResult(gradeTexts(t)),
      exercise,
      /** A shader file's text as the site has it (tests send a variant as the student's). */
      textOf: originalText,
      pageId: exercisePageId(exercise.id),
      dispose() {
        grader.dispose();
      },
    };
  },
};
