/**
 * The C# compiler in Node, as the page's compile worker runs it: tree-sitter's runtime and C#
 * grammar from node_modules, the Unity runtime's own text, and the compiled program run the way
 * the sealed realm runs an exercise (a factory given moveBall and handleBoundaryCollision that
 * returns the exercise's function).
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { type OrderEnv, createOrderEnv } from '../../../src/student/check';
import { EXERCISE_INFO, type Exercise } from '../../../src/student/exercises';
import {
  type CSharpCompiled,
  LOGS_FUNCTION,
  compileCSharp,
} from '../../../src/student/csharp/compile';
import { loadCSharpParser } from '../../../src/student/csharp/parser';
import type { CsParse } from '../../../src/student/csharp/tree';
import { UNITY_RUNTIME } from '../../../src/student/csharp/runtimeSource';

const require = createRequire(import.meta.url);
const root = join(dirname(new URL(import.meta.url).pathname), '../../..');

export const RUNTIME = UNITY_RUNTIME;

let parser: Promise<CsParse> | null = null;
export function csharpParser(): Promise<CsParse> {
  parser ??= loadCSharpParser({
    runtime: new Uint8Array(readFileSync(require.resolve('web-tree-sitter/web-tree-sitter.wasm'))),
    grammar: new Uint8Array(
      readFileSync(join(root, 'node_modules/tree-sitter-c-sharp/tree-sitter-c_sharp.wasm')),
    ),
  });
  return parser;
}

export async function compile(exercise: Exercise, source: string): Promise<CSharpCompiled> {
  return compileCSharp(exercise, source, await csharpParser(), RUNTIME);
}

export type Loaded = Readonly<{
  fn: (...args: unknown[]) => unknown;
  logs: () => { lines: { kind: string; text: string; line: number }[]; dropped: number };
  env: OrderEnv;
}>;

/** Runs compiled code as the realm does and returns the exercise's function. */
export function load(exercise: Exercise, compiled: CSharpCompiled): Loaded {
  if (!compiled.ok) throw new Error(`did not compile: ${compiled.message}`);
  const env = createOrderEnv();
  const name = EXERCISE_INFO[exercise].fn;
  const factory = new Function(
    'moveBall',
    'handleBoundaryCollision',
    `"use strict";\n${compiled.code}\n;return [${name}, ${LOGS_FUNCTION}];`,
  ) as (m: unknown, h: unknown) => [Loaded['fn'], Loaded['logs']];
  const [fn, logs] = factory(env.moveBall, env.handleBoundaryCollision);
  return { fn, logs, env };
}

export async function build(exercise: Exercise, source: string): Promise<Loaded> {
  return load(exercise, await compile(exercise, source));
}

/** The Unity runtime on its own ($U), for the vector semantics tests. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the runtime is plain JavaScript
type Untyped = any;
export function unity(): Record<string, Untyped> {
  const make = new Function(`'use strict';\n${RUNTIME}\nreturn UNITY;`);
  return (make as () => Record<string, Untyped>)();
}

/** A class around a method body, for the construct tests: `Wall2D.Start()` computing wallVec. */
export function wallScript(start: string, extra = ''): string {
  return `using UnityEngine;
public class Wall2D : MonoBehaviour
{
    public Transform top;
    public Transform bottom;
    public Vector2 wallVec;
    public Vector2 center;
    public Vector2 normalVec;
${extra}
    void Start()
    {
${start}
    }
}
`;
}
