// The worker and portable configs check this file without Vite's client types: the `?inline`
// module type comes from here (an import cannot bring in an ambient declaration).
// eslint-disable-next-line @typescript-eslint/triple-slash-reference
/// <reference path="./wasmInline.d.ts" />
/**
 * Loads box2d-wasm in a browser or a Web Worker without a fetch (the lab's worker forbids the
 * network: src/lab/workerGuard.ts): its ES build, and its .wasm inlined by Vite (`?inline`, a
 * base64 data URL in a chunk of its own) and handed over as `wasmBinary`, so Emscripten never
 * looks for the file. The SIMD build where the browser validates a SIMD instruction (the probe
 * box2d-wasm's own entry uses, from wasm-feature-detect), the plain one elsewhere. Both the
 * glue and the wasm are separate chunks, downloaded only when Box2D is chosen, and precached by
 * the offline service worker like every other chunk.
 *
 * Node has its own loader (scripts/box2dNode.ts: the UMD build, the .wasm read from disk).
 */
import type { EngineAdapter } from './adapter';
import { box2dEngine } from './box2d';

/** A module using one SIMD instruction (i8x16.popcnt): valid only where wasm SIMD is supported. */
const SIMD_PROBE = [
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15,
  253, 98, 11,
];

type WasmGlobals = Readonly<{
  WebAssembly: { validate(bytes: Uint8Array): boolean };
  atob(text: string): string;
}>;

/** The bytes of a base64 data URL (what Vite's `?inline` makes of a file). */
export function dataUrlBytes(url: string): Uint8Array {
  const comma = url.indexOf(',');
  if (!url.startsWith('data:') || !url.slice(0, comma).endsWith(';base64')) {
    throw new Error('the Box2D wasm was not inlined as a base64 data URL');
  }
  const text = (globalThis as unknown as WasmGlobals).atob(url.slice(comma + 1));
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

export async function loadBox2dWasm(scale: number): Promise<EngineAdapter> {
  const simd = (globalThis as unknown as WasmGlobals).WebAssembly.validate(
    new Uint8Array(SIMD_PROBE),
  );
  const [glue, wasm] = simd
    ? await Promise.all([
        import('box2d-wasm/dist/es/Box2D.simd.js'),
        import('box2d-wasm/dist/es/Box2D.simd.wasm?url&inline'),
      ])
    : await Promise.all([
        import('box2d-wasm/dist/es/Box2D.js'),
        import('box2d-wasm/dist/es/Box2D.wasm?url&inline'),
      ]);
  const bytes = dataUrlBytes(wasm.default);
  const B = await glue.default({ wasmBinary: bytes.buffer as ArrayBuffer });
  return box2dEngine(B, scale);
}
