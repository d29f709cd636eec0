/**
 * Pong on the student's code, for the page's loop. The code worker steps the scene (the student's
 * functions run there, inline in the pure sim), so the page's fixed steps are queued instead of
 * run: `queue` counts this frame's steps and keeps the latest input, `flush` (once per frame, in
 * render) sends "advance k steps with this input" and the reply becomes the page's state. At most
 * one batch is out at a time and a batch is at most MAX_BATCH steps, so a slow worker makes the
 * game run slower, never the page freeze; a step that throws or returns NaN pauses the game with
 * the student's fault (the watchdog stops an endless loop after 1 s).
 */
import type { PongEvent, PongInput, PongState } from '../../sim/pong';
import { MAX_BATCH, type Fault } from '../../student/protocol';
import { createPongPlayer, type PongPlayer, type StudentFunctions } from './index';

export type StudentPong = {
  /** True while the student's code plays the scene. */
  readonly active: boolean;
  /** Switches to the student's functions (or back to the built-in code with null). */
  use(fns: StudentFunctions | null): void;
  /** Takes this fixed step for the worker; false when the built-in code should step. */
  queue(input: PongInput, dt: number): boolean;
  /** Sends the queued steps from `state`; `apply` gets the worker's answer. */
  flush(state: PongState): void;
  /** Steps the worker has run since play with student code began. */
  readonly stepsRun: number;
};

export function createStudentPong(
  apply: (state: PongState, events: readonly PongEvent[]) => void,
  onFault: (fault: Fault) => void,
): StudentPong {
  let player: PongPlayer | null = null;
  let queued = 0;
  let input: PongInput | null = null;
  let dtQueued = 0;
  let stepsRun = 0;
  let stopped = false;
  return {
    get active() {
      return player !== null;
    },
    get stepsRun() {
      return stepsRun;
    },
    use(fns) {
      queued = 0;
      stopped = false;
      player = fns
        ? createPongPlayer(
            fns,
            (state, events, done) => {
              stepsRun += done;
              if (player && !stopped) apply(state, events);
            },
            (fault) => {
              stopped = true;
              queued = 0;
              onFault(fault);
            },
          )
        : null;
    },
    queue(next, dt) {
      if (!player) return false;
      if (stopped) return true; // paused by a fault: nothing moves until the student acts
      input = next;
      dtQueued = dt;
      queued = Math.min(MAX_BATCH, queued + 1);
      return true;
    },
    flush(state) {
      if (!player || stopped || queued === 0 || input === null || player.busy) return;
      if (player.request(state, input, dtQueued, queued)) queued = 0;
    },
  };
}
