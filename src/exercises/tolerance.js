/**
 * The default tolerance of an exercise's checks (grade.js): a channel more than 3 levels off
 * makes a pixel wrong, and a check passes with at most 0.2 % of its pixels wrong. An exercise
 * that needs another says so beside its own, with the measurement (tests/browser/exercises.test.js
 * prints each correct variant's largest error and each mistake's smallest share off).
 */
export const TOLERANCE = Object.freeze({ levels: 3, share: 0.002 });
