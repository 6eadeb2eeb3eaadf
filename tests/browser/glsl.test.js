/**
 * The editor's GLSL ES tables are true to this browser's compiler: a call of every built-in
 * function (arguments of the signature's types, the result stored as its return type) compiles in
 * each version it is listed for and fails in the other; every built-in variable likewise. And the
 * editor offers them, with signatures, next to the student's own names, and not desktop-only GLSL.
 */
import { describe, it, expect, afterAll } from 'vitest';
import { openPage } from '../support/pages.js';
import { GLSL_FUNCTIONS, GLSL_VARIABLES, functionName } from '../../src/app/editor/glsl.js';

/** A value of each type the tables use (genType and friends taken at size 3). */
const VALUE = {
  genType: 'vec3(0.5)',
  genIType: 'ivec3(1)',
  genUType: 'uvec3(1u)',
  genBType: 'bvec3(true)',
  float: '0.5',
  int: '0',
  uint: '1u',
  bool: 'true',
  vec: 'vec3(0.5)',
  vec2: 'vec2(0.5)',
  vec3: 'vec3(0.5)',
  vec4: 'vec4(0.5)',
  ivec2: 'ivec2(0)',
  bvec: 'bvec3(true)',
  mat: 'mat3(1.0)',
  mat3: 'mat3(1.0)',
  sampler2D: 's2',
  samplerCube: 'sc',
  'out genType': 'o3',
};
/** The GLSL type a table type stands for here. */
const TYPE = {
  genType: 'vec3',
  genIType: 'ivec3',
  genUType: 'uvec3',
  genBType: 'bvec3',
  vec: 'vec3',
  bvec: 'bvec3',
  mat: 'mat3',
};

/** `ret name(args)` -> a statement that calls it and keeps the result. */
function callOf(/** @type {string} */ sig) {
  const m = /^(\w+) (\w+)\((.*)\)$/.exec(sig);
  if (!m) throw new Error(`bad signature ${sig}`);
  const args = m[3].split(', ').map((a) => {
    const type = a.replace(/ \w+$/, '');
    const v = VALUE[/** @type {keyof typeof VALUE} */ (type)];
    if (!v) throw new Error(`no value for ${type} in ${sig}`);
    return v;
  });
  return `${TYPE[/** @type {keyof typeof TYPE} */ (m[1])] ?? m[1]} r = ${m[2]}(${args.join(', ')});`;
}

/** A whole shader of `version` for `stage` whose main runs `body`. */
function shader(
  /** @type {'100'|'300'} */ version,
  /** @type {'vertex'|'fragment'} */ stage,
  /** @type {string} */ body,
  { writesColor = true } = {},
) {
  const es3 = version === '300';
  const head = `${es3 ? '#version 300 es\n' : ''}precision highp float;\nprecision highp int;\nuniform sampler2D s2;\nuniform samplerCube sc;\n`;
  if (stage === 'vertex')
    return `${head}${es3 ? 'in' : 'attribute'} vec4 p;\nvoid main() {\n  vec3 o3;\n  ${body}\n  gl_Position = p;\n}\n`;
  const color = !writesColor ? '' : es3 ? 'color = vec4(1.0);' : 'gl_FragColor = vec4(1.0);';
  return `${head}${es3 ? 'out vec4 color;\n' : ''}void main() {\n  vec3 o3;\n  ${body}\n  ${color}\n}\n`;
}

/** @type {import('puppeteer-core').Page|null} */
let page = null;
afterAll(async () => {
  if (page && !page.isClosed()) await page.close();
});

/** Compile each source in a WebGL 2 context of its own page; the info log of each ('' if fine). */
async function compileAll(/** @type {{ stage: string, src: string }[]} */ jobs) {
  if (!page) ({ page } = await openPage('index.html', { waitReady: false }));
  return page.evaluate((list) => {
    const gl = /** @type {WebGL2RenderingContext} */ (
      document.createElement('canvas').getContext('webgl2')
    );
    return list.map(({ stage, src }) => {
      const s = /** @type {WebGLShader} */ (
        gl.createShader(stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER)
      );
      gl.shaderSource(s, src);
      gl.compileShader(s);
      const ok = gl.getShaderParameter(s, gl.COMPILE_STATUS);
      const log = ok ? '' : gl.getShaderInfoLog(s) || 'failed';
      gl.deleteShader(s);
      return log;
    });
  }, jobs);
}

/**
 * Compile every job; the ones whose outcome is not the one wanted, with the compiler's first
 * line where it failed.
 * @param {{ stage: string, src: string, what: string, want: boolean }[]} jobs
 */
async function mismatches(jobs) {
  const logs = await compileAll(jobs);
  return jobs
    .map((j, i) => ({ ...j, log: logs[i] }))
    .filter((j) => (j.log === '') !== j.want)
    .map((j) => `${j.what}: ${j.want ? j.log.split('\n')[0] : 'compiled'}`);
}

describe('GLSL ES completion tables', () => {
  it('every built-in function compiles in the versions listed, and only there', async () => {
    /** @type {{ stage: string, src: string, what: string, want: boolean }[]} */
    const jobs = [];
    for (const f of GLSL_FUNCTIONS)
      for (const v of /** @type {const} */ (['100', '300'])) {
        const stage = f.stage ?? 'fragment';
        jobs.push({
          stage,
          src: shader(v, stage, callOf(f.sig)),
          what: `${functionName(f.sig)} in ES ${v}`,
          want: f.versions.includes(v),
        });
      }
    expect(await mismatches(jobs)).toEqual([]);
    expect(jobs.length).toBeGreaterThan(150);
  });

  it('every built-in variable exists in its stage and versions, and only there', async () => {
    const outputs = new Set(['gl_Position', 'gl_PointSize', 'gl_FragColor', 'gl_FragDepth']);
    /** @type {{ stage: string, src: string, what: string, want: boolean }[]} */
    const jobs = [];
    for (const [name, type, stage, versions] of GLSL_VARIABLES)
      for (const v of /** @type {const} */ (['100', '300'])) {
        const value = type === 'float' ? '1.0' : `${type}(1.0)`;
        const body =
          name === 'gl_FragData'
            ? 'gl_FragData[0] = vec4(1.0);'
            : outputs.has(name)
              ? `${name} = ${value};`
              : `${type} t = ${name};`;
        const own = name === 'gl_FragColor' || name === 'gl_FragData';
        jobs.push({
          stage,
          src: shader(v, stage, body, { writesColor: !own }),
          what: `${name} in ES ${v}`,
          want: versions.includes(v),
        });
      }
    expect(await mismatches(jobs)).toEqual([]);
  });
});

describe('completion in the editor', () => {
  it("offers built-ins with their signature and the student's names, not desktop GLSL", async () => {
    const { page: p } = await openPage('page.html?p=blinn-phong&capture');
    try {
      await p.click('[data-testid=edit]');
      await p.waitForFunction('window.__lab.editor');
      await p.evaluate(() => window.__lab.editor.showFile('phong.frag'));
      const original = await p.evaluate(() => window.__lab.editor.text);
      let info = '';
      /**
       * Type `word` at the end of the file and read the completion list (and, when `withInfo`,
       * the info panel of the selected option into `info`).
       */
      const offered = async (/** @type {string} */ word, withInfo = false) => {
        // The file as it was, and a new line to type on (earlier words would be offered too).
        await p.evaluate((text) => {
          const e = window.__lab.editor;
          e.setText(e.file, `${text}\n`);
        }, original);
        await p.click('.cm-content');
        await p.keyboard.down('Control');
        await p.keyboard.press('End');
        await p.keyboard.up('Control');
        await p.keyboard.type(word, { delay: 20 });
        // Until the completion has settled: a list shown, or none to show (no fixed wait).
        await p.waitForFunction(
          (needInfo) =>
            window.__lab.editor.completion === null ||
            (window.__lab.editor.completion === 'active' &&
              document.querySelector('.cm-tooltip-autocomplete li') &&
              (!needInfo || document.querySelector('.cm-completionInfo'))),
          {},
          withInfo,
        );
        const items = await p.$$eval('.cm-tooltip-autocomplete li', (lis) =>
          lis.map((li) => ({
            label: li.querySelector('.cm-completionLabel')?.textContent ?? '',
            detail: li.querySelector('.cm-completionDetail')?.textContent ?? '',
          })),
        );
        // The info panel beside the list describes the selected (first) option.
        info = await p.$eval('.cm-completionInfo', (e) => e.textContent ?? '').catch(() => '');
        await p.keyboard.press('Escape');
        return items;
      };
      const norm = await offered('normali');
      expect(norm).toContainEqual({ label: 'normalize', detail: 'genType normalize(genType x)' });
      const fetch = await offered('texelF');
      expect(fetch.map((i) => i.label)).toContain('texelFetch');
      // A uniform declared in the student's file, offered from the document.
      const own = await offered('diffuseP');
      expect(own.map((i) => i.label)).toContain('diffuseProduct');
      // Desktop GLSL that WebGL rejects is not offered (the legacy mode offered it).
      const desk = await offered('ftransfor');
      expect(desk.map((i) => i.label)).not.toContain('ftransform');
      // Versions and stage, in the page's language.
      await offered('texture2DL', true);
      expect(info).toBe('GLSL ES 1.00; vertex shaders only');
      await p.click('button[data-testid="lang"]');
      await offered('texture2DL', true);
      expect(info).toBe('GLSL ES 1.00; só no vertex shader');
      await offered('gl_FrontF', true);
      expect(info).toBe('GLSL ES 1.00, 3.00; no fragment shader');
    } finally {
      await p.close();
    }
  });
});
