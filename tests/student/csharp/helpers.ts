/**
 * The C# compiler in Node, as the page's compile worker runs it: tree-sitter's runtime and C#
 * grammar from node_modules and the Unity runtime's own text. `check` runs the compiled program
 * as the page does: the sealed sandbox's script in a vm realm (tests/app/student/realmNode.ts)
 * and the page's judge. `build` runs it bare, for the construct and semantics tests: a factory
 * given moveBall and handleBoundaryCollision that returns the exercise's function, and a console
 * that keeps what Debug.Log wrote.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { EXERCISE_INFO, type Exercise } from '../../../src/student/exercises';
import type { ExerciseReport } from '../../../src/student/judge';
import { type CSharpCompiled, compileCSharp } from '../../../src/student/csharp/compile';
import { csharpProgram } from '../../../src/student/csharp/program';
import { loadCSharpParser } from '../../../src/student/csharp/parser';
import type { CsParse } from '../../../src/student/csharp/tree';
import { UNITY_RUNTIME } from '../../../src/student/csharp/runtimeSource';
import { checkProgramInNode, compileFailedInNode } from '../../app/student/realmNode';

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

/** Compiles and checks a Unity script as the page does: the sealed realm, then the judge. */
export async function check(exercise: Exercise, source: string): Promise<ExerciseReport> {
  const r = csharpProgram(exercise, source, await compile(exercise, source));
  return r.ok ? checkProgramInNode(r.program) : compileFailedInNode(exercise, r);
}

export type Logged = Readonly<{ level: string; text: string }>;
export type HelperCall = 'moveBall' | 'handleBoundaryCollision';

export type Loaded = Readonly<{
  fn: (...args: unknown[]) => unknown;
  /** What Debug.Log wrote since the last call (and clears it). */
  logs: () => Logged[];
  /** The helpers FixedUpdate called, in order, since the last call (and clears them). */
  calls: () => HelperCall[];
}>;

type Ball = { position: { x: number; y: number }; velocity: { x: number; y: number } };

/** Runs compiled code as the realm does (bare, no sealing) and returns the exercise's function. */
export function load(exercise: Exercise, compiled: CSharpCompiled): Loaded {
  if (!compiled.ok) throw new Error(`did not compile: ${compiled.message}`);
  const logged: Logged[] = [];
  const called: HelperCall[] = [];
  const say = (level: string) => (text: string) => void logged.push({ level, text });
  const console = { log: say('log'), warn: say('warn'), error: say('error') };
  const moveBall = (b: Ball, dt: number): Ball => {
    called.push('moveBall');
    const { position: p, velocity: v } = b;
    return { ...b, position: { x: p.x + v.x * dt, y: p.y + v.y * dt } };
  };
  const handleBoundaryCollision = (b: Ball): Ball => {
    called.push('handleBoundaryCollision');
    return b;
  };
  const name = EXERCISE_INFO[exercise].fn;
  const factory = new Function(
    'moveBall',
    'handleBoundaryCollision',
    'console',
    `"use strict";\n${compiled.code}\n;return ${name};`,
  ) as (m: unknown, h: unknown, c: unknown) => Loaded['fn'];
  const drain =
    <T>(list: T[]) =>
    () =>
      list.splice(0, list.length);
  return {
    fn: factory(moveBall, handleBoundaryCollision, console),
    logs: drain(logged),
    calls: drain(called),
  };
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
