import { describe, expect, it } from 'vitest';
import { type Method, advanceBalls } from '../../../src/physics';
import '../../matchers';
import {
  type PoolBall,
  type PoolContact,
  type TableState,
  applyPoolAction,
  isSettled,
  kineticEnergy,
  maxOverlap,
  placementProblem,
  rackBreak,
  stepTable,
  POOL_PHYSICS,
  buildTable,
  insideArea,
  aimPreview,
} from '../../../src/sim/pool';

const R = 0.028575;

/** A table with just the given balls (the rest pocketed out of the way). */
function tableWith(balls: Array<Pick<PoolBall, 'id' | 'position' | 'velocity'>>): TableState {
  const base = rackBreak();
  const list: PoolBall[] = base.balls.map((b) => {
    const given = balls.find((g) => g.id === b.id);
    return given
      ? { ...b, position: given.position, velocity: given.velocity, pocketed: false }
      : { ...b, pocketed: true, position: { x: 0, y: -5 }, velocity: { x: 0, y: 0 } };
  });
  return { ...base, balls: list, phase: 'rolling' };
}

function ball(s: TableState, id: number): PoolBall {
  const b = s.balls.find((x) => x.id === id);
  if (!b) throw new Error(`no ball ${id}`);
  return b;
}

function momentum(s: TableState) {
  let x = 0;
  let y = 0;
  for (const b of s.balls) {
    if (b.pocketed) continue;
    x += b.velocity.x;
    y += b.velocity.y;
  }
  return { x, y };
}

describe('table geometry', () => {
  const t = buildTable();
  it('is 2:1 with six pockets and 18 cushions, 12 of them angled jaws', () => {
    expect(t.dimensions.length / t.dimensions.width).toBe(2);
    expect(t.pockets).toHaveLength(6);
    expect(t.cushions).toHaveLength(18);
    const angled = t.cushions.filter((c) => c.a.x !== c.b.x && c.a.y !== c.b.y);
    expect(angled).toHaveLength(12);
  });
  it('the playing area contains the spots and not the corners', () => {
    expect(insideArea(t, t.headSpot)).toBe(true);
    expect(insideArea(t, t.footSpot)).toBe(true);
    expect(insideArea(t, { x: 1.269, y: 0.634 })).toBe(false);
    expect(insideArea(t, { x: 0, y: 0.7 })).toBe(false);
  });
});

describe('ball–ball impulses (equal masses, one isolated pair, no cushions near)', () => {
  // The physics constants are what the model declares; the loss formula uses them.
  const e = POOL_PHYSICS.ballRestitution;

  it('head-on at 2 m/s: momentum kept; energy loses exactly (1 − e²)·u²/4 per unit mass', () => {
    const s0 = tableWith([
      { id: 0, position: { x: -0.05, y: 0 }, velocity: { x: 2, y: 0 } },
      { id: 1, position: { x: 0.05, y: 0 }, velocity: { x: 0, y: 0 } },
    ]);
    const ke0 = kineticEnergy(s0);
    const dt = 0.03; // they meet after (0.1 − 2r) / 2 ≈ 0.021 s
    const r = stepTable(s0, dt, { method: 'swept' });
    const contacts = r.events.filter((x): x is PoolContact => x.type === 'contact');
    expect(contacts).toHaveLength(1);
    expect(contacts[0]?.restitution).toBeCloseTo(e, 12);
    // Rolling deceleration acts at the end of the step: compare just before it by undoing it.
    const m = momentum(r.state);
    const a = POOL_PHYSICS.rollingDeceleration * dt;
    // Both balls move along +x after a head-on hit; each lost a·dt of speed to rolling.
    expect(m.x + 2 * a).toBeCloseTo(2, 12);
    expect(m.y).toBeCloseTo(0, 12);
    const v0 = ball(r.state, 0).velocity.x + a;
    const v1 = ball(r.state, 1).velocity.x + a;
    expect(v0).toBeCloseTo((2 * (1 - e)) / 2, 12);
    expect(v1).toBeCloseTo((2 * (1 + e)) / 2, 12);
    const keAfter = 0.5 * (v0 * v0 + v1 * v1);
    expect(ke0 - keAfter).toBeCloseTo(((1 - e * e) * 4) / 4, 12);
  });

  it('with e = 1 an oblique hit swaps the normal components (advanceBalls, the table\u2019s step)', () => {
    // Regression for issue 9: this test used to check its own arithmetic. Now it runs the
    // product: two balls touching along n = (1, 1)/√2 and approaching, through advanceBalls
    // (the step stepTable runs) with e = 1. Closed form for equal masses: the normal
    // components of the velocities swap, the tangential ones stay.
    const n = { x: Math.SQRT1_2, y: Math.SQRT1_2 };
    const vA = { x: -1.5, y: -0.4 };
    const vB = { x: 0.2, y: -0.1 };
    const d = 2 * R * (1 + 1e-12); // a hair apart, so the contact is a true time of impact
    const r = advanceBalls(
      [
        { position: { x: n.x * d, y: n.y * d }, velocity: vA, radius: R },
        { position: { x: 0, y: 0 }, velocity: vB, radius: R },
      ],
      [],
      1e-3,
      { method: 'swept', ballRestitution: 1 },
    );
    const u = (vA.x - vB.x) * n.x + (vA.y - vB.y) * n.y;
    expect(r.hits).toHaveLength(1);
    expect(r.balls[0]!.velocity).toBeVec(vA.x - u * n.x, vA.y - u * n.y, 1e-9);
    expect(r.balls[1]!.velocity).toBeVec(vB.x + u * n.x, vB.y + u * n.y, 1e-9);
    const ke = (v: { x: number; y: number }) => v.x * v.x + v.y * v.y;
    const after = ke(r.balls[0]!.velocity) + ke(r.balls[1]!.velocity);
    expect(after).toBeCloseTo(ke(vA) + ke(vB), 12);
  });

  it('an oblique hit on the table conserves momentum in both axes and never adds energy', () => {
    const s0 = tableWith([
      { id: 0, position: { x: -0.4, y: 0.02 }, velocity: { x: 3, y: 0.1 } },
      { id: 5, position: { x: 0.1, y: 0 }, velocity: { x: -0.5, y: 0 } },
    ]);
    const dt = 0.2;
    const r = stepTable(s0, dt, { method: 'swept' });
    const contacts = r.events.filter((x): x is PoolContact => x.type === 'contact');
    expect(contacts.map((c) => c.kind)).toEqual(['ball']);
    expect(contacts[0]?.addsEnergy).toBe(false);
    // Undo the rolling deceleration (each speed dropped by a·dt along its own direction).
    const a = POOL_PHYSICS.rollingDeceleration * dt;
    let mx = 0;
    let my = 0;
    for (const id of [0, 5]) {
      const v = ball(r.state, id).velocity;
      const s = Math.hypot(v.x, v.y);
      mx += (v.x * (s + a)) / s;
      my += (v.y * (s + a)) / s;
    }
    expect(mx).toBeCloseTo(2.5, 12);
    expect(my).toBeCloseTo(0.1, 12);
    expect(kineticEnergy(r.state)).toBeLessThan(kineticEnergy(s0));
  });
});

describe('cushions', () => {
  it('a ball into the long cushion bounces with restitution 0.8 and stays on the table', () => {
    const s0 = tableWith([{ id: 0, position: { x: 0.5, y: 0 }, velocity: { x: 0, y: 3 } }]);
    const r = stepTable(s0, 0.5, { method: 'swept' });
    const c = r.events.find((x): x is PoolContact => x.type === 'contact');
    expect(c?.kind).toBe('cushion');
    expect(c?.restitution).toBeCloseTo(POOL_PHYSICS.cushionRestitution, 12);
    expect(c?.point.y).toBeCloseTo(0.635, 12);
    expect(ball(r.state, 0).velocity.y).toBeLessThan(0);
    expect(r.state.escapes).toBe(0);
  });
});

describe('the step keeps what did not change', () => {
  it('a ball that meets nothing ends at its sweep\u2019s end, one object for both', () => {
    // The solver moves a free ball by the same product p + v·dt as its sweep's end, so the
    // step hands the new position to both instead of making the vector twice.
    const s0 = tableWith([{ id: 0, position: { x: 0.5, y: 0 }, velocity: { x: 0.4, y: 0.3 } }]);
    const s1 = stepTable(s0, s0.dt, { method: 'swept' }).state;
    const b = ball(s1, 0);
    expect(s1.lastSweeps).toHaveLength(1);
    expect(s1.lastSweeps[0]!.to).toBe(b.position);
    expect(b.position).toEqual({ x: 0.5 + 0.4 * s0.dt, y: 0.3 * s0.dt });
  });

  it('a ball that hits a cushion keeps its straight sweep, apart from where it ended', () => {
    const s0 = tableWith([{ id: 0, position: { x: 0.5, y: 0.6 }, velocity: { x: 0, y: 3 } }]);
    const s1 = stepTable(s0, 0.05, { method: 'swept' }).state;
    const sweep = s1.lastSweeps[0]!;
    expect(sweep.to).toEqual({ x: 0.5, y: 0.6 + 3 * 0.05 });
    expect(sweep.to).not.toBe(ball(s1, 0).position);
    expect(ball(s1, 0).position.y).toBeLessThan(0.635);
  });

  it('a ball at rest is the same object after the step; a moving one is new', () => {
    const s0 = tableWith([
      { id: 0, position: { x: 0.5, y: 0 }, velocity: { x: 0.4, y: 0 } },
      { id: 1, position: { x: -0.5, y: 0 }, velocity: { x: 0, y: 0 } },
    ]);
    const s1 = stepTable(s0).state;
    expect(ball(s1, 1)).toBe(ball(s0, 1));
    expect(ball(s1, 0)).not.toBe(ball(s0, 0));
    expect(ball(s1, 0).velocity.x).toBeCloseTo(0.4 - POOL_PHYSICS.rollingDeceleration * s0.dt, 12);
  });

  it('new rules on the same table take effect on the next step', () => {
    // The step keeps its options while the table's settings stay the same: a change of
    // restitution alone must reach the solver.
    const s0 = tableWith([{ id: 0, position: { x: 0.5, y: 0.6 }, velocity: { x: 0, y: 3 } }]);
    const bounce = (cushionRestitution: number) => {
      const rules = { ...s0.rules!, rolling: false, cushionRestitution };
      return ball(stepTable({ ...s0, rules }, 0.05).state, 0).velocity.y;
    };
    expect(bounce(0.8)).toBeCloseTo(-2.4, 12);
    expect(bounce(0.5)).toBeCloseTo(-1.5, 12);
    expect(bounce(0.8)).toBeCloseTo(-2.4, 12);
  });
});

describe('pocketing', () => {
  it('a ball rolled into the top-right corner drops into that pocket and is counted', () => {
    const s0 = tableWith([
      { id: 3, position: { x: 0.9, y: 0.3 }, velocity: { x: 1.5, y: 1.5 * (0.335 / 0.37) } },
      { id: 0, position: { x: -1, y: 0 }, velocity: { x: 0, y: 0 } },
    ]);
    let s = s0;
    const pockets = [];
    for (let i = 0; i < 120 && !ball(s, 3).pocketed; i++) {
      const r = stepTable(s);
      s = r.state;
      pockets.push(...r.events.filter((e) => e.type === 'pocket'));
    }
    expect(ball(s, 3).pocketed).toBe(true);
    expect(ball(s, 3).pocket).toBe(2);
    expect(pockets).toEqual([expect.objectContaining({ type: 'pocket', id: 3, pocket: 2 })]);
    expect(s.potted).toBe(1);
    expect(s.escapes).toBe(0);
  });

  it('a ball straight into the side pocket drops there', () => {
    let s = tableWith([{ id: 7, position: { x: 0, y: 0 }, velocity: { x: 0, y: -2 } }]);
    for (let i = 0; i < 120 && !ball(s, 7).pocketed; i++) s = stepTable(s).state;
    expect(ball(s, 7).pocket).toBe(0);
  });

  it('a scratch gives ball in hand once the table settles, with the cue ball back on it', () => {
    let s = tableWith([{ id: 0, position: { x: 0.9, y: 0.3 }, velocity: { x: 1.5, y: 1.357 } }]);
    let settled = null;
    for (let i = 0; i < 2000 && !settled; i++) {
      const r = stepTable(s);
      s = r.state;
      settled = r.events.find((e) => e.type === 'settled') ?? null;
    }
    expect(settled).toEqual({ type: 'settled', scratch: true, pottedThisShot: 0 });
    expect(s.phase).toBe('ballInHand');
    expect(ball(s, 0).pocketed).toBe(false);
    expect(placementProblem(s, 0, ball(s, 0).position)).toBeNull();
  });
});

describe('ball in hand: placing is refused where it overlaps', () => {
  const s = rackBreak();
  const apex = ball(s, 1).position;
  it.each([
    ['on another ball', { x: apex.x - R, y: apex.y }, /overlap ball 1/],
    ['into a cushion', { x: 0.5, y: 0.635 - R / 2 }, /cushion/],
    ['off the table', { x: 5, y: 0 }, /off the table/],
    ['at NaN', { x: NaN, y: 0 }, /not a number/],
  ])('%s', (_name, to, why) => {
    const r = applyPoolAction(s, { type: 'placeBall', id: 0, to });
    expect(r.state).toBe(s);
    expect(r.events[0]?.type).toBe('refused');
    expect(r.events[0]?.type === 'refused' && r.events[0].reason).toMatch(why);
  });
  it('touching is allowed, and placing stops the ball', () => {
    const to = { x: apex.x - 2 * R, y: apex.y };
    const r = applyPoolAction(s, { type: 'placeBall', id: 0, to });
    expect(r.events).toEqual([]);
    expect(ball(r.state, 0).position).toEqual(to);
  });
});

describe('shots and re-rack', () => {
  it('counts shots, refuses a shot while balls roll, re-racks fresh', () => {
    const s0 = rackBreak();
    expect(s0.phase).toBe('aiming');
    const shot = applyPoolAction(s0, { type: 'shoot', velocity: { x: 8, y: 0 } });
    expect(shot.state.shots).toBe(1);
    expect(shot.state.phase).toBe('rolling');
    const again = applyPoolAction(shot.state, { type: 'shoot', velocity: { x: 8, y: 0 } });
    expect(again.events[0]).toEqual({ type: 'refused', reason: 'wait until the balls stop' });
    const fresh = applyPoolAction(shot.state, { type: 'rerack' }).state;
    expect(fresh.shots).toBe(0);
    expect(fresh.racks).toBe(2);
    expect(fresh.balls.every((b) => !b.pocketed)).toBe(true);
  });
  it('rackBreak rejects bad options by name', () => {
    expect(() => rackBreak({ speed: -1 })).toThrow(/speed/);
    expect(() => rackBreak({ speed: NaN })).toThrow(/speed/);
    expect(() => rackBreak({ dt: 0 })).toThrow(/dt/);
    expect(() => rackBreak({ method: 'magic' as Method })).toThrow(/method/);
    expect(() => rackBreak({ substeps: 0 })).toThrow(/substeps/);
    expect(() => rackBreak({ offset: 2 })).toThrow(/offset/);
    expect(() => stepTable(rackBreak(), -0.01)).toThrow(/dt/);
  });
  it('the rack starts with no overlaps and with every ball on the table', () => {
    const s = rackBreak({ seed: 42 });
    expect(maxOverlap(s)).toBeLessThan(0);
    expect(s.balls).toHaveLength(16);
    expect(new Set(s.balls.map((b) => b.id)).size).toBe(16);
  });
});

describe('hard breaks under swept: no ball ever leaves the table', () => {
  // Many seeds, angles, offsets and speeds up to 3× the hardest human break.
  const cases: Array<[number, number, number, number]> = [];
  let k = 0;
  for (const speed of [4, 12, 36]) {
    for (const angle of [0, 0.7, -1.9, 4]) {
      for (const offset of [0, 0.11]) cases.push([++k, speed, angle, offset]);
    }
  }
  it.each(cases)('seed %i: %f m/s at %f° offset %f m', (seed, speed, angle, offset) => {
    let s = rackBreak({ seed, speed, angle, offset, method: 'swept' });
    const live = () => s.balls.filter((b) => !b.pocketed);
    let worstOverlap = -Infinity;
    let pocketEvents = 0;
    for (let i = 0; i < 6000 && !isSettled(s); i++) {
      const r = stepTable(s);
      s = r.state;
      pocketEvents += r.events.filter((e) => e.type === 'pocket' && e.id !== 0).length;
      expect(r.events.some((e) => e.type === 'escape')).toBe(false);
      worstOverlap = Math.max(worstOverlap, maxOverlap(s));
      for (const b of live()) {
        expect(insideArea(s.table, b.position)).toBe(true);
        expect(Number.isFinite(b.velocity.x) && Number.isFinite(b.velocity.y)).toBe(true);
      }
    }
    expect(isSettled(s)).toBe(true);
    expect(s.escapes).toBe(0);
    expect(worstOverlap).toBeLessThan(1e-9);
    // Every ball off the table went through a pocket mouth (a scratched cue ball comes back).
    expect(s.balls.filter((b) => b.pocketed && b.pocket === null)).toEqual([]);
    expect(pocketEvents).toBe(s.balls.filter((b) => b.pocketed && b.id !== 0).length);
    expect(s.potted).toBe(pocketEvents);
  });

  it('discrete, by contrast, loses balls through the cushions on a 36 m/s break', () => {
    let s = rackBreak({ seed: 3, speed: 36, method: 'discrete' });
    for (let i = 0; i < 6000 && !isSettled(s); i++) s = stepTable(s).state;
    expect(s.escapes).toBeGreaterThan(0);
  });
});

describe('purity', () => {
  it('stepTable does not modify its input', () => {
    const s = rackBreak({ speed: 10 });
    const copy = JSON.stringify(s);
    for (const method of ['swept', 'discrete', 'pushout', 'substep'] as const) {
      stepTable(s, s.dt, { method, substeps: 4 });
    }
    expect(JSON.stringify(s)).toBe(copy);
  });
  it('is deterministic: the same rack and break give the same table', () => {
    const run = () => {
      let s = rackBreak({ seed: 9, speed: 11, angle: 0.3 });
      for (let i = 0; i < 400; i++) s = stepTable(s).state;
      return JSON.stringify(s.balls);
    };
    expect(run()).toBe(run());
  });
});

describe('ghost-ball aim', () => {
  it('straight at the apex: the ghost touches ball 1 and the object ball goes straight on', () => {
    const s = rackBreak();
    const cue = ball(s, 0).position;
    const apex = ball(s, 1).position;
    const aim = aimPreview(s, { x: apex.x - cue.x, y: apex.y - cue.y });
    expect(aim?.ballId).toBe(1);
    expect(aim && Math.hypot(aim.ghost.x - apex.x, aim.ghost.y - apex.y)).toBeCloseTo(2 * R, 9);
    // A full hit: the object ball leaves along the line of centres, the aim itself.
    const len = Math.hypot(apex.x - cue.x, apex.y - cue.y);
    expect(aim?.objectDirection).toBeVec((apex.x - cue.x) / len, (apex.y - cue.y) / len, 1e-9);
    // Regression: a full hit has no tangent part; normalising the rounding noise used to give
    // the cue ball a random direction on screen. It stops instead.
    expect(aim?.cueDirection).toBeNull();
  });
  it('toward an empty cushion: the ghost stops one radius from it and reflects', () => {
    const s = rackBreak();
    const aim = aimPreview(s, { x: 0, y: 1 });
    expect(aim?.ballId).toBeNull();
    expect(aim?.ghost.y).toBeCloseTo(0.635 - R, 9);
    expect(aim?.cueDirection).toBeVec(0, -1, 1e-9);
  });
});

describe('every method runs the break (for the lab and the live method switch)', () => {
  it.each(['discrete', 'pushout', 'substep', 'swept'] as const)(
    '%s: a 10 m/s break settles with finite numbers, and balls are counted, never lost silently',
    (method) => {
      let s = rackBreak({ seed: 5, speed: 10, method, substeps: 8 });
      let steps = 0;
      while (!isSettled(s) && steps < 8000) {
        s = stepTable(s).state;
        steps++;
      }
      expect(isSettled(s)).toBe(true);
      for (const b of s.balls) {
        expect(Number.isFinite(b.position.x) && Number.isFinite(b.position.y)).toBe(true);
      }
      // Every ball is on the table, in a pocket, or counted as an escape.
      const off = s.balls.filter((b) => b.pocketed);
      expect(off.filter((b) => b.escaped).length).toBe(s.escapes);
      expect(off.every((b) => b.escaped || b.pocket !== null)).toBe(true);
    },
  );

  it('switching method mid-break takes effect on the next step', () => {
    // Regression for issue 9: this used to check only that nothing throws. Step the break to the
    // step where the cue ball first meets the rack, switch to substep-16 there, and compare with
    // both methods run explicitly from the same state: the switched step is substep's, not swept's.
    let s = rackBreak({ seed: 2, speed: 10 });
    for (let i = 0; i < 200; i++) {
      const peek = stepTable(s);
      if (peek.events.some((e) => e.type === 'contact')) break;
      s = peek.state;
    }
    const switched = applyPoolAction(s, { type: 'setMethod', method: 'substep', substeps: 16 });
    expect(switched.state.method).toBe('substep');
    expect(switched.state.substeps).toBe(16);
    const next = stepTable(switched.state).state.balls;
    const asSubstep = stepTable(s, s.dt, { method: 'substep', substeps: 16 }).state.balls;
    const asSwept = stepTable(s, s.dt, { method: 'swept' }).state.balls;
    expect(next).toEqual(asSubstep);
    expect(next).not.toEqual(asSwept);
  });
});
