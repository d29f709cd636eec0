/** Vite's `?raw` imports (a file's text), for the layers checked without Vite's client types. */
declare module '*.js?raw' {
  const text: string;
  export default text;
}

/** Vite's `?url` imports of the parser's wasm files (their URL in the build). */
declare module '*.wasm?url' {
  const url: string;
  export default url;
}
