/**
 * The texts a variant of an exercise stands for, as a student would submit them: each file the
 * student edits gets the variant's file of that stage (vertex or fragment), or the default's
 * (the solution's for a correct alternative, the starter's for a known mistake).
 * @param {import('../../src/exercises/catalog.js').Exercise} ex
 * @param {{ vertex?: string, fragment?: string }} variant
 * @param {{ vertex: string, fragment: string }} defaults
 * @param {(file: string) => string} textOf
 */
export function variantTexts(ex, variant, defaults, textOf) {
  /** @type {Record<string, string>} */
  const texts = {};
  for (const f of ex.files) {
    const stage = f === ex.student.vertex ? 'vertex' : 'fragment';
    texts[f] = textOf(variant[stage] ?? defaults[stage]);
  }
  return texts;
}
