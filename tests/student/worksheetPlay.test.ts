/**
 * The worksheet scene on the student's functions, as the code worker plays it
 * (src/student/worksheetPlay.ts), in node: right answers play exactly as the built-in 'discrete'
 * method (the worksheet's own move-then-check), a wrong normal is drawn and bounces differently,
 * and a bad value stops the batch at its step with a fault naming the function.
 */
import { describe, expect, it } from 'vitest';
import {
  type WorksheetState,
  DEFAULT_WORKSHEET_SPEC,
  applyWorksheetAction,
  createWorksheet,
  stepWorksheet,
} from '../../src/sim/worksheet';
import { EXERCISES, type Exercise } from '../../src/student/exercises';
import { WORKSHEET_PLAY, playWorksheet, studentHooks } from '../../src/student/worksheetPlay';
import { SOLUTIONS, load } from './solutions';

const USE: readonly Exercise[] = WORKSHEET_PLAY;
const noLine = () => null;
const right = Object.fromEntries(
  EXERCISES.filter((e) => (USE as readonly string[]).includes(e)).map((e) => [
    e,
    load(e, SOLUTIONS[e]),
  ]),
) as Partial<Record<Exercise, unknown>>;

/** The default scene, shot at the wall's face (it bounces within the first 100 steps). */
function shot(method: 'discrete' | 'swept' = 'discrete'): WorksheetState {
  const s = createWorksheet({ ...DEFAULT_WORKSHEET_SPEC, method });
  return applyWorksheetAction(s, { type: 'shoot', velocity: { x: 10, y: 1 } }).state;
}

function builtIn(s: WorksheetState, n: number): WorksheetState[] {
  const out: WorksheetState[] = [];
  for (let i = 0; i < n; i++) out.push((s = stepWorksheet(s, s.dt).state));
  return out;
}

function student(s: WorksheetState, n: number, fns: Partial<Record<Exercise, unknown>>, batch = 5) {
  const hooks = studentHooks(fns, USE, noLine);
  const states: WorksheetState[] = [];
  for (let done = 0; done < n; done += batch) {
    const r = playWorksheet(s, s.dt, Math.min(batch, n - done), hooks, USE);
    expect(r.fault).toBeNull();
    s = r.state;
    states.push(s);
  }
  return states;
}

describe('the worksheet on the student code', () => {
  it("right answers play as the built-in 'discrete' method through a bounce (to round-off)", () => {
    // The bounce at step 74 is the same reflection written two ways (physics' v − 2(v·n)n and
    // the student's vi + 2·Proj(−vi, n)), so vf agrees to a few ulps, not to the bit.
    const n = 200;
    const mine = student(shot(), n, right, 5);
    const ref = builtIn(shot(), n).filter((_, i) => (i + 1) % 5 === 0);
    expect(ref.at(-1)!.lastBounce).not.toBeNull(); // it did bounce
    expect(mine).toHaveLength(ref.length);
    mine.forEach((s, i) => {
      const r = ref[i]!;
      expect(s.steps).toBe(r.steps);
      for (const [a, b] of [
        [s.ball.position, r.ball.position],
        [s.ball.velocity, r.ball.velocity],
      ] as const) {
        expect(Math.abs(a.x - b.x) + Math.abs(a.y - b.y), `batch ${i}`).toBeLessThan(1e-9);
      }
    });
  });

  it('a normal along the wall (wrong axis) is drawn as the student wrote it and bounces differently', () => {
    const wrong = {
      ...right,
      normalVector: load(
        'normalVector',
        `function normalVector(wall) {
  return new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y).normalized;
}`,
      ),
    };
    const s0 = shot();
    const hooks = studentHooks(wrong, USE, noLine);
    const r0 = playWorksheet(s0, s0.dt, 0, hooks, USE);
    // The probe carries the student's vector: (2, 6)/√40 = (0.316, 0.949), along the wall.
    expect(r0.probe!.walls[0]!.normalVector.x).toBeCloseTo(2 / Math.sqrt(40), 12);
    expect(r0.probe!.walls[0]!.normalVector.y).toBeCloseTo(6 / Math.sqrt(40), 12);
    // The student's response builds its own normal (right), so use the worksheet's response on
    // the student's normal: the bounce flips the part of v along the wall instead.
    const onNormal = {
      wallVector: right.wallVector,
      normalVector: wrong.normalVector,
      isColliding: right.isColliding,
    };
    // 100 steps: the bounce is at step 74, and neither ball has left the table yet.
    const a = student(shot(), 100, onNormal).at(-1)!;
    const b = builtIn(shot(), 100).at(-1)!;
    expect(a.lastBounce).not.toBeNull();
    const vi = a.lastBounce!.vi;
    const t = { x: 2 / Math.sqrt(40), y: 6 / Math.sqrt(40) };
    const along = vi.x * t.x + vi.y * t.y;
    // vf = vi − 2(vi·t)t: the along-wall part reversed, the normal part kept (through the wall).
    expect(a.lastBounce!.vf.x).toBeCloseTo(vi.x - 2 * along * t.x, 12);
    expect(a.lastBounce!.vf.y).toBeCloseTo(vi.y - 2 * along * t.y, 12);
    expect(
      Math.hypot(a.ball.position.x - b.ball.position.x, a.ball.position.y - b.ball.position.y),
    ).toBeGreaterThan(1);
  });

  it('a NaN mid-play stops at that step with a fault naming the function and its input', () => {
    const nan = {
      ...right,
      normalVector: load(
        'normalVector',
        `function normalVector(wall) {
  return { x: NaN, y: 1 };
}`,
      ),
    };
    const s0 = shot();
    const r = playWorksheet(s0, s0.dt, 64, studentHooks(nan, USE, noLine), USE);
    // A step asks normalVector only at a contact, so the fault comes at the bounce (step 74),
    // with the steps before it kept.
    expect(r.fault?.exercise).toBe('normalVector');
    expect(r.fault?.call).toBe('normalVector(wall)');
    expect(r.fault?.message).toMatch(/normalVector's result\.x is NaN/);
    expect(JSON.parse(r.fault!.input)).toEqual({ wall: s0.wall });
    expect(r.probe).toBeNull();
    expect(r.steps.length).toBe(r.state.steps - s0.steps);
  });

  it("a throw names the function and the step's state is the last good one", () => {
    const thrower = {
      ...right,
      isColliding: load(
        'isColliding',
        `function isCollidingWith(ball, wall) {
  if (ball.position.x > 0) throw new Error("past the middle");
  return false;
}`,
      ),
    };
    const s0 = shot();
    const r = playWorksheet(s0, s0.dt, 64, studentHooks(thrower, USE, noLine), USE);
    expect(r.fault?.call).toBe('isCollidingWith(ball, wall)');
    expect(r.fault?.message).toBe('threw Error: past the middle');
    expect(r.state.ball.position.x).toBeLessThanOrEqual(0);
    expect(r.steps.length).toBeGreaterThan(0);
  });

  it("only the exercises in use are the student's: the rest are the worksheet's answers", () => {
    const s0 = shot();
    const broken = { ...right, wallVector: () => ({ x: 1, y: 0 }) };
    const r = playWorksheet(s0, s0.dt, 0, studentHooks(broken, ['isColliding'], noLine), [
      'isColliding',
    ]);
    expect(r.probe!.walls[0]!.wallVector).toEqual({ x: 2, y: 6 });
  });
});
