/**
 * The code worker's runtime, loaded (importScripts) by the worker script program.ts builds,
 * before any student code exists. `guard` takes the network and the page's messaging away from
 * the worker's global scope; `start` loads each exercise's function from its factory and then
 * answers the page: checks (check.ts), batches of Pong steps played with the student's
 * functions inline (the sim's `student` hook), and batches of worksheet steps (worksheetPlay.ts). Student code never runs on the page's thread.
 */
import { stepPong, type PongEvent, type StudentPongHooks } from '../sim/pong';
import { checkExercise, createOrderEnv, errorText, orderOf, type OrderEnv } from './check';
import { EXERCISE_INFO, type Exercise, isExercise, signature } from './exercises';
import { type LineRange, RUNTIME_GLOBAL, locateInStack } from './lines';
import {
  type Fault,
  type FromWorker,
  type LoadState,
  type PongBatch,
  type ToWorker,
  MAX_BATCH,
} from './protocol';
import { referenceBoundary } from './reference';
import { readReturned } from './shape';
import { Vector2 } from './vector2';
import { labCell } from './labMethod';
import { playWorksheet, studentHooks } from './worksheetPlay';

type Post = (message: FromWorker) => void;
type Factory = (moveBall: unknown, handleBoundaryCollision: unknown) => unknown;

const NETWORK = [
  'fetch',
  'XMLHttpRequest',
  'WebSocket',
  'WebTransport',
  'EventSource',
  'importScripts',
  'Worker',
  'SharedWorker',
  'BroadcastChannel',
  'indexedDB',
  'caches',
] as const;

function refuse(name: string): () => never {
  return () => {
    throw new Error(
      `${name} is not available to your code: it runs in a sealed worker with no network.`,
    );
  };
}

function seal(target: object, name: string, value: unknown): void {
  try {
    Object.defineProperty(target, name, { value, writable: false, configurable: false });
  } catch {
    try {
      (target as Record<string, unknown>)[name] = value;
    } catch {
      // Not replaceable here: the CSP (connect-src 'self') still blocks other origins.
    }
  }
}

/** Takes away everything that reaches the network or the page, and offers Vector2. */
function guard(scope: typeof globalThis): void {
  for (const name of NETWORK) seal(scope, name, refuse(name));
  seal(scope, 'postMessage', refuse('postMessage'));
  const proto = Object.getPrototypeOf(scope) as object | null;
  if (proto) seal(proto, 'postMessage', refuse('postMessage'));
  const nav = (scope as { navigator?: object }).navigator;
  if (nav) seal(nav, 'sendBeacon', refuse('navigator.sendBeacon'));
  for (const name of ['document', 'window']) {
    Object.defineProperty(scope, name, {
      get() {
        throw new ReferenceError(
          `${name} does not exist here: your code runs in a worker, away from the page, so it cannot change the page.`,
        );
      },
      configurable: false,
    });
  }
  seal(scope, 'Vector2', Vector2);
}

function start(post: Post, factories: Record<string, Factory>, ranges: readonly LineRange[]): void {
  const scope = self as unknown as {
    location: { href: string };
    addEventListener(type: 'message', fn: (e: MessageEvent<ToWorker>) => void): void;
  };
  const url = scope.location.href;
  const locate = (err: unknown) => {
    const stack = err instanceof Error && typeof err.stack === 'string' ? err.stack : '';
    const at = locateInStack(stack, url, ranges);
    return at ? { line: at.line, column: at.column } : null;
  };
  const env: OrderEnv = createOrderEnv();
  const fns: Partial<Record<Exercise, unknown>> = {};
  const loaded: Partial<Record<Exercise, string | null>> = {};
  for (const [id, factory] of Object.entries(factories)) {
    if (!isExercise(id)) continue;
    post({ type: 'case', id: 0, exercise: id, name: '(loading the code)' });
    try {
      fns[id] = factory(env.moveBall, env.handleBoundaryCollision);
      loaded[id] = null;
    } catch (err) {
      const at = locate(err);
      loaded[id] =
        `Your code threw ${errorText(err)}${at ? ` at line ${at.line}` : ''} before ${EXERCISE_INFO[id].fn} could run.`;
    }
  }
  post({ type: 'ready', loaded: loaded as LoadState });

  scope.addEventListener('message', (e) => {
    const msg = e.data;
    if (msg.type === 'check') {
      const t0 = performance.now();
      const reports = msg.exercises.map((exercise) => {
        const why = loaded[exercise];
        if (typeof why === 'string') {
          return { ...checkExercise(exercise, undefined), error: why };
        }
        return checkExercise(exercise, fns[exercise], {
          locate,
          onCase: (name) => post({ type: 'case', id: msg.id, exercise, name }),
        });
      });
      const o = msg.exercises.includes('updateOrder') ? orderOf(fns.updateOrder, env) : null;
      post({
        type: 'checked',
        id: msg.id,
        reports,
        order: o && 'order' in o ? o.order : null,
        ms: performance.now() - t0,
      });
    } else if (msg.type === 'pong') {
      post(playPong(msg, fns, env, locate));
    } else if (msg.type === 'worksheet') {
      const t0 = performance.now();
      const hooks = studentHooks(fns, msg.use, locate, (exercise) =>
        post({ type: 'case', id: msg.id, exercise, name: 'during play' }),
      );
      const r = playWorksheet(msg.state, msg.dt, msg.steps, hooks, msg.use);
      post({ type: 'worksheet', id: msg.id, ...r, ms: performance.now() - t0 });
    } else if (msg.type === 'lab') {
      const hooks = studentHooks(fns, msg.use, locate, (exercise) =>
        post({ type: 'case', id: msg.id, exercise, name: 'on the lab scene' }),
      );
      post({ type: 'lab', id: msg.id, ...labCell(msg, hooks, () => performance.now()) });
    }
  });
}

class StudentFault extends Error {
  constructor(readonly fault: Fault) {
    super(fault.message);
  }
}

/** Advances Pong `steps` fixed steps with the student's boundary and/or update order inline. */
function playPong(
  msg: PongBatch,
  fns: Partial<Record<Exercise, unknown>>,
  env: OrderEnv,
  locate: (err: unknown) => { line: number } | null,
): FromWorker {
  const t0 = performance.now();
  const student: { boundary?: StudentPongHooks['boundary']; order?: StudentPongHooks['order'] } =
    {};
  const useBoundary = msg.use.includes('boundary') && typeof fns.boundary === 'function';
  const fn = fns.boundary as (b: unknown, bounds: unknown) => unknown;
  student.boundary = (ball, bounds) => {
    if (!useBoundary) return referenceBoundary(ball, bounds);
    const input = JSON.stringify({ ball, bounds });
    let raw: unknown;
    try {
      raw = fn(ball, bounds);
    } catch (err) {
      throw new StudentFault({
        exercise: 'boundary',
        call: signature('boundary'),
        message: `threw ${errorText(err)}`,
        input,
        line: locate(err)?.line ?? null,
      });
    }
    const shaped = readReturned('ballMotion', raw, EXERCISE_INFO.boundary.fn);
    if (!shaped.ok) {
      throw new StudentFault({
        exercise: 'boundary',
        call: signature('boundary'),
        message: shaped.message,
        input,
        line: null,
      });
    }
    return shaped.value as {
      position: { x: number; y: number };
      velocity: { x: number; y: number };
    };
  };
  if (msg.use.includes('updateOrder')) {
    const o = orderOf(fns.updateOrder, env);
    if ('error' in o) {
      return {
        type: 'pong',
        id: msg.id,
        state: msg.state,
        events: [],
        stepsDone: 0,
        fault: {
          exercise: 'updateOrder',
          call: signature('updateOrder'),
          message: o.error,
          input: '',
          line: null,
        },
        ms: performance.now() - t0,
      };
    }
    student.order = o.order;
  }
  let state = msg.state;
  const events: PongEvent[] = [];
  const steps = Math.max(0, Math.min(MAX_BATCH, Math.floor(msg.steps)));
  let done = 0;
  let fault: Fault | null = null;
  try {
    for (; done < steps; done++) {
      const out = stepPong(state, msg.input, msg.dt, { student });
      state = out.state;
      events.push(...out.events);
    }
  } catch (err) {
    fault =
      err instanceof StudentFault
        ? err.fault
        : {
            exercise: useBoundary ? 'boundary' : 'updateOrder',
            call: signature(useBoundary ? 'boundary' : 'updateOrder'),
            message: errorText(err),
            input: '',
            line: null,
          };
  }
  return {
    type: 'pong',
    id: msg.id,
    state,
    events,
    stepsDone: done,
    fault,
    ms: performance.now() - t0,
  };
}

(self as unknown as Record<string, unknown>)[RUNTIME_GLOBAL] = { guard, start };
