/**
 * The player: the module a player worker imports (src/app/student/realm/script.ts `playerScript`)
 * to play a scene on the student's code. Its bindings are this module's own, never globals; it
 * hands itself over through one global that the worker's script deletes before any student code
 * is evaluated. It then loads each exercise's function from its factory (in a realm seal.js has
 * already sealed) and answers the page: batches of Pong steps with the student's boundary and
 * FixedUpdate inline (the sim's `student` hooks), and batches of worksheet steps (worksheetPlay.ts).
 *
 * A player is not a judge: nothing it says is a verdict (the sandbox and the page's judge give
 * those). It holds the scene's own step, which the student's code could disturb only in its own
 * scene; the page checks every reply's shape before it draws it.
 */
import { stepPong, type PongEvent, type StudentPongHooks } from '../sim/pong';
import { EXERCISE_INFO, type Exercise, isExercise, signature } from './exercises';
import { type LineRange, locateInStack } from './lines';
import { type Fault, type FromWorker, type PongBatch, type ToWorker, MAX_BATCH } from './protocol';
import { referenceBoundary } from './reference';
import { errorText, readReturned } from './shape';
import { playWorksheet, studentHooks } from './worksheetPlay';

type Post = (message: FromWorker) => void;
type Factory = (...helpers: unknown[]) => unknown;
type Ball = {
  position: { x: number; y: number };
  velocity: { x: number; y: number };
  radius: number;
};
type Helpers = Readonly<{ move(b: Ball, dt: number): Ball; check(b: Ball, bounds: unknown): Ball }>;

/** What seal.js hands over (src/app/student/realm/seal.js). */
type Realm = Readonly<{
  post: Post;
  listen(type: 'message', fn: (e: MessageEvent) => void): void;
  dataOf(e: MessageEvent): unknown;
  href: string;
}>;
type Setup = Readonly<{ exercises: readonly Exercise[]; ranges: readonly LineRange[] }>;

class StudentFault extends Error {
  constructor(readonly fault: Fault) {
    super(fault.message);
  }
}

function start(realm: Realm, factories: Record<string, Factory>, setup: Setup): void {
  const post = realm.post;
  const locate = (err: unknown) => {
    const stack = err instanceof Error && typeof err.stack === 'string' ? err.stack : '';
    const at = locateInStack(stack, realm.href, setup.ranges);
    return at ? { line: at.line, column: at.column } : null;
  };
  // The update order's moveBall and handleBoundaryCollision are the step's own (paddles and the
  // boundary in use), so they are set for each call of its fixedUpdate.
  let helpers: Helpers | null = null;
  const outside = () => {
    throw new Error('moveBall and handleBoundaryCollision can only be called from fixedUpdate.');
  };
  const moveBall = (b: Ball, dt: number) => (helpers ? helpers.move(b, dt) : outside());
  const handleBoundaryCollision = (b: Ball, bounds: unknown) =>
    helpers ? helpers.check(b, bounds) : outside();
  const fns: Partial<Record<Exercise, unknown>> = {};
  const loaded: Partial<Record<Exercise, string | null>> = {};
  for (const id of setup.exercises) {
    if (!isExercise(id) || typeof factories[id] !== 'function') continue;
    post({ type: 'case', id: 0, exercise: id, name: '(loading the code)' });
    try {
      fns[id] =
        id === 'updateOrder' ? factories[id](moveBall, handleBoundaryCollision) : factories[id]();
      loaded[id] = null;
    } catch (err) {
      const at = locate(err);
      loaded[id] =
        `Your code threw ${errorText(err)}${at ? ` at line ${at.line}` : ''} before ${EXERCISE_INFO[id].fn} could run.`;
    }
  }
  post({ type: 'ready', loaded });

  realm.listen('message', (e) => {
    const msg = realm.dataOf(e) as ToWorker;
    if (msg.type === 'pong') {
      post(playPong(msg, fns, locate, (h) => (helpers = h)));
    } else if (msg.type === 'worksheet') {
      const t0 = performance.now();
      const hooks = studentHooks(fns, msg.use, locate, (exercise) =>
        post({ type: 'case', id: msg.id, exercise, name: 'during play' }),
      );
      const r = playWorksheet(msg.state, msg.dt, msg.steps, hooks, msg.use);
      post({ type: 'worksheet', id: msg.id, ...r, ms: performance.now() - t0 });
    }
  });
}

function fault(exercise: Exercise, message: string, input: string, line: number | null): Fault {
  return { exercise, call: signature(exercise), message, input, line };
}

/** Advances Pong `steps` fixed steps with the student's boundary and/or FixedUpdate inline. */
function playPong(
  msg: PongBatch,
  fns: Partial<Record<Exercise, unknown>>,
  locate: (err: unknown) => { line: number } | null,
  setHelpers: (h: Helpers | null) => void,
): FromWorker {
  const t0 = performance.now();
  const useBoundary = msg.use.includes('boundary') && typeof fns.boundary === 'function';
  const useUpdate = msg.use.includes('updateOrder') && typeof fns.updateOrder === 'function';
  const boundaryFn = fns.boundary as (b: unknown, bounds: unknown) => unknown;
  const updateFn = fns.updateOrder as (b: unknown, bounds: unknown, dt: number) => unknown;
  const student: { -readonly [K in keyof StudentPongHooks]: StudentPongHooks[K] } = {
    boundary: (ball, bounds) => {
      if (!useBoundary) return referenceBoundary(ball, bounds);
      const input = JSON.stringify({ ball, bounds });
      let raw: unknown;
      try {
        raw = boundaryFn(ball, bounds);
      } catch (err) {
        throw new StudentFault(
          fault('boundary', `threw ${errorText(err)}`, input, locate(err)?.line ?? null),
        );
      }
      const shaped = readReturned('ballMotion', raw, EXERCISE_INFO.boundary.fn);
      if (!shaped.ok) throw new StudentFault(fault('boundary', shaped.message, input, null));
      return shaped.value as {
        position: { x: number; y: number };
        velocity: { x: number; y: number };
      };
    },
  };
  if (useUpdate) {
    student.fixedUpdate = (ball, bounds, dt, move, check) => {
      setHelpers({ move, check: (b, bd) => check(b, bd as typeof bounds) });
      const input = JSON.stringify({ ball, bounds, dt });
      let raw: unknown;
      try {
        raw = updateFn(ball, bounds, dt);
      } catch (err) {
        if (err instanceof StudentFault) throw err;
        throw new StudentFault(
          fault('updateOrder', `threw ${errorText(err)}`, input, locate(err)?.line ?? null),
        );
      } finally {
        setHelpers(null);
      }
      const shaped = readReturned('order', raw, EXERCISE_INFO.updateOrder.fn);
      if (!shaped.ok) throw new StudentFault(fault('updateOrder', shaped.message, input, null));
      return shaped.value;
    };
  }
  let state = msg.state;
  const events: PongEvent[] = [];
  const steps = Math.max(0, Math.min(MAX_BATCH, Math.floor(msg.steps)));
  let done = 0;
  let problem: Fault | null = null;
  try {
    for (; done < steps; done++) {
      const out = stepPong(state, msg.input, msg.dt, { student });
      state = out.state;
      events.push(...out.events);
    }
  } catch (err) {
    const ex: Exercise = useUpdate ? 'updateOrder' : 'boundary';
    problem = err instanceof StudentFault ? err.fault : fault(ex, errorText(err), '', null);
  }
  return {
    type: 'pong',
    id: msg.id,
    state,
    events,
    stepsDone: done,
    fault: problem,
    ms: performance.now() - t0,
  };
}

(self as unknown as Record<string, unknown>).__ricochetPlay = start;
