/**
 * The exact reference against hand-worked cases: a ball between two parallel walls follows a
 * triangle wave, whose closed form is written out below; a ball that meets nothing drifts.
 */
import { describe, expect, it } from 'vitest';
import '../matchers';
import { solveReference, truthReference } from '../../src/lab/reference';
import { measureCase } from '../../src/lab/run';
import { buildScene } from '../../src/lab/scenes';
import type { LabScene } from '../../src/lab/scenes';
import type { Ball, Segment } from '../../src/physics/index';

function scene(walls: Segment[], balls: Ball[], duration: number): LabScene {
  return {
    id: 'bounce-house',
    title: 'test',
    models: '',
    notModelled: '',
    radius: 1,
    walls,
    solids: [],
    table: [
      { x: -100, y: -100 },
      { x: 100, y: -100 },
      { x: 100, y: 100 },
      { x: -100, y: 100 },
    ],
    balls,
    duration,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/**
 * Between walls x = ±L with radius r the centre lives on [−A, A], A = L − r. Unfolding the
 * reflections, the free coordinate u = x0 + v·t + A is folded with period 4A:
 * w = u mod 4A; x = (w ≤ 2A ? w : 4A − w) − A; the velocity's sign flips on the way back.
 */
function triangleWave(x0: number, v: number, t: number, L: number, r: number) {
  const A = L - r;
  const period = 4 * A;
  const u = x0 + v * t + A;
  const w = ((u % period) + period) % period;
  return { x: (w <= 2 * A ? w : period - w) - A, vx: w <= 2 * A ? v : -v };
}

describe('solveReference', () => {
  const L = 5;
  const walls: Segment[] = [
    { a: { x: -L, y: -50 }, b: { x: -L, y: 50 } },
    { a: { x: L, y: 50 }, b: { x: L, y: -50 } },
  ];

  it('puts a ball between two parallel walls where the closed form says, at many times', () => {
    const x0 = 1.25;
    const v = 37.5;
    const ref = solveReference(
      scene(walls, [{ position: { x: x0, y: 2 }, velocity: { x: v, y: 0 }, radius: 1 }], 10),
    );
    // 37.5 × 10 = 375 radii of travel over a 8-radius span: 46 bounces.
    expect(ref.bounces).toBe(Math.floor((x0 + v * 10 + (L - 1)) / (2 * (L - 1))));
    for (const t of [0, 0.01, 0.1, 0.37, 1, 2.5, 7.77, 10]) {
      const [b] = ref.sample(t);
      const want = triangleWave(x0, v, t, L, 1);
      expect(b!.position.x).toBeCloseTo(want.x, 10);
      expect(b!.position.y).toBe(2);
      expect(b!.velocity.x).toBe(want.vx);
    }
    expect(ref.pathLength).toBeCloseTo(375, 9);
    // 37.5 r/s over an 8-radius span: a bounce every 8/37.5 ≈ 0.213 s, so 4 or 5 per second.
    expect([4, 5]).toContain(ref.maxContactsPerStep(1));
    expect(ref.maxContactsPerStep(100)).toBe(ref.bounces);
    expect(ref.energyAt(5)).toBeCloseTo(ref.energy0, 12);
  });

  it('lets a ball that meets nothing drift in a straight line', () => {
    const ref = solveReference(
      scene(walls, [{ position: { x: 0, y: 0 }, velocity: { x: 0, y: 3 }, radius: 1 }], 2),
    );
    expect(ref.bounces).toBe(0);
    expect(ref.sample(1.5)[0]!.position).toBeVec(0, 4.5);
  });

  it('swaps the velocities of two equal balls in a head-on elastic hit, at the right moment', () => {
    // Centres 10 apart closing at 4: they touch (gap 2) after (10 − 2) / 4 = 2 s.
    const ref = solveReference(
      scene(
        [],
        [
          { position: { x: -5, y: 0 }, velocity: { x: 2, y: 0 }, radius: 1 },
          { position: { x: 5, y: 0 }, velocity: { x: -2, y: 0 }, radius: 1 },
        ],
        3,
      ),
    );
    expect(ref.bounces).toBe(1);
    const [a, b] = ref.sample(3);
    expect(a!.position).toBeVec(-1 - 2 * 1, 0); // at x = −1 at t = 2, then back at 2 for 1 s
    expect(b!.position).toBeVec(1 + 2 * 1, 0);
    expect(a!.velocity).toBeVec(-2, 0);
  });
});

describe('truthReference (what the lab measures against)', () => {
  const L = 5;
  const walls: Segment[] = [
    { a: { x: -L, y: -50 }, b: { x: -L, y: 50 } },
    { a: { x: L, y: 50 }, b: { x: L, y: -50 } },
  ];

  it('puts the triangle-wave ball where the closed form says, trusted for the whole run', () => {
    const x0 = 1.25;
    const v = 37.5;
    const s = scene(
      walls,
      [{ position: { x: x0, y: 2 }, velocity: { x: v, y: 0 }, radius: 1 }],
      10,
    );
    const ref = truthReference(s);
    expect(ref.validUntil).toBe(10);
    expect(ref.bounces).toBe(Math.floor((x0 + v * 10 + (L - 1)) / (2 * (L - 1))));
    for (const t of [0, 0.01, 0.37, 2.5, 7.77, 10]) {
      const [b] = ref.sample(t);
      const want = triangleWave(x0, v, t, L, 1);
      expect(Math.abs(b!.position.x - want.x)).toBeLessThan(1e-12);
      expect(b!.velocity.x).toBe(want.vx);
    }
    expect(ref.pathLength).toBeCloseTo(375, 9);
    expect(ref.energyAt(5)).toBe(ref.energy0);
    expect(ref.maxContactsPerStep(100)).toBe(ref.bounces);
    // The fast double reference rides along for the sensitivity measure.
    expect(ref.fast?.bounces).toBe(ref.bounces);
  });

  it('is solved once per scene, speed and duration (cached), and tells speeds apart', () => {
    const a = truthReference(buildScene('paper-wall', 600));
    expect(truthReference(buildScene('paper-wall', 600))).toBe(a);
    expect(truthReference(buildScene('paper-wall', 601))).not.toBe(a);
  });

  it('in a chaotic case it stops vouching at validUntil: positions after it are NaN, which the metrics skip', () => {
    const built = buildScene('pool-break', 3000);
    const ref = truthReference({ ...built, duration: 1 });
    expect(ref.validUntil).toBeGreaterThan(0.05);
    expect(ref.validUntil).toBeLessThan(1);
    expect(Number.isNaN(ref.sample(0.99)[0]!.position.x)).toBe(true);
    expect(Number.isFinite(ref.sample(ref.validUntil! / 2)[3]!.position.x)).toBe(true);
    // The double-precision reference parts from the truth within the trusted span already.
    const fast = ref.fast!;
    let drift = 0;
    for (let k = 0; k <= 100; k++) {
      const t = (ref.validUntil! * k) / 100;
      const a = ref.sample(t);
      const b = fast.sample(t);
      for (let i = 0; i < a.length; i++) {
        drift = Math.max(
          drift,
          Math.hypot(a[i]!.position.x - b[i]!.position.x, a[i]!.position.y - b[i]!.position.y),
        );
      }
    }
    expect(drift).toBeGreaterThan(1e-6);
  });

  it('measures swept against the truth: at low speed swept is within round-off of it', () => {
    const s = buildScene('bounce-house', 30);
    const { metrics } = measureCase('swept', s, truthReference(s), 1 / 60);
    expect(metrics.positionError).toBeLessThan(1e-12);
    expect(metrics.positionError).toBeGreaterThan(0); // doubles are not 40 digits
  });
});
