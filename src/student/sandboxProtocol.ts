/**
 * The messages between the page and a sandbox (the worker that holds only a student's code and
 * src/app/student/realm/harness.js), and the page's reader for them. Everything a sandbox sends
 * is read here as untrusted data: a message that is not exactly one of these shapes is refused
 * (null), never half-used, so a student who reaches the worker's messaging still cannot make
 * the page believe more than "my function returned these numbers".
 */
import { type Exercise, isExercise } from './exercises';

/** A value as the harness copies it out of the student's realm (harness.js `copy`). */
export type Copied =
  | null
  | undefined
  | boolean
  | number
  | string
  | { $type: 'function' | 'symbol' | 'bigint' | 'promise' }
  | { $type: 'array'; length: number }
  | { $type: 'object'; keys: readonly string[]; fields: CopiedFields | null };

export type CopiedFields = Readonly<Record<'x' | 'y' | 'position' | 'velocity', Copied>>;

/** Where a student's code threw: their exercise, line and column (of the code that ran). */
export type CodeAt = Readonly<{ exercise: Exercise; line: number; column: number }>;

/** What was thrown: an error's name and message, or a thrown value's text. */
export type Thrown = Readonly<{
  name: string;
  message: string;
  value: string | null;
  at: CodeAt | null;
}>;

/** A call the update order's code made to a helper it was given. */
export type HelperCall = Readonly<{
  fn: 'moveBall' | 'handleBoundaryCollision';
  dt: number | null;
}>;

export type Loaded = Readonly<{ ok: true; defined: boolean } | { ok: false; error: Thrown }>;

/** A failure while stepping a lab scene, at step `step` (1-based). */
export type LabFault = Readonly<{
  step: number;
  exercise: 'isColliding' | 'response';
  kind: 'threw' | 'promise' | 'value' | 'missing';
  error: Thrown | null;
  value: Copied;
}>;

export type FromSandbox =
  | Readonly<{ t: 'loading'; exercise: Exercise }>
  | Readonly<{ t: 'ready'; loaded: Readonly<Partial<Record<Exercise, Loaded>>> }>
  | Readonly<{ t: 'returned'; id: number; value: Copied; calls: readonly HelperCall[] | null }>
  | Readonly<{ t: 'threw'; id: number; error: Thrown }>
  | Readonly<{ t: 'promise'; id: number }>
  | Readonly<{ t: 'unreadable'; id: number; message: string }>
  | Readonly<{
      t: 'lab';
      id: number;
      trajectory: Float64Array | null;
      finals: Float64Array;
      contacts: number;
      fault: LabFault | null;
    }>
  | Readonly<{ t: 'log'; level: string; text: string }>;

/** A lab cell's request: the scene's one ball and walls, stepped `steps` times, `runs` times. */
export type LabCall = Readonly<{
  t: 'lab';
  id: number;
  ball: Readonly<{ position: Vec; velocity: Vec; radius: number }>;
  walls: readonly Readonly<{ a: Vec; b: Vec }>[];
  dt: number;
  steps: number;
  runs: number;
  record: boolean;
}>;

export type ToSandbox =
  Readonly<{ t: 'call'; id: number; exercise: Exercise; args: readonly unknown[] }> | LabCall;

/** A request before the sandbox gives it its id. */
export type Unnumbered<T> = T extends unknown ? Omit<T, 'id'> : never;

type Vec = Readonly<{ x: number; y: number }>;
type Obj = Record<string, unknown>;

const isObj = (x: unknown): x is Obj => typeof x === 'object' && x !== null && !Array.isArray(x);
const isStr = (x: unknown, max = 1000): x is string => typeof x === 'string' && x.length <= max;
const isId = (x: unknown): x is number => Number.isSafeInteger(x) && (x as number) >= 0;

/** A Copied value, or the marker `BAD` when `x` is not one. */
const BAD = Symbol('bad');
function readCopied(x: unknown, depth = 0): Copied | typeof BAD {
  if (x === null || x === undefined || typeof x === 'boolean' || typeof x === 'number') return x;
  if (typeof x === 'string') return x.length <= 100 ? x : BAD;
  if (!isObj(x) || depth > 4) return BAD;
  const t = x.$type;
  if (t === 'function' || t === 'symbol' || t === 'bigint' || t === 'promise') return { $type: t };
  if (t === 'array') return isId(x.length) ? { $type: 'array', length: x.length } : BAD;
  if (t !== 'object' || !Array.isArray(x.keys) || x.keys.length > 8) return BAD;
  if (!x.keys.every((k) => isStr(k, 41))) return BAD;
  const keys = x.keys as string[];
  if (x.fields === null) return { $type: 'object', keys, fields: null };
  if (!isObj(x.fields)) return BAD;
  const f = x.fields;
  const fields: Partial<Record<keyof CopiedFields, Copied>> = {};
  for (const k of ['x', 'y', 'position', 'velocity'] as const) {
    const v = readCopied(f[k], depth + 1);
    if (v === BAD) return BAD;
    fields[k] = v;
  }
  return { $type: 'object', keys, fields: fields as CopiedFields };
}

function readAt(x: unknown): CodeAt | null | typeof BAD {
  if (x === null) return null;
  if (!isObj(x) || !isExercise(x.exercise) || !isId(x.line) || !isId(x.column)) return BAD;
  return { exercise: x.exercise, line: x.line, column: x.column };
}

function readThrown(x: unknown): Thrown | null {
  if (!isObj(x) || !isStr(x.name) || !isStr(x.message)) return null;
  if (x.value !== null && !isStr(x.value)) return null;
  const at = readAt(x.at);
  if (at === BAD) return null;
  return { name: x.name, message: x.message, value: x.value as string | null, at };
}

function readCalls(x: unknown): readonly HelperCall[] | null | typeof BAD {
  if (x === null) return null;
  if (!Array.isArray(x) || x.length > 20) return BAD;
  const out: HelperCall[] = [];
  for (const c of x) {
    if (!isObj(c) || (c.fn !== 'moveBall' && c.fn !== 'handleBoundaryCollision')) return BAD;
    if (c.dt !== null && typeof c.dt !== 'number') return BAD;
    out.push({ fn: c.fn, dt: c.dt as number | null });
  }
  return out;
}

function readLoaded(x: unknown): FromSandbox | null {
  if (!isObj(x)) return null;
  const loaded: Partial<Record<Exercise, Loaded>> = {};
  for (const [k, v] of Object.entries(x)) {
    if (!isExercise(k) || !isObj(v)) return null;
    if (v.ok === true && typeof v.defined === 'boolean')
      loaded[k] = { ok: true, defined: v.defined };
    else if (v.ok === false) {
      const error = readThrown(v.error);
      if (!error) return null;
      loaded[k] = { ok: false, error };
    } else return null;
  }
  return { t: 'ready', loaded };
}

function readLabFault(x: unknown): LabFault | null | typeof BAD {
  if (x === null) return null;
  if (!isObj(x) || !isId(x.step)) return BAD;
  if (x.exercise !== 'isColliding' && x.exercise !== 'response') return BAD;
  if (!['threw', 'promise', 'value', 'missing'].includes(x.kind as string)) return BAD;
  const error = x.error === undefined || x.error === null ? null : readThrown(x.error);
  if (x.error && !error) return BAD;
  const value = readCopied(x.value);
  if (value === BAD) return BAD;
  return { step: x.step, exercise: x.exercise, kind: x.kind as LabFault['kind'], error, value };
}

/** The message a sandbox sent, or null when it is not one of the protocol's shapes. */
export function readSandboxMessage(data: unknown): FromSandbox | null {
  if (!isObj(data)) return null;
  switch (data.t) {
    case 'loading':
      return isExercise(data.exercise) ? { t: 'loading', exercise: data.exercise } : null;
    case 'ready':
      return readLoaded(data.loaded);
    case 'returned': {
      const value = readCopied(data.value);
      const calls = readCalls(data.calls);
      if (!isId(data.id) || value === BAD || calls === BAD) return null;
      return { t: 'returned', id: data.id, value, calls };
    }
    case 'threw': {
      const error = readThrown(data.error);
      return isId(data.id) && error ? { t: 'threw', id: data.id, error } : null;
    }
    case 'promise':
      return isId(data.id) ? { t: 'promise', id: data.id } : null;
    case 'unreadable':
      return isId(data.id) && isStr(data.message)
        ? { t: 'unreadable', id: data.id, message: data.message }
        : null;
    case 'lab': {
      const fault = readLabFault(data.fault);
      const trajectory = data.trajectory;
      if (!isId(data.id) || !isId(data.contacts) || fault === BAD) return null;
      if (!(data.finals instanceof Float64Array)) return null;
      if (trajectory !== null && !(trajectory instanceof Float64Array)) return null;
      return {
        t: 'lab',
        id: data.id,
        trajectory,
        finals: data.finals,
        contacts: data.contacts,
        fault,
      };
    }
    case 'log':
      return isStr(data.level, 10) && isStr(data.text, 600)
        ? { t: 'log', level: data.level, text: data.text }
        : null;
    default:
      return null;
  }
}
