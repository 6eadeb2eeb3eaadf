/**
 * No shader can lock a student out, tried through the real editor (typing and pasting): every loop
 * of the student's text is capped (and the cap reported), a frame that never finishes is reported
 * without blocking the page, an edit whose first frame never finished is not run again on the next
 * load, a broken shader can be shared, and the editor offers only real files. A frame still
 * running is said while it runs.
 */
import { describe, it, expect, afterEach } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas, diffImages } from '../support/images.js';

/** @type {import('puppeteer-core').Page[]} */
const opened = [];
afterEach(async () => {
  const p = opened[0];
  if (p && !p.isClosed()) await p.evaluate(() => localStorage.clear());
  for (const q of opened.splice(0)) if (!q.isClosed()) await q.close();
});
/**
 * A page as a student on a phone who asked for reduced motion sees it: the playground's canvas is
 * small and still (it draws when something changes), which keeps capped loops cheap to test.
 */
async function open(/** @type {string} */ path) {
  const r = await openPage(path, { width: 390, height: 844, reducedMotion: true });
  opened.push(r.page);
  return r;
}

/** Open the editor (the button a student clicks) and choose `file` in its list, if given. */
async function openEditor(/** @type {import('puppeteer-core').Page} */ page, file = '') {
  await page.click('[data-testid=edit]');
  await page.waitForSelector('[data-testid=editor] .cm-content');
  if (file) await page.select('[data-testid=file]', file);
}

/** Click on the code's first line as a student does, and wait until the editor has the focus. */
async function focusEditor(/** @type {import('puppeteer-core').Page} */ page) {
  await page.click('.cm-content .cm-line');
  await page.waitForSelector('.cm-editor.cm-focused');
}

/**
 * Select all and paste `text` into the editor as a clipboard paste does, then wait for the
 * debounced compile to have run.
 */
async function paste(
  /** @type {import('puppeteer-core').Page} */ page,
  /** @type {string} */ text,
) {
  const before = await page.evaluate(() => window.__lab.editor.compiles);
  await focusEditor(page);
  await page.keyboard.down('Control');
  await page.keyboard.press('a');
  await page.keyboard.up('Control');
  await page.waitForFunction(() => window.__lab.editor.allSelected);
  await page.$eval(
    '.cm-content',
    (el, t) => {
      const data = new DataTransfer();
      data.setData('text/plain', t);
      el.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
    },
    text,
  );
  await page.waitForFunction((n) => window.__lab.editor.compiles > n, {}, before);
}

const BOOK_LOOP = `#ifdef GL_ES
precision highp float;
#endif
uniform vec2 u_resolution;
void main() {
  float a = 0.0;
  for (highp int i = 0; i < 100000000; i++) {
    a += 0.0001;
  }
  gl_FragColor = vec4(fract(a), gl_FragCoord.xy / u_resolution, 1.0);
}
`;

/** Heavy but finite: every pixel runs its loop to the cap, each iteration costly. */
const HEAVY = `#ifdef GL_ES
precision highp float;
#endif
uniform vec2 u_resolution;
void main() {
  vec2 p = gl_FragCoord.xy / u_resolution;
  float a = 0.0;
  for (highp int i = 0; i < 100000; i++) {
    a += sin(a + p.x * float(i)) * cos(p.y + a) + pow(abs(a) + 1.0, 0.5);
    a += sin(a * 1.1) * cos(a * 0.9 + p.x) + pow(abs(a) + 2.0, 0.3) + exp(-abs(a)) + log(abs(a) + 1.0);
  }
  gl_FragColor = vec4(fract(a), p, 1.0);
}
`;

const SHADERTOY_WHILE = `void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
  float t = 0.0;
  while (true) {
    t += 1.0;
    if (iTime > 1e9) break; // the exit never comes
  }
  fragColor = vec4(fragCoord / iResolution.xy, fract(t / 1000.0), 1.0);
}
`;

describe('the loop guard', () => {
  // The loop index is highp: a 10^8 bound does not fit a mediump int, and llvmpipe (like many
  // phones) computes a fragment shader's mediump int in 16 bits, where `int i < 100000000` never
  // runs at all (measured: a = 0). Sessions 4 to 6 read that as the guard failing there (it.fails);
  // with the index able to reach the bound, the guard caps it on both renderers.
  it('a for loop of 10^8 iterations in the Book of Shaders file finishes, capped, and says so', async () => {
    const { page, errors } = await open('page.html?p=playground&lang=en&example=book');
    await openEditor(page);
    // The lesson's file opens first.
    expect(
      await page.$eval('[data-testid=file]', (s) => /** @type {HTMLSelectElement} */ (s).value),
    ).toBe('playground/book.frag');
    const verified = await page.evaluate(() => window.__lab.editsVerified ?? 0);
    await paste(page, BOOK_LOOP);
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    await page.waitForFunction((n) => (window.__lab.editsVerified ?? 0) > n, {}, verified);
    await page.waitForFunction(() => window.__lab.cappedPixels !== undefined);
    // Every pixel of the canvas ran the loop to the cap.
    expect(await page.evaluate(() => window.__lab.cappedPixels)).toBe(
      await page.$eval(
        'canvas',
        (c) =>
          /** @type {HTMLCanvasElement} */ (c).width * /** @type {HTMLCanvasElement} */ (c).height,
      ),
    );
    expect(await page.$eval('[data-testid=gpu-notice]', (e) => e.textContent)).toMatch(
      /A loop in your shader stopped after 1000 iterations/,
    );
    expect(await page.$eval('.stage .status', (e) => e.textContent)).toMatch(/stopped after 1000/);
    // An error after the loop is reported at the student's own line (the guard adds no line).
    await paste(page, BOOK_LOOP.replace('gl_FragColor = vec4(', 'gl_FragColor = Vec4('));
    const line = BOOK_LOOP.split('\n').findIndex((l) => l.includes('gl_FragColor')) + 1;
    expect(await page.$eval('[data-testid=messages]', (e) => e.textContent)).toContain(
      `playground/book.frag:${line}: error`,
    );
    expect(errors).toEqual([]);
  });

  it('an int index with a bound past mediump int gets a warning at its line', async () => {
    const { page, errors } = await open('page.html?p=playground&lang=en&example=book');
    await openEditor(page);
    await paste(page, BOOK_LOOP.replace('highp int i', 'int i'));
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    const line = BOOK_LOOP.split('\n').findIndex((l) => l.includes('for (')) + 1;
    const warning = await page.$eval('[data-testid=messages] li.warning', (e) => [
      e.getAttribute('data-line'),
      e.textContent,
    ]);
    expect(warning[0]).toBe(String(line));
    expect(warning[1]).toMatch(/mediump int.*declare it 'highp int i'/);
    expect(errors).toEqual([]);
  });

  it('a frame still running is said while it runs, without blocking the page, and cleared when it ends', async () => {
    // A heavy shader that finishes (every loop capped at 1000 iterations, each costly), on the
    // desktop playground, which animates; a frame counts as late after 50 ms.
    const r = await openPage('page.html?p=playground&lang=en&example=book&lateMs=50', {
      width: 1280,
      height: 800,
    });
    opened.push(r.page);
    const { page, errors } = r;
    await openEditor(page);
    const verified = await page.evaluate(() => window.__lab.editsVerified ?? 0);
    // Not within 2 s of the navigation: a second after it, the renderer tears down the last
    // document's compositor (Chromium's WidgetBase::Shutdown; the tab was another test's), and that
    // waits for the GPU process, which on SwiftShader waits for the heavy frame: the page is held
    // for the rest of the frame, and no page can be heard then (traced: ProxyMain::Stop, 1840 ms of
    // a 1920 ms frame, from 59 ms after its fence; a failing run went 1914 ms, the whole frame,
    // without a check). On a quiet machine the edit's frame came at 0.9 s, inside that second. A student does not leave a page and run a heavy edit in the next
    // one within it, so this is the browser's teardown kept out, not the page's own behaviour.
    await page.waitForFunction(() => performance.now() > 2000);
    // Said while the frame runs: a record the page keeps (an observer installed before the edit)
    // holds the first "not finished" notice with the verified count and status line at that
    // moment, so a test's poll that comes late under load cannot miss it.
    await page.evaluate(() => {
      const notice = /** @type {HTMLElement} */ (
        document.querySelector('[data-testid=gpu-notice]')
      );
      const rec = /** @type {any} */ ({ seen: false, longTasks: [] });
      /** @type {any} */ (window).__lateNotice = rec;
      // What held the page, if anything did: its long tasks from here on (for the message).
      new PerformanceObserver((list) => {
        for (const e of list.getEntries())
          rec.longTasks.push(`${Math.round(e.duration)} ms at ${Math.round(e.startTime)}`);
      }).observe({ type: 'longtask' });
      new MutationObserver((_, obs) => {
        if (!/has not finished after \d+\.\d s/.test(notice.textContent ?? '')) return;
        Object.assign(rec, {
          seen: true,
          notice: notice.textContent,
          verified: window.__lab.editsVerified ?? 0,
          status: document.querySelector('.stage .status')?.textContent,
        });
        obs.disconnect();
      }).observe(notice, { childList: true, characterData: true, subtree: true });
    });
    await paste(page, HEAVY);
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    // Whichever comes first; the record says whether the page's own timer spoke while the frame
    // was still unverified (the page was not blocked by it).
    const seen = await page.waitForFunction(
      (n) => /** @type {any} */ (window).__lateNotice.seen || (window.__lab.editsVerified ?? 0) > n,
      { polling: 50, timeout: 60_000 },
      verified,
    );
    await seen.dispose();
    const at = await page.evaluate(() => ({
      .../** @type {any} */ (window).__lateNotice,
      frameMs: window.__lab.editedFrameMs,
      heldMs: window.__lab.editedFrameHeldMs,
      now: Math.round(performance.now()),
    }));
    // The page's own checks of the frame's fence are about 50 ms apart when nothing holds it: a
    // gap as long as the frame says something held the page (the browser's own waits, such as
    // the teardown above, show in no long task; the page's own do).
    expect(
      at.seen,
      `no "not finished" notice; the frame took ${at.frameMs} ms, the page went ${at.heldMs} ms without checking it; long tasks: ${at.longTasks.join(', ') || 'none'} (now ${at.now})`,
    ).toBe(true);
    expect(at.notice).toMatch(/has not finished after/);
    expect(at.verified).toBe(verified);
    expect(at.status).toMatch(/has not finished after/);
    // When the frame finished, the edit is trusted and the message goes.
    await page.waitForFunction(
      (n) => (window.__lab.editsVerified ?? 0) > n,
      { timeout: 120_000 },
      verified,
    );
    await page.waitForFunction(
      () =>
        !/has not finished/.test(
          document.querySelector('[data-testid=gpu-notice]')?.textContent ?? '',
        ),
    );
    expect(errors).toEqual([]);
  });

  it('while (true) with a uniform exit in the Shadertoy file finishes, capped, and says so', async () => {
    const { page, errors } = await open('page.html?p=playground&lang=en&example=shadertoy');
    await openEditor(page);
    expect(
      await page.$eval('[data-testid=file]', (s) => /** @type {HTMLSelectElement} */ (s).value),
    ).toBe('playground/shadertoy.frag');
    await paste(page, SHADERTOY_WHILE);
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    await page.waitForFunction(() => window.__lab.cappedPixels > 0);
    expect(await page.$eval('[data-testid=gpu-notice]', (e) => e.textContent)).toMatch(
      /stopped after 1000 iterations/,
    );
    // A loop that ends by itself is not reported.
    await paste(page, SHADERTOY_WHILE.replace('iTime > 1e9', 't > 10.0'));
    await page.waitForFunction(() => window.__lab.cappedPixels === 0);
    expect(await page.$eval('[data-testid=gpu-notice]', (e) => e.textContent)).toBe('');
    expect(errors).toEqual([]);
  });
});

describe('locked out no more', () => {
  it('an edit whose first frame never finished is not run on the next load; its text is in the editor', async () => {
    const base = 'page.html?p=playground&capture&example=book';
    const { page } = await open(base);
    const original = await captureCanvas(page);
    // What a tab that froze on its first frame with an edit leaves behind.
    await page.evaluate(
      (text) => {
        localStorage.setItem('shading-lab:edit:playground:playground/book.frag', text);
        localStorage.setItem('shading-lab:unverified:playground', '1');
      },
      BOOK_LOOP.replace('a += 0.0001;', 'a += 0.0001; // mine'),
    );
    const again = await open(base.replace('&capture', '&capture&lang=en'));
    // (capture mode shows no message; the same load without capture does)
    expect(diffImages(await captureCanvas(again.page), original).diffPixels).toBe(0);
    const plain = await open('page.html?p=playground&lang=en');
    await plain.page.waitForSelector('[data-testid=held]');
    expect(await plain.page.$eval('.stage .status', (e) => e.textContent)).toMatch(
      /Your edits were not run: last time their first frame never finished/,
    );
    expect(await plain.page.evaluate(() => window.__lab.editor.text)).toContain('// mine');
    // Fixing it (typing) compiles and runs it again; once its frame finished it is trusted.
    const compiles = await plain.page.evaluate(() => window.__lab.editor.compiles);
    await focusEditor(plain.page);
    await plain.page.keyboard.press('End');
    await plain.page.keyboard.type(' ');
    await plain.page.waitForFunction((n) => window.__lab.editor.compiles > n, {}, compiles);
    expect(await plain.page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    await plain.page.waitForFunction(() => window.__lab.editsVerified > 0);
    expect(
      await plain.page.evaluate(() => localStorage.getItem('shading-lab:unverified:playground')),
    ).toBeNull();
    expect(again.errors).toEqual([]);
    expect(plain.errors).toEqual([]);
  });
});

describe('the editor offers what a student can use', () => {
  it('no <prelude>/<epilogue> entries; every file in the list opens with no error', async () => {
    const { page, errors } = await open('page.html?p=playground&capture&example=shadertoy');
    await openEditor(page);
    const files = await page.$$eval('[data-testid=file] option', (os) =>
      os.map((o) => /** @type {HTMLOptionElement} */ (o).value),
    );
    expect(files.filter((f) => f.startsWith('<'))).toEqual([]);
    for (const f of files) {
      await page.select('[data-testid=file]', f);
      expect(await page.evaluate(() => window.__lab.editor.file)).toBe(f);
    }
    expect(errors).toEqual([]);
  });

  it('"Share link" carries the text in the editor, broken or not, and says when it does not compile', async () => {
    const { page } = await open('page.html?p=blinn-phong&lang=en&preset=studio');
    await openEditor(page, 'phong.frag');
    const text = await page.evaluate(() => window.__lab.editor.text);
    const broken = text.replace('void main', 'void mian');
    await paste(page, broken);
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(false);
    await page.click('[data-testid=share]');
    expect(
      await page.$eval('[data-testid=share-note]', (e) => !(/** @type {HTMLElement} */ (e).hidden)),
    ).toBe(true);
    const url = await page.$eval(
      '[data-testid=share-url]',
      (e) => /** @type {HTMLInputElement} */ (e).value,
    );
    const other = await open(url.replace(/^https?:\/\/[^/]+\//, ''));
    expect(await other.page.$eval('.stage .status', (e) => e.textContent)).toMatch(
      /The shared link's shader does not compile/,
    );
    await openEditor(other.page, 'phong.frag');
    expect(await other.page.evaluate(() => window.__lab.editor.text)).toContain('void mian');
    expect(other.errors).toEqual([]);
  });

  it('after a recompile the pipeline panel offers no control for what the page sets', async () => {
    const { page, errors } = await open('page.html?p=blinn-phong&lang=en&preset=studio');
    await openEditor(page, 'phong.frag');
    const text = await page.evaluate(() => window.__lab.editor.text);
    await paste(page, `${text}\n// a comment\n`);
    expect(await page.evaluate(() => window.__lab.editor.lastResult.ok)).toBe(true);
    const free = await page.$$eval('[data-testid=pipeline] .lil-name', (ns) =>
      ns.map((n) => n.textContent),
    );
    expect(
      free.filter((n) => /Product|shininess|Position|modelView|projection/.test(n ?? '')),
    ).toEqual([]);
    expect(errors).toEqual([]);
  });
});
