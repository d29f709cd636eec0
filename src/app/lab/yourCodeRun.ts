/**
 * "Measure your code" in a sandbox (src/app/student/realm/sandbox.ts): each lab cell's scene is
 * stepped on the student's isCollidingWith and collisionResponse in the sandbox, which sends the
 * trajectory back; the page measures it (src/student/labMethod.ts) and times the cost with its
 * own clock: a batch of `k` runs, chosen to span about TIMED_MS, timed from the request to the
 * answer, less the round trip of an empty request measured just before. The student's code cannot
 * replace this clock (it is the page's), only its own.
 *
 * Each cell has a time limit: the measured run must answer within CELL_MS, else the row says "too
 * slow" and the next cell starts in a fresh sandbox. A throw, a Promise or a bad value on one cell
 * marks that cell failed (with the function, its line and the step) and the measuring goes on.
 */
import type { CompiledProgram } from '../../student/language';
import {
  type YourCodeProblem,
  type YourCodeRow,
  type YourCodeScene,
  labRequest,
  measureTrajectory,
  stepsOf,
  unmeasured,
  yourCodeScene,
} from '../../student/labMethod';
import { thrownText } from '../../student/outcome';
import type { LabFault } from '../../student/sandboxProtocol';
import { describeValue } from '../../student/shape';
import { plainOf } from '../../student/judge';
import { EXERCISE_INFO, signature } from '../../student/exercises';
import { Sandbox } from '../student/realm/sandbox';

/** How long one run of a cell may take before the row says "too slow". */
export const CELL_MS = 2000;
/** How long the timed runs should span (the page's clock ticks in 0.1 ms or coarser). */
const TIMED_MS = 40;
const MAX_RUNS = 2000;

export type Cell = Readonly<{ scene: YourCodeScene; speed: number; dt: number }>;

const line = (p: CompiledProgram | undefined, at: { line: number; column: number } | null) =>
  at && p ? (p.toSource ? p.toSource(at) : at) : null;

function faultProblem(
  f: LabFault,
  programs: Partial<Record<string, CompiledProgram>>,
): YourCodeProblem {
  const who = signature(f.exercise);
  const at = f.error?.at ? line(programs[f.exercise], f.error.at) : null;
  const where = at ? ` (line ${at.line})` : '';
  switch (f.kind) {
    case 'threw':
      return {
        kind: 'threw',
        message: `${who}${where} threw ${f.error ? thrownText(f.error) : 'an error'} at step ${f.step}.`,
      };
    case 'promise':
      return {
        kind: 'promise',
        message: `${EXERCISE_INFO[f.exercise].fn} returned a Promise at step ${f.step}: remove async.`,
      };
    case 'missing':
      return { kind: 'threw', message: `No ${EXERCISE_INFO[f.exercise].fn} to measure.` };
    case 'value':
      return {
        kind: 'value',
        message: `${EXERCISE_INFO[f.exercise].fn} returned ${describeValue(plainOf(f.value))} at step ${f.step}, not ${f.exercise === 'isColliding' ? 'true or false' : 'a finite vector {x, y}'}.`,
      };
  }
}

export type MeasureDeps = Readonly<{
  programs: readonly CompiledProgram[];
  /** Called with each row as it is measured. */
  onRow(row: YourCodeRow): void;
  onStatus(text: string): void;
  now?: () => number;
}>;

/** Measures every cell; resolves when all are done (a failed cell is a row, never a stop). */
export async function measureCells(cells: readonly Cell[], deps: MeasureDeps): Promise<void> {
  const now = deps.now ?? (() => performance.now());
  const byExercise = Object.fromEntries(deps.programs.map((p) => [p.exercise, p]));
  const load = () =>
    Sandbox.start(deps.programs.map((p) => ({ exercise: p.exercise, code: p.code })));
  let sandbox: Sandbox | null = null;
  try {
    for (const cell of cells) {
      if (!sandbox || !sandbox.alive) {
        const s = await load();
        if (!s.ok) {
          deps.onRow(
            unmeasured(cell.scene, cell.speed, cell.dt, {
              kind: 'crashed',
              message: `Your code could not be loaded: ${s.message}.`,
            }),
          );
          continue;
        }
        sandbox = s.sandbox;
      }
      deps.onStatus(`Measuring your code: ${cell.scene} at ${cell.speed} r/s…`);
      deps.onRow(await measureCell(sandbox, cell, byExercise, now));
    }
  } finally {
    sandbox?.stop();
  }
}

async function measureCell(
  sandbox: Sandbox,
  cell: Cell,
  programs: Partial<Record<string, CompiledProgram>>,
  now: () => number,
): Promise<YourCodeRow> {
  const scene = yourCodeScene(cell.scene, cell.speed);
  const req = labRequest(scene, cell.dt);
  const t0 = now();
  const first = await sandbox.lab({ ...req, runs: 1, record: true }, CELL_MS);
  const t1 = now();
  const none = (problem: YourCodeProblem) => unmeasured(cell.scene, cell.speed, cell.dt, problem);
  if (first.t === 'timeout') {
    return none({
      kind: 'too-slow',
      message: `Too slow: one run of this case (${stepsOf(scene, cell.dt)} steps) took more than ${CELL_MS / 1000} s, so it was stopped.`,
    });
  }
  if (first.t === 'crashed')
    return none({ kind: 'crashed', message: `The code worker stopped: ${first.why}.` });
  if (first.fault) return none(faultProblem(first.fault, programs));
  const row = measureTrajectory(cell.scene, cell.speed, cell.dt, first.trajectory!, first.contacts);
  // The cost: an empty round trip, then k runs timed from request to answer on the page's clock.
  const p0 = now();
  await sandbox.lab({ ...req, steps: 0, runs: 1, record: false }, CELL_MS);
  const ping = now() - p0;
  const k = Math.max(1, Math.min(MAX_RUNS, Math.ceil(TIMED_MS / Math.max(0.05, t1 - t0 - ping))));
  const s0 = now();
  const timed = await sandbox.lab(
    { ...req, runs: k, record: false },
    Math.max(CELL_MS, 4 * k * (t1 - t0)),
  );
  const ms = now() - s0 - ping;
  if (timed.t !== 'lab' || timed.fault) {
    return {
      ...row,
      problem: {
        kind: 'unstable',
        message: 'The timed runs did not finish as the measured run did.',
      },
    };
  }
  const f = first.finals;
  const stable = Array.from({ length: k }, (_, i) => i).every((i) =>
    [0, 1, 2, 3].every((j) => Object.is(timed.finals[4 * i + j], f[j])),
  );
  return {
    ...row,
    nsPerSimSecond: (Math.max(ms, 0.001) * 1e6) / (k * req.steps * cell.dt),
    problem: stable
      ? null
      : {
          kind: 'unstable',
          message: 'Run again, your code ended somewhere else: it keeps something between calls.',
        },
  };
}
