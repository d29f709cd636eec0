/**
 * The Unity runtime's text, as the sealed realm receives it: unity/vectors.js then
 * unity/engine.js, exactly as written (Vite's `?raw`: no transform), joined in that order;
 * compile.ts wraps them in the one function that makes `$U`.
 */
import engine from './unity/engine.js?raw';
import vectors from './unity/vectors.js?raw';

export const UNITY_RUNTIME: string = `${vectors}\n${engine}`;
