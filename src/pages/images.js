/**
 * Images (slide "Imagens"): the frame buffer's content has no format (RGBA, one byte each, no
 * compression); image formats (JPEG, GIF, PNG) are the browser's business, and WebGL has no
 * conversion of its own but takes those formats as textures. A fixed frame of the teapot is
 * read back as bytes, encoded by this browser as PNG, JPEG and WebP (app/imageCodec.js),
 * decoded again into textures, and measured against the raw bytes; an image file from public/
 * (made by the project's own script, src/tools/makeTextures.js) is used as a texture.
 */
import { mat4 } from 'gl-matrix';
import { createTeapot } from '../geometry/teapot.js';
import { createPlane } from '../geometry/quad.js';
import { createLitScene } from '../app/scene/litScene.js';
import { createViews, fitRect } from '../app/scene/viewports.js';
import { createFrameUniforms, updateMatrices } from '../shading/frame.js';
import { material, lightRig } from '../shading/materials.js';
import { uvChecker } from '../shading/patterns.js';
import { byteError } from '../shading/imageFilters.js';
import { bytesToCanvas, encode, decode, textureBitmap } from '../app/measure/imageCodec.js';
import { el, tableHead, numberCell } from '../app/ui/dom.js';
import { numbers } from '../app/ui/i18n.js';
import { createShowPass, SHOW } from '../app/scene/showPass.js';
import { teapotModelMatrix } from './teapot.js';
// The page's text: Markdown a language, beside this file (images/text.pt.md, text.en.md).
import TEXT from './images/text.md';

/** The frame's fixed size (the file sizes do not follow the window). */
const FRAME_WIDTH = 320;
const FRAME_HEIGHT = 240;
/** The image file loaded as a texture (relative: the site runs from any folder). */
const IMAGE_FILE = 'textures/uv-grid.png';
const CODECS = /** @type {const} */ ([
  { name: 'PNG', type: 'image/png', lossy: false },
  { name: 'JPEG', type: 'image/jpeg', lossy: true },
  { name: 'WebP', type: 'image/webp', lossy: true },
]);

/** @type {import('../app/host/page.js').PageModule} */
export default {
  camera: false,
  mount(ctx) {
    const { scene } = ctx;
    const { values: params } = ctx.declare(
      [
        {
          key: 'quality',
          type: 'number',
          value: 0.5,
          min: 0.05,
          max: 1,
          step: 0.05,
          label: { pt: 'qualidade (JPEG, WebP)', en: 'quality (JPEG, WebP)' },
        },
        {
          key: 'difference',
          type: 'boolean',
          value: false,
          label: { pt: 'diferença ×8', en: 'difference ×8' },
        },
      ],
      // A new quality is encoded again; the difference view is only a redraw.
      { changed: () => (params.quality !== encodedQuality ? encodeAll() : ctx.invalidate()) },
    );

    ctx.text.className = 'text';
    const bytesLine = el('p', { 'data-testid': 'raw-bytes' }, ctx.text);
    const table = el('table', { 'data-testid': 'codecs', class: 'numbers' }, ctx.text);
    ctx.bindLecture(ctx.text, TEXT, { bytes: bytesLine, codecs: table });

    const views = createViews(ctx, 2, 2, [
      { pt: 'bytes crus (readPixels)', en: 'raw bytes (readPixels)' },
      { pt: 'JPEG, decodificado', en: 'JPEG, decoded' },
      { pt: 'WebP, decodificado', en: 'WebP, decoded' },
      { pt: `arquivo ${IMAGE_FILE} como textura`, en: `file ${IMAGE_FILE} as a texture` },
    ]);
    const lit = createLitScene(ctx);
    const lights = lightRig('studio');
    const surface = material('red plastic');
    const teapot = createTeapot({ level: 8 });
    const model = teapotModelMatrix(mat4.create());

    // Textures for the decoded files and the image file; until they arrive, the uv checker made
    // by code stands in (and stays, with a message, if the file is missing).
    const placeholder = () => ({ width: 64, height: 64, data: uvChecker(64) });
    const decoded = {
      'image/jpeg': scene.texture(placeholder(), 'JPEG decoded'),
      'image/webp': scene.texture(placeholder(), 'WebP decoded'),
    };
    const file = scene.texture(placeholder(), IMAGE_FILE);

    const show = createShowPass(scene);
    const plane = createPlane(2, 2);
    const planeUniforms = createFrameUniforms(1);
    mat4.lookAt(planeUniforms.view, [0, 1.2, 2.4], [0, 0, 0], [0, 1, 0]);
    mat4.fromXRotation(planeUniforms.model, -0.5);
    const planeTextures = { image: file };
    /** @type {import('../app/scene/scene.js').Item} */
    const planeItem = {
      mesh: plane,
      program: scene.programFiles('rtt/textured.vert', 'rtt/textured.frag'),
      uniforms: {
        modelViewMatrix: planeUniforms.modelViewMatrix,
        projectionMatrix: planeUniforms.projectionMatrix,
      },
      state: { cull: false },
      textures: planeTextures,
      viewport: [0, 0, 1, 1],
      label: 'plane',
    };

    /** The raw frame: rendered once into its target and read back. */
    const raw = new Uint8Array(FRAME_WIDTH * FRAME_HEIGHT * 4);
    /** @type {import('../gl/renderer.js').Target|null} */
    let frame = null;
    function renderFrame() {
      frame = scene.target('frame', FRAME_WIDTH, FRAME_HEIGHT);
      scene.clear(frame);
      lit.begin(lights, surface);
      lit.draw(teapot, [0, 0, FRAME_WIDTH, FRAME_HEIGHT], 'phong', {
        model,
        doubleSided: true,
        target: frame,
        label: 'teapot',
      });
      scene.read(frame, [0, 0, FRAME_WIDTH, FRAME_HEIGHT], raw);
      const hex = (/** @type {number} */ i) =>
        Array.from(raw.subarray(i * 4, i * 4 + 4), (b) => b.toString(16).padStart(2, '0')).join(
          ' ',
        );
      const centre = (FRAME_HEIGHT / 2) * FRAME_WIDTH + FRAME_WIDTH / 2;
      // Numbers in the page's language (307,200 in English, 307.200 in Portuguese).
      const n = numbers(raw.length.toLocaleString('en-US'));
      ctx.bindText(bytesLine, {
        pt: `readPixels: ${FRAME_WIDTH} × ${FRAME_HEIGHT} × 4 = ${n.pt} bytes. Pixel (0, 0): ${hex(0)}; pixel do centro: ${hex(centre)} (R G B A, em hexadecimal).`,
        en: `readPixels: ${FRAME_WIDTH} × ${FRAME_HEIGHT} × 4 = ${n.en} bytes. Pixel (0, 0): ${hex(0)}; centre pixel: ${hex(centre)} (R G B A, in hex).`,
      });
    }

    /** @type {{ name: string, bytes: number|null, rmse: number|null, max: number|null, psnr: number|null, note: string }[]} */
    let results = [];
    let generation = 0;
    let encodedQuality = NaN;
    /** Encode the raw frame with every codec, decode each back, measure; newest call wins. */
    async function encodeAll() {
      ctx.invalidate();
      const mine = ++generation;
      encodedQuality = params.quality;
      const canvas = bytesToCanvas(raw, FRAME_WIDTH, FRAME_HEIGHT);
      /** @type {typeof results} */
      const out = [];
      for (const c of CODECS) {
        try {
          const blob = await encode(canvas, c.type, c.lossy ? params.quality : undefined);
          const d = await decode(blob);
          if (mine !== generation) return;
          const e = byteError(raw, d.bytes);
          out.push({ name: c.name, bytes: blob.size, ...e, note: '' });
          if (c.type !== 'image/png')
            scene.setTextureImage(
              decoded[/** @type {'image/jpeg'|'image/webp'} */ (c.type)],
              d.bitmap,
            );
          d.bitmap.close();
        } catch (err) {
          out.push({
            name: c.name,
            bytes: null,
            rmse: null,
            max: null,
            psnr: null,
            note: String(/** @type {Error} */ (err).message),
          });
        }
      }
      if (mine !== generation) return;
      results = out;
      showTable();
      ctx.invalidate();
    }
    function showTable() {
      tableHead(ctx, table, [
        { pt: 'formato', en: 'format' },
        { pt: 'bytes', en: 'bytes' },
        { pt: 'do cru', en: 'of raw' },
        { pt: 'erro RMS (níveis)', en: 'RMS error (levels)' },
        { pt: 'máx', en: 'max' },
        { pt: 'PSNR', en: 'PSNR' },
      ]);
      const rawRow = el('tr', {}, table);
      for (const v of ['RGBA', raw.length.toLocaleString('en-US'), '100 %', '0', '0', '∞'])
        numberCell(ctx, rawRow, v);
      for (const r of results) {
        const tr = el('tr', {}, table);
        if (r.bytes === null) {
          // A codec this browser lacks: its message, as the browser wrote it.
          el('td', {}, tr).textContent = r.name;
          el('td', { colspan: '5' }, tr).textContent = r.note;
          continue;
        }
        for (const v of [
          r.name,
          r.bytes.toLocaleString('en-US'),
          `${((100 * r.bytes) / raw.length).toFixed(1)} %`,
          /** @type {number} */ (r.rmse).toFixed(2),
          String(r.max),
        ])
          numberCell(ctx, tr, v);
        if (Number.isFinite(r.psnr))
          numberCell(ctx, tr, `${/** @type {number} */ (r.psnr).toFixed(1)} dB`);
        else ctx.bindText(el('td', {}, tr), { pt: '∞ (sem perdas)', en: '∞ (lossless)' });
      }
    }

    /** The image file from public/, as a texture; a clear message if it cannot be had. */
    async function loadFile() {
      try {
        const res = await fetch(IMAGE_FILE);
        if (!res.ok) throw new Error(`HTTP ${res.status}`);
        const bitmap = await textureBitmap(await res.blob());
        scene.setTextureImage(file, bitmap);
        bitmap.close();
      } catch (err) {
        const why = String(/** @type {Error} */ (err).message ?? err);
        ctx.status(
          {
            pt: `Não foi possível carregar ${IMAGE_FILE} (${why}): a textura feita por código fica no lugar.`,
            en: `Could not load ${IMAGE_FILE} (${why}): the texture made by code stands in.`,
          },
          'warn',
        );
      }
      ctx.invalidate();
    }

    /** The frame's 4 : 3 inside each view, letterboxed (rects made once). */
    /** @type {import('../app/scene/viewports.js').Rect[]} */
    const boxes = [
      [0, 0, 1, 1],
      [0, 0, 1, 1],
      [0, 0, 1, 1],
    ];
    const fit = (
      /** @type {import('../app/scene/viewports.js').Rect} */ r,
      /** @type {import('../app/scene/viewports.js').Rect} */ out,
    ) => fitRect(r, FRAME_WIDTH, FRAME_HEIGHT, out);

    renderFrame();
    const settled = Promise.all([encodeAll(), loadFile()]).then(() => undefined);

    return {
      params,
      settled,
      /** The codecs' measurements (tests read them). */
      get codecs() {
        return results;
      },
      draw() {
        const rects = views.layout();
        scene.clear();
        if (!frame) return;
        // The frame target is kept (named); drawn again only if the context came back.
        show.draw(frame, fit(rects[0], boxes[0]));
        // The decoded files as they look, or |decoded − raw| × 8.
        const mode = params.difference ? SHOW.DIFFERENCE : SHOW.COLOR;
        const gain = params.difference ? 8 : 1;
        const other = params.difference ? frame : null;
        show.draw(decoded['image/jpeg'], fit(rects[1], boxes[1]), mode, gain, other);
        show.draw(decoded['image/webp'], fit(rects[2], boxes[2]), mode, gain, other);
        const r3 = rects[3];
        updateMatrices(planeUniforms, r3[2] / r3[3]);
        planeItem.viewport = r3;
        scene.draw(planeItem);
        views.place();
      },
    };
  },
};
