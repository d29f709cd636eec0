/**
 * The student-code boundary hook (src/sim/pong/student.ts). Expectations are derived by hand
 * from the worksheet's update rule, p' = p + v·dt, with the field's top at height/2 = 4.5 and
 * r = 0.18 (so a ball touches the top when y = 4.32), dt = 1/120.
 */
import { describe, expect, it } from 'vitest';
import {
  type BoundaryFn,
  IDLE_INPUT,
  PONG_DT,
  type PongState,
  stepPong,
} from '../../../src/sim/pong';
import { deepFreeze, playing } from './helpers';

const TOP = 4.5;
const R = 0.18;

/** The worksheet's answer to Q3: past a wall → put it back on the wall and turn vy toward the field. */
const correct: BoundaryFn = (ball, bounds) => {
  const p = { ...ball.position };
  const v = { ...ball.velocity };
  if (p.y + ball.radius > bounds.max.y) {
    p.y = bounds.max.y - ball.radius;
    v.y = -Math.abs(v.y);
  } else if (p.y - ball.radius < bounds.min.y) {
    p.y = bounds.min.y + ball.radius;
    v.y = Math.abs(v.y);
  }
  return { position: p, velocity: v };
};

/** A common first attempt: flip vy whenever past a wall, no position fix, no approach check. */
const flipWhenPast: BoundaryFn = (ball, bounds) => {
  const v = { ...ball.velocity };
  if (ball.position.y + ball.radius > bounds.max.y || ball.position.y - ball.radius < bounds.min.y)
    v.y = -v.y;
  return { position: ball.position, velocity: v };
};

function run(
  s: PongState,
  steps: number,
  boundary: BoundaryFn,
  order?: 'move-then-check' | 'check-then-move',
) {
  const ys: number[] = [];
  const vys: number[] = [];
  let wallEvents = 0;
  for (let i = 0; i < steps; i++) {
    const out = stepPong(s, IDLE_INPUT, PONG_DT, {
      student: { boundary, ...(order ? { order } : {}) },
    });
    s = out.state;
    wallEvents += out.events.filter((e) => e.type === 'wall').length;
    ys.push(s.ball.position.y);
    vys.push(s.ball.velocity.y);
  }
  return { s, ys, vys, wallEvents };
}

describe('student boundary hook', () => {
  it('is optional: no hook, {} or a hook without boundary step exactly like the built-in game', () => {
    const s = playing({ x: 0, y: 4 }, { x: 6, y: 9 });
    const plain = stepPong(s, IDLE_INPUT, PONG_DT);
    expect(stepPong(s, IDLE_INPUT, PONG_DT, {})).toEqual(plain);
    expect(stepPong(s, IDLE_INPUT, PONG_DT, { student: { order: 'check-then-move' } })).toEqual(
      plain,
    );
  });

  it("move-then-check (the worksheet's way): the ball ends every step inside the field and bounces once", () => {
    // y0 = 4.22, vy = 12: one step is 0.1 up, to 4.32 + 0.0 → then 4.42 > 4.32 on the second step.
    const { ys, vys, wallEvents } = run(playing({ x: 0, y: 4.22 }, { x: 3, y: 12 }), 40, correct);
    for (const y of ys) expect(y + R).toBeLessThanOrEqual(TOP + 1e-12);
    // Step 1 lands at 4.32 exactly touching (not past: no bounce); step 2 would reach 4.42 and is
    // put back on the wall at 4.32 heading down; then it moves away 0.1 per step.
    expect(ys[0]).toBeCloseTo(4.32, 12);
    expect(vys[0]).toBe(12);
    expect(ys[1]).toBeCloseTo(4.32, 12);
    expect(vys[1]).toBe(-12);
    expect(ys[2]).toBeCloseTo(4.22, 12);
    expect(wallEvents).toBe(1);
  });

  it('check-then-move (Q3c): the step that reaches the wall ends past it, still heading out; the next step brings it back', () => {
    const { ys, vys, wallEvents } = run(
      playing({ x: 0, y: 4.22 }, { x: 3, y: 12 }),
      40,
      correct,
      'check-then-move',
    );
    // Step 1: check at 4.22 (fine), move to 4.32. Step 2: check at 4.32 (touching, fine), move
    // to 4.42: drawn 0.1 (= |vy|·dt) into the wall, vy still +12. Step 3: the check puts it back
    // at 4.32 and turns it, then it moves: 4.22.
    expect(ys[1]).toBeCloseTo(4.42, 12);
    expect(ys[1]! + R - TOP).toBeCloseTo(12 * PONG_DT, 12);
    expect(vys[1]).toBe(12);
    expect(ys[2]).toBeCloseTo(4.22, 12);
    expect(vys[2]).toBe(-12);
    // It never escapes (at most one step's travel past the wall) and does not stick: one bounce.
    for (const y of ys) expect(y + R - TOP).toBeLessThanOrEqual(12 * PONG_DT + 1e-12);
    expect(wallEvents).toBe(1);
  });

  it('a fast ball under check-then-move is drawn deep in the wall for a step, but still comes back', () => {
    const vy = 120; // 1 unit per step
    const { ys } = run(playing({ x: 0, y: 4.0 }, { x: 1, y: vy }), 6, correct, 'check-then-move');
    expect(Math.max(...ys) + R - TOP).toBeCloseTo(0.68, 12); // 4.0 → 5.0: 0.68 past the wall
    expect(ys[5]!).toBeLessThan(TOP - R);
  });

  it('flip-when-past with no approach check: a ball that starts in the wall leaving slowly sticks in it (both orders)', () => {
    // 0.1 inside, leaving at 2 units/s (1/60 per step): each step it is still inside, so vy is
    // flipped back and forth; it stays in the wall, jittering, while it slides along x.
    for (const order of ['move-then-check', 'check-then-move'] as const) {
      const { ys, vys } = run(
        playing({ x: -4, y: 4.42 }, { x: 5, y: -2 }),
        60,
        flipWhenPast,
        order,
      );
      for (const y of ys) expect(y + R).toBeGreaterThan(TOP);
      const flips = vys.filter((v, i) => i > 0 && Math.sign(v) !== Math.sign(vys[i - 1]!)).length;
      expect(flips).toBeGreaterThan(50);
    }
    // The correct boundary lets the same ball out at once (it is put on the wall, heading down).
    const fixed = run(playing({ x: -4, y: 4.42 }, { x: 5, y: -2 }), 60, correct);
    expect(fixed.ys[59]! + R).toBeLessThan(TOP - 0.9);
  });

  it('a point is scored from the position the boundary returns', () => {
    const teleport: BoundaryFn = (ball) => ({
      position: { x: 8.5, y: 0 },
      velocity: ball.velocity,
    });
    const s = playing({ x: 0, y: 0 }, { x: 1, y: 1 });
    const out = stepPong(s, IDLE_INPUT, PONG_DT, { student: { boundary: teleport } });
    expect(out.state.score).toEqual([1, 0]); // 8.5 > width/2 + r = 8.18: past the right goal line
    expect(out.events.map((e) => e.type)).toContain('score');
    const back: BoundaryFn = (ball) => ({ position: { x: -8.19, y: 0 }, velocity: ball.velocity });
    expect(stepPong(s, IDLE_INPUT, PONG_DT, { student: { boundary: back } }).state.score).toEqual([
      0, 1,
    ]);
    const edge: BoundaryFn = (ball) => ({ position: { x: 8.18, y: 0 }, velocity: ball.velocity });
    expect(stepPong(s, IDLE_INPUT, PONG_DT, { student: { boundary: edge } }).state.score).toEqual([
      0, 0,
    ]);
  });

  it('paddles stay built in: the ball still bounces off a paddle with a boundary that does nothing', () => {
    const nothing: BoundaryFn = (ball) => ({ position: ball.position, velocity: ball.velocity });
    // Left paddle's face at x = -7.3 + 0.15 + r = -6.97; the ball heads for it at 6 units/s.
    let s = playing({ x: -6.5, y: 0 }, { x: -6, y: 0 });
    let hits = 0;
    for (let i = 0; i < 30; i++) {
      const out = stepPong(s, IDLE_INPUT, PONG_DT, { student: { boundary: nothing } });
      hits += out.events.filter((e) => e.type === 'paddle').length;
      s = out.state;
    }
    expect(hits).toBe(1);
    expect(s.ball.velocity.x).toBeGreaterThan(0);
  });

  it('bad results throw a RangeError naming the part; the ball the student gets is a copy', () => {
    const s = deepFreeze(playing({ x: 0, y: 0 }, { x: 1, y: 1 }));
    const call = (b: BoundaryFn) => () =>
      stepPong(s, IDLE_INPUT, PONG_DT, { student: { boundary: b } });
    expect(call(() => undefined as never)).toThrow(/must return \{ position, velocity \}/);
    expect(call((b) => ({ position: { x: NaN, y: 0 }, velocity: b.velocity }))).toThrow(
      /boundary\(ball, bounds\)\.position\.x must be a finite number/,
    );
    expect(call((b) => ({ position: b.position }) as never)).toThrow(/velocity must be a vector/);
    // A boundary that scribbles on its argument changes nothing outside it.
    const scribble: BoundaryFn = (b) => {
      (b.position as { x: number }).x = 99;
      return { position: { x: 0, y: 0 }, velocity: { x: 1, y: 1 } };
    };
    expect(call(scribble)).not.toThrow();
  });

  it('the boundary is only asked during play and gets the field as bounds', () => {
    const seen: { min: { x: number; y: number }; max: { x: number; y: number } }[] = [];
    const spy: BoundaryFn = (b, bounds) => {
      seen.push(bounds);
      return { position: b.position, velocity: b.velocity };
    };
    const counting = {
      ...playing({ x: 0, y: 0 }, { x: 1, y: 1 }),
      phase: 'countdown' as const,
      countdown: 1,
    };
    stepPong(counting, IDLE_INPUT, PONG_DT, { student: { boundary: spy } });
    expect(seen).toEqual([]);
    stepPong(playing({ x: 0, y: 0 }, { x: 1, y: 1 }), IDLE_INPUT, PONG_DT, {
      student: { boundary: spy },
    });
    expect(seen).toEqual([{ min: { x: -8, y: -4.5 }, max: { x: 8, y: 4.5 } }]);
  });
});
