/**
 * The real pool table of src/sim/pool (pockets, rolling deceleration, e = 0.95 / 0.8) run by
 * each of its methods, side by side: cost, escapes (balls through a cushion), potted balls and
 * the largest overlap left. There is no exact reference here — the table applies its rolling
 * deceleration once per step, so its motion depends on dt by design — so this measures only
 * cost and the failures the table itself can see. The lab's own `pool-break` scene (the same
 * table with LAB_TABLE_RULES: closed, frictionless, e = 1, in radii) is the one compared against
 * an exact solution and the engines; labBreakTable turns its balls into this table's state.
 */
import type { Ball, Method } from '../physics/index';
import { LAB_TABLE_RULES, type TableState, maxOverlap, rackBreak, stepTable } from '../sim/pool';

export type PoolTableRow = Readonly<{
  method: string;
  /** Cue ball speed, m/s. */
  speed: number;
  dt: number;
  nsPerSimSecond: number;
  escapes: number;
  potted: number;
  /** Largest ball–ball or ball–cushion overlap seen, in ball radii. */
  maxOverlap: number;
}>;

const CASES: readonly { name: string; method: Method; substeps?: number }[] = [
  { name: 'discrete', method: 'discrete' },
  { name: 'pushout', method: 'pushout' },
  { name: 'substep-8', method: 'substep', substeps: 8 },
  { name: 'swept', method: 'swept' },
];

/** Runs a 2-second break of the table for each method; `now` in milliseconds. */
export function runPoolTable(
  speeds: readonly number[],
  dts: readonly number[],
  now: () => number,
  repeats = 3,
): PoolTableRow[] {
  const rows: PoolTableRow[] = [];
  for (const speed of speeds) {
    for (const dt of dts) {
      for (const c of CASES) {
        const steps = Math.round(2 / dt);
        const options = { method: c.method, substeps: c.substeps ?? 4 };
        const start = rackBreak({ speed, dt, ...options });
        const r = start.balls[0]!.radius;
        // One run with the checks, then timed repeats (median).
        let state = start;
        let overlap = 0;
        for (let k = 0; k < steps; k++) {
          state = stepTable(state, dt, options).state;
          overlap = Math.max(overlap, maxOverlap(state));
        }
        const times: number[] = [];
        for (let rep = 0; rep < repeats + 1; rep++) {
          let s = start;
          const t0 = now();
          for (let k = 0; k < steps; k++) s = stepTable(s, dt, options).state;
          if (rep > 0) times.push(now() - t0); // the first run is the warm-up
        }
        times.sort((a, b) => a - b);
        rows.push({
          method: c.name,
          speed,
          dt,
          nsPerSimSecond: (times[times.length >> 1]! * 1e6) / (steps * dt),
          escapes: state.escapes,
          potted: state.potted,
          maxOverlap: overlap / r,
        });
      }
    }
  }
  return rows;
}

/**
 * The pool table (in metres, with LAB_TABLE_RULES) holding the lab `pool-break` scene's balls
 * (in radii, in ball id order: the scene's ball k is the table's ball k): every length and speed
 * multiplied by the ball radius, the inverse of the scene's division (equal to 1 ulp or so, not
 * bit for bit). `options` as rackBreak's. RangeError for the wrong number of balls.
 */
export function labBreakTable(
  balls: readonly Ball[],
  options: Readonly<{ method?: Method; substeps?: number; dt?: number }> = {},
): TableState {
  const base = rackBreak({ ...options, rules: LAB_TABLE_RULES });
  if (!Array.isArray(balls) || balls.length !== base.balls.length) {
    throw new RangeError(`balls must be the break's ${base.balls.length} balls`);
  }
  const r = base.table.dimensions.ballRadius;
  const moving = balls.some((b) => b.velocity.x !== 0 || b.velocity.y !== 0);
  return {
    ...base,
    balls: base.balls.map((b, i) => {
      const lab = balls[i]!;
      return {
        ...b,
        position: { x: lab.position.x * r, y: lab.position.y * r },
        velocity: { x: lab.velocity.x * r, y: lab.velocity.y * r },
      };
    }),
    shots: moving ? 1 : 0,
    phase: moving ? 'rolling' : 'aiming',
  };
}
