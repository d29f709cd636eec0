/**
 * The page's side of the C# compile worker (csharpCompiler.worker.ts): one worker, started on the
 * first C# compile (so a student who never chooses C# downloads none of it), each request
 * answered by id. A request with no answer within its time (the first includes fetching and
 * compiling the parser's wasm, so it is given longer) stops the worker with a clear result and the
 * next request starts a fresh one; nothing here ever throws at the caller and nothing says "passed".
 */
import type { Exercise } from '../../student/exercises';
import type { CSharpCompiled } from '../../student/csharp/compile';
import type { CompileReply, CompileRequest } from './csharpCompiler.worker';

/** The first request fetches ~390 KB (gzipped) and compiles 5.5 MB of wasm: a slow class network. */
export const FIRST_COMPILE_MS = 60_000;
export const COMPILE_MS = 5_000;

const failure = (message: string): CSharpCompiled => ({
  ok: false,
  message,
  line: null,
  column: null,
  diagnostics: [],
  file: '',
});

let worker: Worker | null = null;
let warm = false;
let nextId = 1;
const pending = new Map<number, (r: CSharpCompiled) => void>();

function start(): Worker {
  const w = new Worker(new URL('./csharpCompiler.worker.ts', import.meta.url), { type: 'module' });
  w.addEventListener('message', (e: MessageEvent<CompileReply>) => {
    warm = true;
    pending.get(e.data.id)?.(e.data.result);
    pending.delete(e.data.id);
  });
  w.addEventListener('error', (e) => {
    e.preventDefault();
    stop(`The C# compiler stopped (${e.message || 'it could not start'}); press Run to try again.`);
  });
  return w;
}

function stop(why: string): void {
  worker?.terminate();
  worker = null;
  warm = false;
  for (const [id, resolve] of pending) {
    pending.delete(id);
    resolve(failure(why));
  }
}

/** Compiles one exercise's Unity script in the worker. */
export function compileCSharpInWorker(exercise: Exercise, source: string): Promise<CSharpCompiled> {
  worker ??= start();
  const w = worker;
  const id = nextId++;
  const ms = warm ? COMPILE_MS : FIRST_COMPILE_MS;
  return new Promise((resolve) => {
    const timer = setTimeout(() => {
      if (!pending.has(id)) return;
      stop(
        `The C# compiler did not answer within ${ms / 1000} s${warm ? '' : ' (it may still be downloading)'}, so it was stopped; press Run to try again.`,
      );
    }, ms);
    pending.set(id, (r) => {
      clearTimeout(timer);
      resolve(r);
    });
    w.postMessage({ id, exercise, source } satisfies CompileRequest);
  });
}
