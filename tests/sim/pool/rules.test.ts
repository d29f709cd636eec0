/**
 * The table's rules (src/sim/pool/rules.ts): the default is today's table bit for bit; the lab's
 * rules (no rolling, mouths closed, e = 1) make a closed frictionless table whose motion is
 * derived here by hand.
 */
import { describe, expect, it } from 'vitest';
import { hashState, poolDeterminism } from '../../../src/sim/determinism';
import {
  type PoolBall,
  type PoolContact,
  type TableState,
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  POOL_PHYSICS,
  applyPoolAction,
  checkRules,
  kineticEnergy,
  maxOverlap,
  placementProblem,
  rackBreak,
  stepTable,
  tableWalls,
} from '../../../src/sim/pool';

const R = 0.028575;
const HY = 1.27 / 2;

/** A table with just the given balls (the rest pocketed out of the way), under `rules`. */
function tableWith(
  balls: Array<Pick<PoolBall, 'id' | 'position' | 'velocity'>>,
  rules = LAB_TABLE_RULES,
): TableState {
  const base = rackBreak({ rules });
  const list: PoolBall[] = base.balls.map((b) => {
    const given = balls.find((g) => g.id === b.id);
    return given
      ? { ...b, position: given.position, velocity: given.velocity, pocketed: false }
      : { ...b, pocketed: true, position: { x: 0, y: -5 }, velocity: { x: 0, y: 0 } };
  });
  return { ...base, balls: list, phase: 'rolling' };
}

function run(s: TableState, steps: number): { state: TableState; contacts: PoolContact[] } {
  const contacts: PoolContact[] = [];
  for (let i = 0; i < steps; i++) {
    const r = stepTable(s);
    s = r.state;
    for (const e of r.events) if (e.type === 'contact') contacts.push(e);
    expect(r.events.filter((e) => e.type === 'pocket')).toEqual([]);
  }
  return { state: s, contacts };
}

describe('default rules: today’s table exactly', () => {
  it('rackBreak keeps the default rules in the state', () => {
    expect(rackBreak().rules).toEqual({
      rolling: true,
      pockets: true,
      ballRestitution: POOL_PHYSICS.ballRestitution,
      cushionRestitution: POOL_PHYSICS.cushionRestitution,
    });
  });

  it('the pool determinism hash is the one computed before rules existed', () => {
    // 77c0659c: poolDeterminism(3, 2) on the commit before TableRules (8bac010), run in node.
    expect(poolDeterminism(3, 2)).toBe('77c0659c');
  });

  it('the breaks that hash replays are right: nothing escapes, overlaps or gains energy', () => {
    // poolDeterminism(3, 2)'s two shots, step by step: every ball on the cloth or pocketed,
    // finite, never sunk into a ball or a cushion, and the table's energy never up (cloth
    // friction and e < 1 only take it away; a potted ball takes its share with it).
    for (const k of [0, 1]) {
      let state = rackBreak({ seed: 3 + k });
      const rad = ((((3 * 7 + k * 13) % 11) - 5) * Math.PI) / 180;
      const speed = 6 + ((3 + k) % 5);
      const cue = state.balls.find((b) => b.id === 0)!.position;
      const apex = state.balls.find((b) => b.id === 1)!.position;
      const len = Math.hypot(apex.x - cue.x, apex.y - cue.y);
      const [dx, dy] = [(apex.x - cue.x) / len, (apex.y - cue.y) / len];
      const aim = {
        x: dx * Math.cos(rad) - dy * Math.sin(rad),
        y: dx * Math.sin(rad) + dy * Math.cos(rad),
      };
      state = applyPoolAction(state, {
        type: 'shoot',
        velocity: { x: aim.x * speed, y: aim.y * speed },
      }).state;
      const e0 = kineticEnergy(state);
      expect(e0).toBeCloseTo(0.5 * speed * speed, 9);
      let last = e0;
      let contacts = 0;
      let rises = 0; // steps whose energy went up
      let deepest = -Infinity;
      const bad: string[] = [];
      for (let i = 0; i < 3000 && last > 0; i++) {
        const r = stepTable(state);
        state = r.state;
        contacts += r.events.filter((e) => e.type === 'contact').length;
        const e = kineticEnergy(state);
        if (e > last * (1 + 1e-12)) rises++;
        last = e;
        deepest = Math.max(deepest, maxOverlap(state));
        for (const b of state.balls) {
          const finite = Number.isFinite(b.position.x + b.position.y + b.velocity.x + b.velocity.y);
          if (!finite || (!b.pocketed && Math.abs(b.position.y) >= HY))
            bad.push(`step ${i}: ball ${b.id} at ${JSON.stringify(b.position)}`);
        }
      }
      expect(rises).toBe(0);
      expect(deepest).toBeLessThan(1e-6);
      expect(bad).toEqual([]);
      expect(state.escapes).toBe(0);
      expect(contacts).toBeGreaterThan(15); // the rack was really broken
      expect(last).toBeLessThan(e0 / 10);
    }
  });

  it('rules given explicitly as the default give the same bits as no rules', () => {
    let a = rackBreak({ speed: 9, seed: 5 });
    let b = rackBreak({ speed: 9, seed: 5, rules: { ...DEFAULT_TABLE_RULES } });
    for (let i = 0; i < 600; i++) {
      a = stepTable(a).state;
      b = stepTable(b).state;
    }
    expect(hashState(b.balls)).toBe(hashState(a.balls));
    expect(a.potted + a.escapes).toBe(b.potted + b.escapes);
  });

  it('a state without rules (made before they existed) steps as the default', () => {
    const withRules = rackBreak({ speed: 7 });
    const { rules: _r, ...old } = withRules;
    void _r;
    const a = stepTable(withRules).state;
    const b = stepTable(old as unknown as TableState).state;
    expect(hashState(b.balls)).toBe(hashState(a.balls));
  });
});

describe('lab rules: closed, frictionless, e = 1', () => {
  it('walls are the 18 cushions then the 6 mouths, in pocket order', () => {
    const s = rackBreak({ rules: LAB_TABLE_RULES });
    const walls = tableWalls(s.table, s.rules);
    expect(walls.length).toBe(24);
    expect(walls.slice(0, 18)).toEqual(s.table.cushions);
    expect(walls.slice(18)).toEqual(s.table.pockets.map((p) => p.mouth));
    expect(tableWalls(s.table, DEFAULT_TABLE_RULES)).toBe(s.table.cushions);
  });

  it('a ball at 2 m/s straight at the side pocket bounces off its closed mouth and keeps its speed', () => {
    // From y = 0 down at 2 m/s: it touches the bottom mouth (y = −HY) with its centre at
    // −HY + R after (HY − R)/2 s, leaves with vy = +2 (n = (0, 1) exactly), crosses the table's
    // 2(HY − R) to touch the top mouth and comes back down. Unfolded: the centre has travelled
    // 2 m after 1 s, (HY − R) down, 2(HY − R) up, and the rest down again.
    const { state, contacts } = run(
      tableWith([{ id: 7, position: { x: 0, y: 0 }, velocity: { x: 0, y: -2 } }]),
      120,
    );
    const b = state.balls.find((x) => x.id === 7)!;
    const rest = 2 - 3 * (HY - R);
    expect(b.pocketed).toBe(false);
    expect(b.velocity).toEqual({ x: 0, y: -2 });
    expect(b.position.x).toBe(0);
    expect(b.position.y).toBeCloseTo(HY - R - rest, 12);
    // Mouth walls are 18 + pocket: bottom side (pocket 0), then top side (pocket 3).
    expect(contacts.map((c) => [c.kind, c.b, c.restitution])).toEqual([
      ['cushion', 18, 1],
      ['cushion', 21, 1],
    ]);
    expect(state.escapes).toBe(0);
  });

  it('a ball into the top-right corner bounces off the mouth instead of dropping', () => {
    const v = { x: 1.5, y: 1.5 * (0.335 / 0.37) }; // the default-rules test's pocketing shot
    const { state, contacts } = run(
      tableWith([{ id: 3, position: { x: 0.9, y: 0.3 }, velocity: v }]),
      120,
    );
    const b = state.balls.find((x) => x.id === 3)!;
    expect(b.pocketed).toBe(false);
    expect(contacts[0]!.b).toBe(18 + 2); // the top-right corner's mouth
    expect(Math.hypot(b.velocity.x, b.velocity.y)).toBeCloseTo(Math.hypot(v.x, v.y), 12);
    expect(state.potted).toBe(0);
  });

  it('a hard swept break keeps every ball on the table and the energy constant', () => {
    let s = rackBreak({ rules: LAB_TABLE_RULES, speed: 12, seed: 3 });
    const e0 = kineticEnergy(s);
    let worst = 0;
    for (let i = 0; i < 240; i++) {
      s = stepTable(s).state;
      worst = Math.max(worst, Math.abs(kineticEnergy(s) - e0) / e0);
    }
    expect(s.balls.every((b) => !b.pocketed)).toBe(true);
    expect(s.escapes + s.potted + s.cappedSteps).toBe(0);
    expect(s.phase).toBe('rolling'); // nothing slows a ball: it never settles
    expect(worst).toBeLessThan(1e-12);
    expect(maxOverlap(s)).toBeLessThanOrEqual(1e-12);
  });

  it('re-racking keeps the rules; placing next to a closed mouth is refused', () => {
    const s = rackBreak({ rules: LAB_TABLE_RULES });
    expect(applyPoolAction(s, { type: 'rerack' }).state.rules).toEqual(LAB_TABLE_RULES);
    const nearMouth = { x: 0, y: -HY + R / 2 };
    expect(placementProblem(s, 0, nearMouth)).toMatch(/cushion/);
    expect(placementProblem(rackBreak(), 0, nearMouth)).toBeNull();
  });
});

describe('bad rules are refused by name', () => {
  it.each([
    [{ ...LAB_TABLE_RULES, ballRestitution: 1.5 }, /rules\.ballRestitution/],
    [{ ...LAB_TABLE_RULES, cushionRestitution: Number.NaN }, /rules\.cushionRestitution/],
    [{ ...LAB_TABLE_RULES, cushionRestitution: -0.1 }, /rules\.cushionRestitution/],
    [{ ...LAB_TABLE_RULES, pockets: 'no' }, /rules\.pockets/],
    [{ ...LAB_TABLE_RULES, rolling: undefined }, /rules\.rolling/],
    [null, /rules must be an object/],
  ])('%o', (rules, message) => {
    expect(() => checkRules(rules)).toThrow(RangeError);
    expect(() => rackBreak({ rules: rules as never })).toThrow(message);
  });
});
