/**
 * The side-by-side view's two runs: one serve (src/sim/pong/compare.ts) played under the
 * hand-written physics and under the engine, stepped together. The engine loads on demand
 * (./physics.ts); until it has, or if it cannot, only the hand-written run plays. No DOM.
 */
import {
  type BallMover,
  type CompareRun,
  type CompareServe,
  PONG_DT,
  type PongConfig,
  compareStart,
  createCompareRun,
  stepCompareRun,
} from '../../sim/pong';
import { engineMover } from './physics';

export type CompareRuns = {
  readonly hand: CompareRun | null;
  /** Null while the engine loads, or when it could not. */
  readonly engine: CompareRun | null;
  readonly serve: CompareServe;
  /** Starts `id` under both physics; a later start wins over one still loading its engine. */
  start(id: CompareServe, config: PongConfig): Promise<void>;
  /** Steps both runs `n` fixed steps. */
  step(n: number): void;
  /** Both runs as plain data (the automation's `state().runs`). */
  summary(): unknown[];
};

export function createCompareRuns(notice: (text: string) => void): CompareRuns {
  let hand: CompareRun | null = null;
  let engine: CompareRun | null = null;
  let mover: BallMover | null = null;
  let serve: CompareServe = 'shallow';
  let ticket = 0;
  return {
    get hand() {
      return hand;
    },
    get engine() {
      return engine;
    },
    get serve() {
      return serve;
    },
    async start(id, config) {
      const mine = ++ticket;
      serve = id;
      const st = compareStart(id, config);
      hand = createCompareRun(st.state);
      engine = null;
      mover = null;
      try {
        const m = await engineMover(st.engine);
        if (mine !== ticket) return;
        mover = m;
        engine = createCompareRun(st.state);
      } catch (e) {
        notice(
          `The physics engine (planck.js) could not load (${e instanceof Error ? e.message : String(e)}); only the hand-written side runs.`,
        );
      }
    },
    step(n) {
      for (let k = 0; k < n; k++) {
        if (hand) hand = stepCompareRun(hand, PONG_DT);
        if (engine && mover) engine = stepCompareRun(engine, PONG_DT, { mover });
      }
    },
    summary: () =>
      [hand, engine].map((run, i) =>
        run
          ? {
              physics: i === 0 ? 'hand-written' : 'engine',
              ball: run.state.ball,
              score: run.state.score,
              steps: run.steps,
              done: run.done,
              speedDrift: run.speedDrift,
              missedHits: run.missedHits,
              paddleHits: run.paddleHits,
              pathPoints: run.path.length,
            }
          : null,
      ),
  };
}
