/**
 * The page's side of the C# compile worker (csharpCompiler.worker.ts): one worker, started on the
 * first C# compile (so a student who never chooses C# downloads none of it), each request
 * answered by id. A request with no answer within its time (the first includes fetching and
 * compiling the parser's wasm, so it is given longer) stops the worker with a clear result and the
 * next request starts a fresh one; nothing here ever throws at the caller and nothing says "passed".
 */
import type { Exercise } from '../../student/exercises';
import type { CSharpCompiled } from '../../student/csharp/compile';
import type { TabCode, UnityExport } from '../../student/csharp/unityExport';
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
type Answer = CSharpCompiled | UnityExport | { error: string };
/** A request before its id (Omit on each member of the union). */
type WithoutId<T> = T extends unknown ? Omit<T, 'id'> : never;
const pending = new Map<number, (r: Answer | null, why?: string) => void>();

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
    resolve(null, why);
  }
}

/** Sends a request; null and the reason when the worker did not answer in time or stopped. */
function ask(request: WithoutId<CompileRequest>): Promise<{ answer: Answer | null; why: string }> {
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
    pending.set(id, (answer, why = '') => {
      clearTimeout(timer);
      resolve({ answer, why });
    });
    w.postMessage({ ...request, id } as CompileRequest);
  });
}

/** Compiles one exercise's Unity script in the worker. */
export async function compileCSharpInWorker(
  exercise: Exercise,
  source: string,
): Promise<CSharpCompiled> {
  const { answer, why } = await ask({ kind: 'compile', exercise, source });
  return answer && 'ok' in answer ? answer : failure(why || 'The C# compiler gave no answer.');
}

/** The four Unity scripts with the tabs' code in place (unityExport.ts), made in the worker. */
export async function unityExportInWorker(
  tabs: Partial<Record<Exercise, TabCode>>,
): Promise<UnityExport> {
  const { answer, why } = await ask({ kind: 'export', tabs });
  if (answer && 'scripts' in answer) return answer;
  throw new Error(
    answer && 'error' in answer ? answer.error : why || 'The C# parser gave no answer.',
  );
}
