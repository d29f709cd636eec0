/**
 * A .wasm file imported with Vite's `?inline`: its bytes as a base64 data URL (box2dWasm.ts).
 * Declared here because the portable layers are checked without Vite's client types.
 */
declare module '*.wasm?url&inline' {
  const dataUrl: string;
  export default dataUrl;
}
