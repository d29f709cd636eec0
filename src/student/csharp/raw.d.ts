/** Vite's `?raw` imports (a file's text), for the layers checked without Vite's client types. */
declare module '*.js?raw' {
  const text: string;
  export default text;
}
