// A page's lecture text (src/tools/lectureText.js): its Markdown, one file a language, as HTML.
declare module '*/text.md' {
  const text: { pt: string; en: string; slots: readonly string[] };
  export default text;
}
