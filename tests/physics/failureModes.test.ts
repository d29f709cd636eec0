/**
 * Where each method is expected to fail, checked both ways: the naive methods really do fail
 * there (so the debugger and the lab have something true to show), and `swept` does not.
 */
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Method,
  type Segment,
  advanceBall,
  circleHitsSegment,
  distanceToSegment,
  length,
  vec2,
} from '../../src/physics';
import { DEFAULT_PONG_CONFIG, IDLE_INPUT, NO_BUGS, PONG_DT, stepPong } from '../../src/sim/pong';
import { playing } from '../sim/pong/helpers';
import '../matchers';

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: vec2(x, y),
  velocity: vec2(vx, vy),
  radius,
});

/** Runs `steps` steps and returns every state (the start included). */
function run(
  start: Ball,
  walls: readonly Segment[],
  dt: number,
  steps: number,
  method: Method,
  substeps = 4,
) {
  const states: Ball[] = [start];
  let b = start;
  for (let i = 0; i < steps; i++) {
    b = advanceBall(b, walls, dt, { method, substeps, maxBounces: 256 }).ball;
    states.push(b);
  }
  return states;
}

/** A paper wall: the zero-thickness segment x = 0, |y| ≤ 10. */
const paper: Segment = { a: vec2(0, -10), b: vec2(0, 10) };

/** True when the ball, fired at the paper wall from x < 0, ended up on the far side. */
function tunnels(stepLength: number, phase: number, method: Method, substeps = 4): boolean {
  // Start so that after k whole steps the centre sits at phase·stepLength before the wall's
  // capture band, to try every alignment of steps with the wall.
  const r = 1;
  const x0 = -3 * stepLength - r - phase * stepLength;
  const states = run(ball(x0, 0, stepLength, 0), [paper], 1, 8, method, substeps);
  return states.some((s) => s.position.x > r);
}

describe('tunnelling: where one long step jumps a wall', () => {
  const phases = Array.from({ length: 41 }, (_, i) => i / 40);

  it('overlap detection misses the wall entirely only once a step exceeds 2r + thickness', () => {
    // The product's own pieces: free flight by advanceBall (no walls) and the worksheet's
    // IsCollidingWith (circleHitsSegment). Expected, by hand: from x0 = −3L − 1 − pL the centre
    // is at (k − 3 − p)L − 1 after k steps, inside the band |x| ≤ 1 when 0 ≤ (k − 3 − p)L ≤ 2;
    // the least such multiple of L is 0 for p ∈ {0, 1} and (1 − p)L otherwise, so some step
    // overlaps iff p ∈ {0, 1} or (1 − p)L ≤ 2, i.e. (40 − i)·L ≤ 80 for p = i / 40.
    const overlapsSomewhere = (L: number, i: number) => {
      const x0 = -3 * L - 1 - (i / 40) * L;
      const states = run(ball(x0, 0, L, 0), [], 1, 8, 'discrete');
      return states
        .slice(1)
        .some((s) => circleHitsSegment({ center: s.position, radius: 1 }, paper));
    };
    for (const L of [0.5, 1, 1.5, 1.99, 2.2, 3, 10]) {
      for (let i = 0; i <= 40; i++) {
        expect(overlapsSomewhere(L, i)).toBe(i === 0 || i === 40 || (40 - i) * L <= 80);
      }
    }
    // So every alignment is caught while L ≤ 2, and some alignment is missed beyond.
    for (const L of [2.2, 3, 10])
      expect(phases.some((_, i) => !overlapsSomewhere(L, i))).toBe(true);
  });

  it('discrete never tunnels a paper wall while a step is shorter than r', () => {
    for (const L of [0.25, 0.5, 0.99]) {
      for (const p of phases) expect(tunnels(L, p, 'discrete')).toBe(false);
    }
  });

  it('discrete and pushout tunnel a paper wall for some alignment once a step exceeds r', () => {
    // Finding: the textbook bound is 2r + thickness, but with the approach check a step that ends
    // with the centre past a zero-thickness wall's line sees the normal flip to the far side
    // ("moving away"), so the ball is let through: for a paper wall the bound is r.
    for (const method of ['discrete', 'pushout'] as const) {
      for (const L of [1.2, 1.9, 2.2, 10, 1000]) {
        expect(phases.some((p) => tunnels(L, p, method))).toBe(true);
      }
    }
  });

  it('substep ×4 tunnels once a sub-step exceeds r, not before', () => {
    for (const p of phases) expect(tunnels(3.9, p, 'substep', 4)).toBe(false); // 0.975 per sub-step
    expect(phases.some((p) => tunnels(4.8, p, 'substep', 4))).toBe(true); // 1.2 per sub-step
  });

  it('swept never tunnels, at step lengths from 1e-6 to 1e6 radii', () => {
    for (const L of [1e-6, 1e-3, 1, 2.2, 1e3, 1e6]) {
      for (const p of phases) expect(tunnels(L, p, 'swept')).toBe(false);
    }
  });
});

describe('sticking: a bounce without an approach check', () => {
  const floor: Segment = { a: vec2(-100, 0), b: vec2(100, 0) };

  it('without the check the ball jitters inside the wall, flipping every step (Pong’s bug switch)', () => {
    // The product's naive path: Pong's discrete step with noApproachCheck and
    // noPositionCorrection. Expected, by hand: the ball starts 0.1 inside the top wall leaving at
    // vy = −2, so each step moves it 2·dt, still inside (2·dt < 0.1), and is flipped: y
    // alternates between y0 − 2dt and y0 while x advances 5·dt a step. With the check it keeps
    // vy = −2 and is out after 0.1 / (2·dt) steps.
    const bugs = { ...NO_BUGS, noApproachCheck: true, noPositionCorrection: true };
    const C = DEFAULT_PONG_CONFIG;
    const y0 = C.height / 2 - C.ballRadius + 0.1;
    const dt = PONG_DT;
    expect(2 * dt).toBeLessThan(0.1);
    let s = playing({ x: -4, y: y0 }, { x: 5, y: -2 }, { bugs });
    for (let k = 1; k <= 30; k++) {
      s = stepPong(s, IDLE_INPUT, dt).state;
      expect(s.ball.position.y).toBeCloseTo(k % 2 ? y0 - 2 * dt : y0, 9);
      expect(s.ball.velocity.y).toBeCloseTo(k % 2 ? 2 : -2, 9);
      expect(s.ball.position.x).toBeCloseTo(-4 + 5 * dt * k, 12);
    }
    let f = playing(
      { x: -4, y: y0 },
      { x: 5, y: -2 },
      { bugs: { ...bugs, noApproachCheck: false } },
    );
    for (let k = 1; k <= 30; k++) {
      f = stepPong(f, IDLE_INPUT, dt).state;
      expect(f.ball.velocity.y).toBeCloseTo(-2, 12);
      expect(f.ball.position.y).toBeCloseTo(y0 - 2 * dt * k, 12);
    }
  });

  it('with the approach check (every method) it bounces once and leaves', () => {
    for (const method of ['discrete', 'pushout', 'substep', 'swept'] as const) {
      let b = ball(0, 1.1, 0, -12);
      for (let i = 0; i < 20; i++) {
        b = advanceBall(b, [floor], 0.05, { method, restitution: 0.5 }).ball;
      }
      expect(b.position.y).toBeGreaterThan(1);
      expect(b.velocity.y).toBeCloseTo(6, 9);
    }
  });
});

describe('an acute wedge (10°): the ball driven into the apex', () => {
  const half = (5 * Math.PI) / 180;
  const wedge: Segment[] = [
    { a: vec2(0, 0), b: vec2(50 * Math.cos(half), 50 * Math.sin(half)) },
    { a: vec2(0, 0), b: vec2(50 * Math.cos(half), -50 * Math.sin(half)) },
  ];
  const start = ball(40, 0.3, -30, 0, 0.5);

  it('discrete ends steps deep inside the walls (penetration over half a radius)', () => {
    const states = run(start, wedge, 1 / 30, 200, 'discrete');
    const depth = Math.max(
      ...states.map((s) => Math.max(...wedge.map((w) => 0.5 - distanceToSegment(s.position, w)))),
    );
    expect(depth).toBeGreaterThan(0.25);
  });

  it('swept never overlaps either wall and comes back out of the wedge', () => {
    const states = run(start, wedge, 1 / 30, 200, 'swept');
    for (const s of states) {
      for (const w of wedge) expect(distanceToSegment(s.position, w)).toBeGreaterThan(0.5 - 1e-9);
      expect(length(s.velocity)).toBeCloseTo(30, 9);
    }
    expect(states.at(-1)!.velocity.x).toBeGreaterThan(0); // turned around
  });
});

describe('grazing hits at a wall end', () => {
  const wall: Segment = { a: vec2(0, 0), b: vec2(5, 0) };

  it('swept catches a graze on the round end and bounces along the end normal', () => {
    // comes at end a = (0, 0) at height 0.8 < r = 1: touches the cap when the centre is at x = −0.6
    const { ball: after, hits } = advanceBall(ball(-3, 0.8, 10, 0), [wall], 0.5, {
      method: 'swept',
    });
    expect(hits).toHaveLength(1);
    expect(hits[0]!.normal).toBeVec(-0.6, 0.8);
    expect(length(after.velocity)).toBeCloseTo(10, 12);
    expect(after.velocity.y).toBeGreaterThan(0);
  });

  it('discrete with a long step misses the same graze entirely', () => {
    const { ball: after, hits } = advanceBall(ball(-3, 0.8, 10, 0), [wall], 0.5, {
      method: 'discrete',
    });
    expect(hits).toHaveLength(0);
    expect(after.velocity).toBeVec(10, 0);
  });
});

describe('a ball starting inside a wall', () => {
  const floor: Segment = { a: vec2(-10, 0), b: vec2(10, 0) };

  it('swept: approaching, it bounces at once; leaving, it is let go', () => {
    const into = advanceBall(ball(0, 0.3, 1, -2), [floor], 0.1, { method: 'swept' });
    expect(into.hits[0]!.t).toBe(0);
    expect(into.ball.velocity).toBeVec(1, 2);
    const out = advanceBall(ball(0, 0.3, 1, 2), [floor], 0.1, { method: 'swept' });
    expect(out.hits).toHaveLength(0);
    expect(out.ball.position).toBeVec(0.1, 0.5);
  });

  it('pushout moves it out to just touching; discrete leaves it inside', () => {
    const p = advanceBall(ball(0, 0.3, 0, -1), [floor], 0.1, { method: 'pushout' });
    expect(p.ball.position.y).toBeCloseTo(1, 12);
    const d = advanceBall(ball(0, 0.3, 0, -1), [floor], 0.1, { method: 'discrete' });
    expect(d.ball.position.y).toBeCloseTo(0.2, 12);
  });
});

describe('walls meeting at a shared end point: no ghost bumps', () => {
  // A floor made of two collinear pieces meeting at x = 0.
  const floor: Segment[] = [
    { a: vec2(-20, 0), b: vec2(0, 0) },
    { a: vec2(0, 0), b: vec2(20, 0) },
  ];

  it('swept: a bounce right at the seam has the flat normal', () => {
    const { hits, ball: after } = advanceBall(ball(-1, 2, 1, -1), floor, 2, { method: 'swept' });
    expect(hits).toHaveLength(1);
    expect(hits[0]!.normal).toBeVec(0, 1);
    expect(after.velocity).toBeVec(1, 1);
  });

  it('swept: a ball skimming along the floor crosses the seam without a sideways kick', () => {
    const states = run(ball(-10, 1, 7, -0.001), floor, 1 / 60, 180, 'swept');
    for (const s of states) {
      expect(s.velocity.x).toBeCloseTo(7, 12);
      expect(Math.abs(s.velocity.y)).toBeCloseTo(0.001, 12);
    }
  });

  it('discrete and pushout: a ball landing deep just past the seam bounces straight up', () => {
    // One step lands the centre at (0.05, 0.85): the first piece's closest point is its end
    // (0, 0), whose normal tilts by 3.4°. Before the joint rule applied to plain arrays, that
    // cap decided the contact and the bounce kicked the ball sideways (a ghost bump); now the
    // centre projects onto the second piece, whose face decides (joints.ts), as under swept.
    for (const method of ['discrete', 'pushout', 'swept'] as const) {
      const { ball: after } = advanceBall(ball(0, 1.05, 3, -12), floor, 1 / 60, { method });
      expect(after.velocity, method).toBeVec(3, 12);
    }
  });
});

describe('timesteps and speeds at the extremes (swept against the exact answer)', () => {
  // A ball in the box |x| ≤ 10, |y| ≤ 5 with r = 1: each axis is a triangle wave ("unfolding").
  const box: Segment[] = [
    { a: vec2(-10, -5), b: vec2(10, -5) },
    { a: vec2(10, -5), b: vec2(10, 5) },
    { a: vec2(10, 5), b: vec2(-10, 5) },
    { a: vec2(-10, 5), b: vec2(-10, -5) },
  ];
  const fold = (x0: number, v: number, t: number, half: number) => {
    const span = 2 * half;
    const u = (((x0 + half + v * t) % (2 * span)) + 2 * span) % (2 * span);
    return (u <= span ? u : 2 * span - u) - half;
  };
  const cases = [
    { speed: 1e-6, dt: 1e-9, steps: 1000 },
    { speed: 1, dt: 1e-6, steps: 1000 },
    { speed: 3, dt: 10, steps: 10 },
    { speed: 1e3, dt: 1 / 60, steps: 600 },
    { speed: 1e6, dt: 1 / 60, steps: 20 },
  ];
  for (const { speed, dt, steps } of cases) {
    it(`speed ${speed}, dt ${dt}: matches the exact path`, () => {
      const v = vec2(speed * 0.8, speed * 0.6);
      let b = ball(0.3, -0.2, v.x, v.y);
      for (let i = 0; i < steps; i++) {
        b = advanceBall(b, box, dt, { method: 'swept', maxBounces: 100000 }).ball;
      }
      const T = dt * steps;
      const pathLength = speed * T;
      const tol = 1e-9 * Math.max(1, pathLength);
      expect(Math.abs(b.position.x - fold(0.3, v.x, T, 9))).toBeLessThan(tol);
      expect(Math.abs(b.position.y - fold(-0.2, v.y, T, 4))).toBeLessThan(tol);
      expect(length(b.velocity)).toBeCloseTo(speed, 6);
    });
  }
});
