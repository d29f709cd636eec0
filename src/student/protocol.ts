/**
 * The messages between the page and a player (the module worker that plays a scene on the
 * student's code, play.worker.ts; types only). The page asks, the player answers with the same
 * `id`; when the exercise it runs changes it says so, so an endless loop can be named by its
 * function when the page stops the worker after 1 s. Checking is not done here: the sandbox
 * (sandboxProtocol.ts) answers cases and the page judges them.
 */
import type { PongInput, PongState, PongEvent } from '../sim/pong';
import type { Ball, Segment, Vec2 } from '../physics';
import type { WorksheetEvent, WorksheetState } from '../sim/worksheet';
import type { Exercise } from './exercises';
import type { SceneId } from '../lab/scenes';
import type { Failure } from '../lab/metrics';

/** The most steps one batch may ask for (a frame of the page's loop never needs more). */
export const MAX_BATCH = 64;

/** A problem in the student's code while the scene plays: the scene pauses and shows it. */
export type Fault = Readonly<{
  exercise: Exercise;
  /** `handleBoundaryCollision(ball, bounds)`. */
  call: string;
  message: string;
  /** The arguments it was called with, as JSON text. */
  input: string;
  line: number | null;
}>;

export type PongBatch = Readonly<{
  type: 'pong';
  id: number;
  state: PongState;
  input: PongInput;
  dt: number;
  steps: number;
  /** Which of the student's exercises to play with. */
  use: readonly Exercise[];
}>;

/** One step's bookkeeping for the page (the controller's `applyStep`). */
export type WorksheetStepRecord = Readonly<{
  events: readonly WorksheetEvent[];
  trail: Vec2 | null;
}>;

/** The student's answers for one wall of a state, for the overlay and the collision status. */
export type ProbedWall = Readonly<{
  wall: Segment;
  wallVector: Vec2;
  normalVector: Vec2;
  colliding: boolean;
}>;

/** What the page draws with: the student's answers for the state's ball and every wall. */
export type WorksheetProbe = Readonly<{ ball: Vec2; radius: number; walls: readonly ProbedWall[] }>;

/** The worksheet scene: `steps` fixed steps (0: only probe the state) on the student's code. */
export type WorksheetBatch = Readonly<{
  type: 'worksheet';
  id: number;
  state: WorksheetState;
  dt: number;
  steps: number;
  use: readonly Exercise[];
}>;

/** The lab scenes with one ball and only walls: the worksheet's situation. */
export const YOUR_CODE_SCENES = ['bounce-house', 'paper-wall', 'grazing'] as const;
export type YourCodeScene = (typeof YOUR_CODE_SCENES)[number];

/** The lab's quick grid for one scene (src/lab/plans.ts QUICK_PLAN): 30 and 3000 r/s, dt 1/60. */
export const YOUR_CODE_SPEEDS = [30, 3000] as const;
export const YOUR_CODE_DT = 1 / 60;
export type YourCodeRow = Readonly<{
  scene: SceneId;
  speed: number;
  dt: number;
  /** Largest distance from the exact solution, in radii. */
  positionError: number;
  failure: Failure;
  tunnels: number;
  contacts: number;
  nsPerSimSecond: number;
  /**
   * The ball just before the first failing step (MetricsRecorder's firstFailure: a tunnel,
   * escape or stick) and that step's index, so the page can open the case on the pool page at
   * that moment with the student's code playing it; null when nothing geometric failed.
   */
  failureBall: Ball | null;
  failureStep: number | null;
  /**
   * Why the cell has no measurement (its error and cost are NaN then), or a warning about the
   * one it has ('unstable': the runs timed did not end where the measured run did); null when
   * all is well.
   */
  problem?: YourCodeProblem | null;
}>;

export type YourCodeProblem = Readonly<{
  kind: 'too-slow' | 'threw' | 'value' | 'promise' | 'unstable' | 'crashed';
  message: string;
}>;

export type ToWorker = PongBatch | WorksheetBatch;

/** Per exercise: its function loaded, or why not (an exception at the top of the code). */
export type LoadState = Readonly<Partial<Record<Exercise, string | null>>>;

export type FromWorker =
  | Readonly<{ type: 'ready'; loaded: LoadState }>
  | Readonly<{ type: 'case'; id: number; exercise: Exercise; name: string }>
  | Readonly<{
      type: 'pong';
      id: number;
      state: PongState;
      events: readonly PongEvent[];
      stepsDone: number;
      fault: Fault | null;
      ms: number;
    }>
  | Readonly<{
      type: 'worksheet';
      id: number;
      state: WorksheetState;
      steps: readonly WorksheetStepRecord[];
      probe: WorksheetProbe | null;
      fault: Fault | null;
      ms: number;
    }>;
