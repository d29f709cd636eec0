/**
 * createBallWorld (src/physics/world.ts): advanceBalls' swept step with the event queue kept
 * between steps. Expectations: closed forms (a head-on pair, parallel walls), advanceBalls itself
 * (the same contacts, positions to round-off), and counts of the predictions it saves.
 */
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  advanceBalls,
  createBallWorld,
  createWallIndex,
} from '../../src/physics';
import { gasScene } from '../../src/lab/scaling';
import '../matchers';

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});

const energy = (balls: readonly Ball[]) =>
  balls.reduce((e, b) => e + b.velocity.x ** 2 + b.velocity.y ** 2, 0);

describe('createBallWorld', () => {
  it('a head-on pair predicted steps ahead meets at t = 4, at the end of step 8', () => {
    // Centres 10 apart closing at 2: touching (gap 2r = 2) after (10 − 2) / 2 = 4 s. With
    // dt = 0.5 and 4 steps of lookahead the contact is predicted at step 5 and kept.
    const w = createBallWorld([ball(-5, 0, 1, 0), ball(5, 0, -1, 0)], []);
    const contacts: number[] = [];
    for (let k = 0; k < 10; k++) {
      const r = w.step(0.5);
      if (r.hits.length > 0) contacts.push(k, r.hits[0]!.time);
    }
    expect(contacts).toEqual([7, 0.5]);
    // Velocities exchanged at x = ∓1; one more second apart: x = ∓2.
    expect(w.balls()[0]!.position).toBeVec(-2, 0);
    expect(w.balls()[1]!.position).toBeVec(2, 0);
    expect(w.balls()[0]!.velocity).toEqual({ x: -1, y: 0 });
  });

  it('gives advanceBalls’ contacts on a gas of 300, to round-off, and keeps the energy', () => {
    const scene = gasScene(300, 4);
    const walls = createWallIndex(scene.walls);
    const w = createBallWorld(scene.balls, walls);
    let balls: readonly Ball[] = scene.balls;
    let a = 0;
    let b = 0;
    for (let k = 0; k < 60; k++) {
      const r = advanceBalls(balls, walls, 1 / 60, { method: 'swept' });
      balls = r.balls;
      a += r.hits.length;
      b += w.step(1 / 60).hits.length;
    }
    expect(a).toBeGreaterThan(100);
    expect(b).toBe(a);
    let worst = 0;
    w.balls().forEach((x, i) => {
      const y = balls[i]!;
      worst = Math.max(worst, Math.hypot(x.position.x - y.position.x, x.position.y - y.position.y));
    });
    expect(worst).toBeLessThan(1e-8);
    const e0 = energy(scene.balls);
    expect(Math.abs(energy(w.balls()) - e0) / e0).toBeLessThan(1e-13);
  });

  it('re-predicts only the balls an event touched and those whose window ends', () => {
    // advanceBalls predicts every ball every step: 60 × n. With windows of 5 steps each ball is
    // renewed about once per 5 steps (60n / 5), plus 2 per contact: well under half of 60n.
    const n = 500;
    const scene = gasScene(n, 2);
    const w = createBallWorld(scene.balls, scene.walls);
    let contacts = 0;
    for (let k = 0; k < 60; k++) contacts += w.step(1 / 60).hits.length;
    const { predictions, rebuilds, steps } = w.stats();
    expect([rebuilds, steps]).toEqual([1, 60]);
    expect(predictions).toBeLessThanOrEqual(n + (60 * n) / 5 + 2 * contacts);
    expect(predictions).toBeLessThan(0.4 * 60 * n);
  });

  it('capped at 3 contacts a step it waits, says so, and carries on next step', () => {
    // Walls y = 0 and y = 3, r = 1, |vy| = 10: contacts every 0.1 s from t = 0.05.
    const walls: Segment[] = [
      { a: { x: -100, y: 0 }, b: { x: 100, y: 0 } },
      { a: { x: -100, y: 3 }, b: { x: 100, y: 3 } },
    ];
    const w = createBallWorld([ball(0, 1.5, 0, 10)], walls, { maxEvents: 3 });
    const first = w.step(1);
    expect(first.hits).toHaveLength(3);
    expect(first.capped).toBe(true);
    expect(first.timeLeft).toBeCloseTo(0.65, 12);
    expect(first.balls[0]!.position.y).toBeCloseTo(1, 12); // waiting at the 4th contact
    // From y = 1 the ball reaches the top contact (y = 2) 0.1 s later: a 0.05 s step holds
    // only the bottom contact it waited at, resolved at once.
    const second = w.step(0.05);
    expect(second.capped).toBe(false);
    expect(second.hits).toHaveLength(1);
    expect(second.hits[0]!.time).toBe(0);
    expect(w.stats().rebuilds).toBe(2);
  });

  it('captures at sensors as advanceBalls does', () => {
    const sensors: Segment[] = [{ a: { x: 0, y: 5 }, b: { x: 0, y: -5 } }];
    const w = createBallWorld([ball(2, 0, -4, 0), ball(-2, 4, 4, 0)], [], { sensors });
    const r = w.step(1);
    expect(r.captured).toEqual([{ ball: 0, sensor: 0, time: 0.5, position: { x: 0, y: 0 } }]);
    expect(w.step(1).balls[0]!.position).toBeVec(0, 0); // a captured ball stays where it crossed
  });

  it('degenerate starts resolve as in advanceBalls: coincident balls part, a centre on a wall leaves', () => {
    // Coincident: moved apart along −(vi − vj)/|vi − vj| = −x, half of 2r each, then they
    // separate at their own speeds (the rule in balls.ts). On a wall: bounced off it at t = 0
    // and moved out to just touching (events.ts), never a freeze at the cap.
    const w = createBallWorld([ball(0, 0, 1, 0), ball(0, 0, -1, 0)], [], { maxEvents: 50 });
    const r = w.step(0.5);
    expect(r.capped).toBe(false);
    expect(r.balls[0]!.position).toBeVec(-1.5, 0);
    expect(r.balls[1]!.position).toBeVec(1.5, 0);
    const floor: Segment[] = [{ a: { x: -10, y: 0 }, b: { x: 10, y: 0 } }];
    const on = createBallWorld([ball(0, 0, 0, -2)], floor, { maxEvents: 50 });
    const s = on.step(0.5);
    expect(s.capped).toBe(false);
    expect(s.hits).toHaveLength(1);
    expect(s.balls[0]!.velocity).toEqual({ x: 0, y: 2 });
    expect(s.balls[0]!.position.y).toBeCloseTo(1 + 2 * 0.5, 12);
  });

  it('refuses bad input by name', () => {
    expect(() => createBallWorld([ball(0, Number.NaN, 0, 0)], [])).toThrow(/balls\[0\]\.position/);
    expect(() => createBallWorld([ball(0, 0, 0, 0, -1)], [])).toThrow(/balls\[0\]\.radius/);
    expect(() => createBallWorld([], [], { lookahead: 1.5 })).toThrow(/lookahead/);
    expect(() => createBallWorld([], [], { ballRestitution: -1 })).toThrow(/ballRestitution/);
    expect(() => createBallWorld([ball(0, 0, 1, 0)], []).step(-1)).toThrow(/dt/);
  });
});

describe('advanceBalls reuses one solver: no state leaks from call to call', () => {
  it('the same input gives the same bits after a bigger call and after a capped one', () => {
    // Regression guard for the reused buffers (event store, queue, grid): a stale event id, an
    // unreset counter or grid cell would change the second answer.
    const scene = gasScene(40, 3);
    const run = () => advanceBalls(scene.balls, scene.walls, 0.5, { method: 'swept' });
    const first = JSON.stringify(run());
    advanceBalls(gasScene(1000, 1).balls, gasScene(1000, 1).walls, 0.1, { method: 'swept' });
    expect(JSON.stringify(run())).toBe(first);
    const capped = advanceBalls(scene.balls, scene.walls, 5, { method: 'swept', maxEvents: 7 });
    expect(capped.capped).toBe(true); // stopped with events still in the queue
    expect(JSON.stringify(run())).toBe(first);
  });
});
