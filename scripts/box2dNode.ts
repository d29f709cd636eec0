/**
 * Loads box2d-wasm in Node for the bench and the unit tests. Its ES build cannot run under
 * Node's ES modules (it calls `require` and reads `__dirname` when it sees `process`), so this
 * takes the UMD build of the same compiled Box2D (SIMD: Node 20 has it) through createRequire,
 * and passes the .wasm read from disk as `wasmBinary`. The browser's loader is
 * src/sim/engines/box2dWasm.ts.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { EngineAdapter } from '../src/sim/engines/adapter';
import { box2dEngine, type Box2DModule } from '../src/sim/engines/box2d';

type Factory = (options: { wasmBinary: ArrayBuffer }) => Promise<Box2DModule>;

export async function loadBox2dNode(scale: number): Promise<EngineAdapter> {
  const require = createRequire(import.meta.url);
  const factory = require('box2d-wasm/dist/umd/Box2D.simd.js') as Factory;
  const file = readFileSync(require.resolve('box2d-wasm/dist/umd/Box2D.simd.wasm'));
  const wasm = file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength) as ArrayBuffer;
  return box2dEngine(await factory({ wasmBinary: wasm }), scale);
}
