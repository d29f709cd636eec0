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
import { hashState } from '../../src/sim/determinism';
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

  it('steps of changing length, zero among them, still give advanceBalls’ contacts', () => {
    // A shorter step ends before windows handed out by the step before it, and a zero step
    // predicts nothing and may resolve contacts due now. Every step's contact count must match
    // advanceBalls' for 120 steps on eight gases. The positions agree to round-off, but a gas
    // doubles a difference every few contacts (its Lyapunov exponent), so they are compared over
    // the first 60 steps: measured worst 2.2e-10 (seed 3) for the cell-crossing world and
    // 2.1e-10 for the windowed one before it; after 120 steps both reach 1.7e-7 on seed 3.
    for (const seed of [1, 2, 3, 4, 5, 6, 7, 8]) {
      const scene = gasScene(200, seed);
      const walls = createWallIndex(scene.walls);
      const w = createBallWorld(scene.balls, walls);
      let balls: readonly Ball[] = scene.balls;
      const dts = [1 / 30, 1 / 240, 0, 1 / 60, 1 / 500, 1 / 20, 0, 1 / 120];
      let contacts = 0;
      let worst = 0;
      for (let k = 0; k < 120; k++) {
        const dt = dts[k % dts.length]!;
        const r = advanceBalls(balls, walls, dt, { method: 'swept' });
        balls = r.balls;
        contacts += r.hits.length;
        expect(w.step(dt).hits.length).toBe(r.hits.length);
        if (k >= 60) continue;
        w.balls().forEach((x, i) => {
          const y = balls[i]!;
          const d = Math.hypot(x.position.x - y.position.x, x.position.y - y.position.y);
          worst = Math.max(worst, d);
        });
      }
      expect(contacts).toBeGreaterThan(900);
      expect(worst).toBeLessThan(1e-9);
    }
  });

  it("a step shorter than the rounding of the world's clock still simulates its whole dt", () => {
    // After 200 steps of 1/60 the epoch's clock reads 3.33 s, whose ulp is 4.4e-16: a step of
    // 1e-16 from there rounds to no step at all (now + dt === now), and the world stood still
    // without saying so. It now starts a new epoch first whenever its clock exceeds 256 of the
    // step, so 50 such steps move a ball at 1 unit/s by 5e-15 (to the 4.4e-16 rounding of x).
    const w = createBallWorld([ball(0, 0, 1, 0)], []);
    for (let k = 0; k < 200; k++) w.step(1 / 60);
    const x0 = w.positions()[0]!;
    expect(x0).toBeCloseTo(200 / 60, 12);
    for (let k = 0; k < 50; k++) w.step(1e-16);
    expect(Math.abs(w.positions()[0]! - x0 - 5e-15)).toBeLessThan(1e-15);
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
    expect(w.balls()[0]!.position.y).toBeCloseTo(1, 12); // waiting at the 4th contact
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
    w.step(1);
    expect(w.balls()[0]!.position).toBeVec(0, 0); // a captured ball stays where it crossed
  });

  it('degenerate starts resolve as in advanceBalls: coincident balls part, a centre on a wall leaves', () => {
    // Coincident: moved apart along −(vi − vj)/|vi − vj| = −x, half of 2r each, then they
    // separate at their own speeds (the rule in balls.ts). On a wall: bounced off it at t = 0
    // and moved out to just touching (events.ts), never a freeze at the cap.
    const w = createBallWorld([ball(0, 0, 1, 0), ball(0, 0, -1, 0)], [], { maxEvents: 50 });
    const r = w.step(0.5);
    expect(r.capped).toBe(false);
    expect(w.balls()[0]!.position).toBeVec(-1.5, 0);
    expect(w.balls()[1]!.position).toBeVec(1.5, 0);
    const floor: Segment[] = [{ a: { x: -10, y: 0 }, b: { x: 10, y: 0 } }];
    const on = createBallWorld([ball(0, 0, 0, -2)], floor, { maxEvents: 50 });
    const s = on.step(0.5);
    expect(s.capped).toBe(false);
    expect(s.hits).toHaveLength(1);
    expect(on.balls()[0]!.velocity).toEqual({ x: 0, y: 2 });
    expect(on.balls()[0]!.position.y).toBeCloseTo(1 + 2 * 0.5, 12);
  });

  it('gives the pinned bits over rebuilds, captures and caps', () => {
    // Hashes of every step's contacts, captures and caps and the final balls, computed with the
    // cell-crossing world (events.ts): a gas over a forced rebuild (300 > 256 steps), balls
    // captured by a sensor (taken out of their cells, their queued events stale), and a cap of
    // 4 contacts a step with windows of 3 steps (a rebuild after almost every step). A change
    // to any rounding in the event loop moves them; one that is meant says why in its commit.
    const trace = (n: number, seed: number, steps: number, options: object) => {
      const scene = gasScene(n, seed);
      const w = createBallWorld(scene.balls, scene.walls, options);
      const out: unknown[] = [];
      for (let k = 0; k < steps; k++) {
        const r = w.step(1 / 60);
        out.push(
          r.hits.map((h) => [h.time, h.ball, h.index, h.position, h.after]),
          r.captured,
          r.capped,
          r.timeLeft,
        );
      }
      out.push(w.balls(), w.stats());
      return hashState(out);
    };
    const sensors: Segment[] = [{ a: { x: 0, y: -20 }, b: { x: 0, y: 20 } }];
    expect(trace(400, 5, 300, {})).toBe('8e12398c');
    expect(trace(60, 2, 200, { sensors })).toBe('14d9046e');
    expect(trace(200, 3, 40, { maxEvents: 4, lookahead: 2 })).toBe('5adf5c09');
  });

  it('in those runs the balls keep their energy, stay inside the box and never overlap', () => {
    // What the hashes above pin is also right: the gas is elastic (e = 1, no friction), so the
    // energy stays; no ball leaves the walls or sinks into another, across the forced rebuild
    // and under a cap of 4 contacts a step.
    const check = (n: number, seed: number, steps: number, options: object) => {
      const scene = gasScene(n, seed);
      const w = createBallWorld(scene.balls, scene.walls, options);
      const xs = scene.walls.flatMap((s) => [s.a.x, s.b.x]);
      const half = Math.max(...xs);
      const e0 = energy(scene.balls);
      let contacts = 0;
      let capped = 0;
      let drift = 0;
      let deepest = -Infinity;
      for (let k = 0; k < steps; k++) {
        const r = w.step(1 / 60);
        contacts += r.hits.length;
        if (r.capped) capped++;
        const balls = w.balls();
        drift = Math.max(drift, Math.abs(energy(balls) - e0) / e0);
        // Pairs by a sweep along x (radius 1: only balls less than 2 apart in x can touch).
        const byX = [...balls].sort((p, q) => p.position.x - q.position.x);
        for (let i = 0; i < byX.length; i++) {
          const a = byX[i]!;
          const out = Math.max(Math.abs(a.position.x), Math.abs(a.position.y)) - (half - a.radius);
          deepest = Math.max(deepest, out);
          for (let j = i + 1; j < byX.length; j++) {
            const b = byX[j]!;
            if (b.position.x - a.position.x >= a.radius + b.radius) break;
            const d = Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y);
            deepest = Math.max(deepest, a.radius + b.radius - d);
          }
        }
      }
      expect(drift, 'relative energy drift').toBeLessThan(1e-12);
      expect(deepest, 'deepest overlap or escape').toBeLessThan(1e-9);
      return { contacts, capped, stats: w.stats() };
    };
    const gas = check(400, 5, 300, {});
    expect(gas.contacts).toBeGreaterThan(300);
    expect(gas.stats.rebuilds).toBeGreaterThanOrEqual(2); // the run crossed a forced rebuild
    const tight = check(200, 3, 40, { maxEvents: 4, lookahead: 2 });
    expect(tight.capped).toBeGreaterThan(0); // the cap was reached, and nothing went wrong
  });

  it('gives the balls as flat arrays, reused, equal to balls() to the bit', () => {
    const scene = gasScene(50, 6);
    const w = createBallWorld(scene.balls, scene.walls);
    const flat = (balls: readonly Ball[], key: 'position' | 'velocity') =>
      balls.flatMap((b) => [b[key].x, b[key].y]);
    // Before any step: the balls given (none coincide, so none was moved apart).
    expect([...w.positions()]).toEqual(flat(scene.balls, 'position'));
    expect([...w.velocities()]).toEqual(flat(scene.balls, 'velocity'));
    const p = w.positions();
    const first = w.balls();
    let contacts = 0;
    for (let k = 0; k < 30; k++) contacts += w.step(1 / 60).hits.length;
    expect(contacts).toBeGreaterThan(0);
    expect(w.positions()).toBe(p); // the same array, overwritten
    expect(w.balls()).not.toBe(first);
    expect(w.balls()).toBe(w.balls()); // built once per step
    expect([...w.positions()]).toEqual(flat(w.balls(), 'position'));
    expect([...w.velocities()]).toEqual(flat(w.balls(), 'velocity'));
    // Free flight from the last contact: a ball untouched for a step moved by exactly v·dt
    // from where it was (p + v·(t − tl) with the same tl gives the same bits as the objects).
    const before = Float64Array.from(w.positions());
    const hit = new Set<number>();
    for (const h of w.step(1 / 60).hits) {
      hit.add(h.ball);
      if (h.kind === 'ball') hit.add(h.index);
    }
    for (let i = 0; i < 50; i++) {
      if (hit.has(i)) continue;
      const v = w.balls()[i]!.velocity;
      expect(w.positions()[2 * i]).toBeCloseTo(before[2 * i]! + v.x / 60, 12);
      expect(w.positions()[2 * i + 1]).toBeCloseTo(before[2 * i + 1]! + v.y / 60, 12);
    }
  });

  it('with hits off, counts the same contacts (pairs and walls), to the same bits', () => {
    // A world asked for no hits only counts them (its log keeps nothing): the physics must be
    // the very same, step by step, as a world that records every hit.
    const scene = gasScene(200, 3, 0.4);
    const walls = createWallIndex(scene.walls);
    const kept = createBallWorld(scene.balls, walls);
    const counted = createBallWorld(scene.balls, walls, { hits: false });
    let walled = 0;
    for (let k = 0; k < 60; k++) {
      const a = kept.step(1 / 60);
      const b = counted.step(1 / 60);
      walled += a.hits.filter((h) => h.kind === 'wall').length;
      expect(b.hits).toEqual([]);
      expect(b.contacts).toBe(a.hits.length);
      expect(a.contacts).toBe(a.hits.length);
    }
    expect(walled).toBeGreaterThan(0);
    expect([...counted.positions()]).toEqual([...kept.positions()]);
    expect([...counted.velocities()]).toEqual([...kept.velocities()]);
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
