/**
 * What the page host says in the status line, in both languages, in one place: a page that is
 * not there, edits that do not compile or were held back, a view link for another panel, the
 * context lost and back.
 */

/** @typedef {import('../ui/i18n.js').Msg} Msg */

export const HOST = Object.freeze({
  /** @param {string} shown the value as given @param {number} used @returns {Msg} */
  scaleOutside: (shown, used) => ({
    pt: `Parâmetro scale=${shown} fora do intervalo [0.1, 1]; usando ${used}.`,
    en: `Parameter scale=${shown} is outside [0.1, 1]; using ${used}.`,
  }),
  /** @param {string} why @returns {Msg} */
  frameFailed: (why) => ({
    pt: `O quadro não pôde ser desenhado: ${why}`,
    en: `The frame could not be drawn: ${why}`,
  }),
  notBuilt: { pt: 'Esta seção ainda não foi construída.', en: 'This section is not built yet.' },
  unknownPage: { pt: 'Página desconhecida.', en: 'Unknown page.' },
  /**
   * An edit that does not compile: the lecture's version is shown, the text is in the editor.
   * @param {boolean} shared  from a share link (else the student's saved edit)
   * @param {string} log  the compiler's messages
   * @returns {Msg}
   */
  fallback: (shared, log) =>
    shared
      ? {
          pt: `O shader do link compartilhado não compila; mostrando a versão da aula. O texto do link está no editor:\n${log}`,
          en: `The shared link's shader does not compile; showing the lecture's version. The link's text is in the editor:\n${log}`,
        }
      : {
          pt: `Sua edição salva não compila; mostrando a versão da aula. Abra o editor:\n${log}`,
          en: `Your saved edit does not compile; showing the lecture's version. Open the editor:\n${log}`,
        },
  otherPanel: {
    pt: 'O link da vista é de outro painel (de outra versão da página?); a página abre com os seus próprios ajustes.',
    en: "The view link's settings are for another panel (another version of the page?); the page opens with its own settings.",
  },
  contextLost: {
    pt: 'O contexto WebGL foi perdido (um shader travou a GPU, ou o navegador a reiniciou). Seu texto está guardado; esperando o contexto voltar…',
    en: 'The WebGL context was lost (a shader hung the GPU, or the browser reset it). Your text is kept; waiting for the context to come back…',
  },
  contextBack: {
    pt: 'O contexto WebGL voltou; tudo foi recriado, com os seus ajustes.',
    en: 'The WebGL context is back; everything was rebuilt, with your settings.',
  },
  heldBack: {
    pt: 'Suas edições não foram executadas: da última vez o primeiro quadro com elas não terminou (a aba travou?). A página mostra os shaders da aula; seu texto está no editor: corrija-o e ele volta a rodar.',
    en: "Your edits were not run: last time their first frame never finished (the tab froze?). The page shows the lecture's shaders; your text is in the editor: fix it and it runs again.",
  },
});
