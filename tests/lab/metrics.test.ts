/**
 * The lab's metrics judged on cases whose answer is known by hand: a ball fired through one
 * zero-thickness wall tunnels exactly once; a ball that leaves a closed box escapes once; a ball
 * whose velocity is flipped every other step while it overlaps a wall (the worksheet's "bounce
 * without an approach check" bug) sticks; a clean swept run has none of these.
 */
import { describe, expect, it } from 'vitest';
import type { Ball, Segment } from '../../src/physics/index';
import {
  chordCrossesWall,
  classifyFailure,
  insideConvex,
  MetricsRecorder,
} from '../../src/lab/metrics';
import { methodSpec, type MethodName } from '../../src/lab/methods';
import { solveReference } from '../../src/lab/reference';
import { buildScene, type LabScene } from '../../src/lab/scenes';

const BIG = [
  { x: -1000, y: -1000 },
  { x: 1000, y: -1000 },
  { x: 1000, y: 1000 },
  { x: -1000, y: 1000 },
];

function scene(walls: Segment[], ball: Ball, table = BIG, duration = 1): LabScene {
  return {
    id: 'paper-wall',
    title: 'test',
    models: '',
    notModelled: '',
    radius: ball.radius,
    walls,
    solids: walls.map((wall) => ({ kind: 'wall' as const, wall, thickness: 0 })),
    table,
    balls: [ball],
    duration,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/** Runs `method` on the scene for duration/dt steps and returns the metrics. */
function run(s: LabScene, method: MethodName, dt: number) {
  const ref = solveReference(s);
  const rec = new MetricsRecorder(s, ref, dt);
  const sim = methodSpec(method).create(s, { recordPaths: true });
  rec.observe(sim.balls());
  const steps = Math.round(s.duration / dt);
  for (let k = 0; k < steps; k++) {
    sim.step(dt);
    rec.observe(sim.balls(), sim.paths());
  }
  sim.dispose();
  return rec.result();
}

const paper: Segment = { a: { x: 0, y: -10 }, b: { x: 0, y: 10 } };

describe('tunnels', () => {
  it('counts a discrete ball passing through one paper wall exactly once', () => {
    // 25 radii per step: from x = −10 the centre lands at x = 15 after one step, past the wall.
    const s = scene([paper], { position: { x: -10, y: 0 }, velocity: { x: 25, y: 0 }, radius: 1 });
    const m = run(s, 'discrete', 1);
    expect(m.tunnels).toBe(1);
    expect(m.escapes).toBe(0);
    expect(classifyFailure(m)).toBe('tunnel');
    expect(m.firstFailure?.step).toBe(0);
  });

  it('counts no tunnel for the same shot with swept, which bounces back', () => {
    const s = scene([paper], { position: { x: -10, y: 0 }, velocity: { x: 25, y: 0 }, radius: 1 });
    const m = run(s, 'swept', 1);
    expect(m.tunnels).toBe(0);
    expect(m.positionError).toBeLessThan(1e-12);
  });

  it('counts no tunnel for a ball passing beside the end of a wall', () => {
    const s = scene([paper], { position: { x: -10, y: 12 }, velocity: { x: 25, y: 0 }, radius: 1 });
    expect(run(s, 'discrete', 1).tunnels).toBe(0);
  });

  it('chordCrossesWall needs the crossing within the segment and a strict change of side', () => {
    expect(chordCrossesWall({ x: -1, y: 0 }, { x: 1, y: 0 }, paper)).toBe(true);
    expect(chordCrossesWall({ x: -1, y: 11 }, { x: 1, y: 11 }, paper)).toBe(false);
    expect(chordCrossesWall({ x: -1, y: 0 }, { x: 0, y: 0 }, paper)).toBe(false); // touches only
  });
});

describe('escapes', () => {
  it('counts a ball that tunnels out of a closed box once, however long it then flies', () => {
    const box = [
      { x: -5, y: -5 },
      { x: 5, y: -5 },
      { x: 5, y: 5 },
      { x: -5, y: 5 },
    ];
    const walls = box.map((a, i) => ({ a, b: box[(i + 1) % 4]! }));
    const s = scene(
      walls,
      { position: { x: 0, y: 0 }, velocity: { x: 40, y: 1 }, radius: 1 },
      box,
      5,
    );
    const m = run(s, 'discrete', 0.25); // 10 radii per step through a 10-radius box
    expect(m.escapes).toBe(1);
    expect(m.tunnels).toBe(1);
    expect(insideConvex({ x: 0, y: 0 }, box)).toBe(true);
    expect(insideConvex({ x: 6, y: 0 }, box)).toBe(false);
  });
});

describe('sticking', () => {
  const wall: Segment = { a: { x: 0, y: -10 }, b: { x: 0, y: 10 } };

  it('detects a ball held in a wall by bounces without an approach check', () => {
    const s = scene([wall], { position: { x: -0.9, y: 0 }, velocity: { x: 1, y: 0 }, radius: 1 });
    const rec = new MetricsRecorder(s, solveReference(s), 0.05);
    // The buggy update: move, then flip the velocity whenever overlapping, approaching or not.
    // The ball jitters in place (x = −0.9, −0.85, −0.9, …) and meets the same wall every other step.
    let ball: Ball = s.balls[0]!;
    rec.observe([ball]);
    for (let k = 0; k < 10; k++) {
      const p = { x: ball.position.x + ball.velocity.x * 0.05, y: 0 };
      ball = { position: p, velocity: { x: -ball.velocity.x, y: 0 }, radius: 1 };
      rec.observe([ball]);
    }
    const m = rec.result();
    expect(m.sticks).toBeGreaterThanOrEqual(4);
    expect(classifyFailure(m)).toBe('sticking');
  });

  it('finds no sticking in a long swept rally in the acute wedge', () => {
    const m = run(buildScene('wedge-5', 600), 'swept', 1 / 60);
    expect(m.contacts).toBeGreaterThan(50); // steps with a contact (a step may hold several)
    expect(m.sticks).toBe(0);
    expect(m.tunnels + m.escapes).toBe(0);
  });
});

describe('energy and angle', () => {
  it('a ball that gains speed at a bounce shows energy drift and an angle error of 0 for a straight reversal', () => {
    const s = scene([paper], { position: { x: -3, y: 0 }, velocity: { x: 1, y: 0 }, radius: 1 });
    const rec = new MetricsRecorder(s, solveReference(s), 1);
    rec.observe(s.balls);
    rec.observe([{ position: { x: -2, y: 0 }, velocity: { x: 1, y: 0 }, radius: 1 }]);
    // Reaches the wall (x = −1) during this step and comes back twice as fast.
    rec.observe([{ position: { x: -1.5, y: 0 }, velocity: { x: -2, y: 0 }, radius: 1 }]);
    const m = rec.result();
    expect(m.energyDrift).toBeCloseTo(3, 12); // (½·4 − ½) / ½
    expect(m.angleError).toBeCloseTo(0, 9);
    expect(classifyFailure(m)).toBe('energy');
  });
});

describe('regressions', () => {
  it('does not call a swept step with two bounces and then the first wall again a stick', () => {
    // Found by the full bench: bounce house at 3000 r/s, dt 1/120. Step 111 bounced off two
    // walls, and its final velocity pointed back toward the first one, so the step was not
    // recorded as a contact at all; the ball's next hit, on the wall it had met at step 110,
    // then looked like a repeat contact with no other contact between: a false stick.
    const m = run(buildScene('bounce-house', 3000), 'swept', 1 / 120);
    expect(m.sticks).toBe(0);
    expect(m.contacts).toBeGreaterThan(200);
  });
});

describe('regressions: ball contacts', () => {
  it('sees an oblique ball–ball hit between two cushion hits, so the break has no false stick', () => {
    // Found by the full bench: pool break at 3000 r/s, dt 1/240. Ball 1 hit a cushion (step
    // 304), was clipped by ball 6 (step 305) and hit the same cushion again (step 306). The
    // ball–ball contact was judged along the start-of-step line of centres, which an oblique hit
    // turns, so it was missed and the second cushion hit looked like a repeat: a false stick.
    const m = run({ ...buildScene('pool-break', 3000), duration: 1.3 }, 'swept', 1 / 240);
    expect(m.sticks).toBe(0);
  });

  it('does not count two balls passing close by without touching as a contact', () => {
    const s: LabScene = {
      ...scene([], { position: { x: -5, y: 0 }, velocity: { x: 10, y: 0 }, radius: 1 }),
      balls: [
        { position: { x: -5, y: 0 }, velocity: { x: 10, y: 0 }, radius: 1 },
        { position: { x: 5, y: 2.5 }, velocity: { x: -10, y: 0 }, radius: 1 },
      ],
    };
    const m = run(s, 'swept', 0.25);
    expect(m.bounces).toBe(0);
    expect(m.contacts).toBe(0);
  });
});
