/**
 * Student code on a page: `mountStudentCode(container, host)` builds the "Your code" panel and
 * returns its handle, whose `automation` is what pages expose as `window.ricochet.studentCode`
 * (`set(exercise, source) → Promise<Report>`, `use(on)`). `createPongPlayer` plays Pong on the
 * student's code: the code worker steps the scene in bounded batches, one request per animation
 * frame, and the page draws the state it returns.
 */
import type { PongEvent, PongInput, PongState } from '../../sim/pong';
import { type Exercise, isExercise } from '../../student/exercises';
import { type Fault, MAX_BATCH } from '../../student/protocol';
import { pageStorage, type SafeStorage } from '../storage';
import { type Report, type StudentCodeHandle, type StudentFunctions, mountPanel } from './panel';
import type { SetOptions } from './panelTypes';

export type { Report, StudentCodeHandle, StudentFunctions };
export type { Fault };

export type StudentCodeAutomation = Readonly<{
  set(exercise: Exercise, source: string, options?: SetOptions): Promise<Report>;
  use(on: boolean): Promise<void>;
}>;

export type MountHost = Readonly<{
  scene: 'pong' | 'worksheet';
  exercises: readonly Exercise[];
  onUse(fns: StudentFunctions | null): void;
  pause(reason: string): void;
  storage?: SafeStorage;
  canPlay?: boolean;
  /** The address hash the page was opened with (studentLoader.ts reads it before any rewrite). */
  hash?: string;
}>;

export function mountStudentCode(
  container: HTMLElement,
  host: MountHost,
): StudentCodeHandle & { automation: StudentCodeAutomation } {
  const handle = mountPanel(container, { ...host, storage: host.storage ?? pageStorage() });
  const automation: StudentCodeAutomation = {
    set: (exercise, source, options) =>
      isExercise(exercise)
        ? handle.set(exercise, source, options ?? {})
        : Promise.resolve({
            passed: 0,
            failed: 0,
            error: `Unknown exercise ${JSON.stringify(exercise)}.`,
            outcome: null,
            cases: [],
          }),
    use: (on) => handle.use(on === true),
  };
  return { ...handle, automation };
}

export type PongPlayer = Readonly<{
  /**
   * Asks the worker for `steps` fixed steps (at most MAX_BATCH) from `state` with `input`;
   * false while the previous batch is still out (the page then waits a frame, as a slow frame
   * would). `onResult` gets the new state and events; `onFault` the student's failure.
   */
  request(state: PongState, input: PongInput, dt: number, steps: number): boolean;
  readonly busy: boolean;
}>;

export function createPongPlayer(
  fns: StudentFunctions,
  onResult: (state: PongState, events: readonly PongEvent[], stepsDone: number) => void,
  onFault: (fault: Fault) => void,
): PongPlayer {
  let busy = false;
  return {
    get busy() {
      return busy;
    },
    request(state, input, dt, steps) {
      if (busy || steps <= 0) return false;
      busy = true;
      fns.runner
        .pong({ state, input, dt, steps: Math.min(MAX_BATCH, steps), use: fns.exercises })
        .then(
          (r) => {
            busy = false;
            onResult(r.state, r.events, r.stepsDone);
            if (r.fault) onFault(r.fault);
          },
          (err: unknown) => {
            busy = false;
            const ex = fns.exercises.includes('boundary') ? 'boundary' : 'updateOrder';
            onFault({
              exercise: ex,
              call:
                ex === 'boundary'
                  ? 'handleBoundaryCollision(ball, bounds)'
                  : 'fixedUpdate(ball, bounds, dt)',
              message: err instanceof Error ? err.message : String(err),
              input: '',
              line: null,
            });
          },
        );
      return true;
    },
  };
}
