import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Method, dot, length, scale, sub } from '../../../src/physics';
import {
  DEFAULT_WORKSHEET_SPEC,
  type WorksheetState,
  aimCue,
  applyWorksheetAction,
  bounceConstruction,
  createWorksheet,
  resolveWorksheetSpec,
  stepWorksheet,
  worksheetOverlay,
} from '../../../src/sim/worksheet';
import { worksheetSnapshot } from '../../../src/app/snapshots/worksheet';
import { checkProperty } from '../../matchers';

const METHODS: Method[] = ['discrete', 'pushout', 'substep', 'swept'];

/** Steps until the first contact event (or gives up after n steps). */
function runToBounce(state: WorksheetState, n = 2000) {
  let s = state;
  for (let i = 0; i < n; i++) {
    const r = stepWorksheet(s);
    s = r.state;
    const contact = r.events.find((e) => e.type === 'contact');
    if (contact) return { state: s, contact, stepResultVelocity: s.ball.velocity };
  }
  throw new Error('no bounce');
}

describe('bounceConstruction (the lecture slide: vf = vi + 2·proj(−vi, n))', () => {
  it('matches a hand-worked case: vi = (3, −4) on a floor n = (0, 1)', () => {
    const c = bounceConstruction({ x: 3, y: -4 }, { x: 0, y: 1 });
    expect(c.negVi).toBeVec(-3, 4);
    expect(c.projection).toBeVec(0, 4);
    expect(c.twoP).toBeVec(0, 8);
    expect(c.vf).toBeVec(3, 4);
  });

  it('keeps the speed and flips only the normal part, for any vi and any n (unit or not)', () => {
    checkProperty(
      fc.property(
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (vx, vy, angle, len) => {
          const vi = { x: vx, y: vy };
          const n = { x: Math.cos(angle) * len, y: Math.sin(angle) * len };
          const c = bounceConstruction(vi, n);
          const tol = 1e-9 * (1 + length(vi));
          expect(Math.abs(length(c.vf) - length(vi))).toBeLessThanOrEqual(tol);
          const nu = scale(n, 1 / len);
          expect(Math.abs(dot(c.vf, nu) + dot(vi, nu))).toBeLessThanOrEqual(tol);
          const tangent = { x: -nu.y, y: nu.x };
          expect(Math.abs(dot(c.vf, tangent) - dot(vi, tangent))).toBeLessThanOrEqual(tol);
        },
      ),
    );
  });
});

describe('worksheet scene: a shot at the angled wall', () => {
  for (const method of METHODS) {
    it(`${method}: the last bounce's overlay numbers follow the formula and match the ball`, () => {
      const start = createWorksheet({ ...DEFAULT_WORKSHEET_SPEC, method });
      const shot = applyWorksheetAction(start, { type: 'shoot', velocity: { x: 6, y: 0.5 } });
      expect(shot.events).toEqual([{ type: 'shot', velocity: { x: 6, y: 0.5 } }]);
      const { state, contact } = runToBounce(shot.state);
      const o = worksheetOverlay(state);
      if (!o.vi || !o.vf || !o.negVi || !o.projection || !o.twoP || !o.bounceNormal) {
        throw new Error('no bounce overlay');
      }
      expect(o.vi).toBeVec(6, 0.5);
      expect(o.negVi).toBeVec(-6, -0.5);
      // Worked by hand for the default wall a = (3, −3), b = (5, 3): wallVec = (2, 6), so
      // n = ±(−3, 1)/√10 and vi·n = ∓17.5/√10. P = −(vi·n)n = (17.5/10)(−3, 1) = (−5.25, 1.75),
      // 2P = (−10.5, 3.5), vf = vi + 2P = (−4.5, 4) (the hit is inside the wall, so the normal
      // is the wall's). Nothing here calls project() or the construction under test.
      expect(o.projection).toBeVec(-5.25, 1.75, 1e-9);
      expect(o.twoP).toBeVec(-10.5, 3.5, 1e-9);
      const vf = { x: -4.5, y: 4 };
      expect(o.vf).toBeVec(vf.x, vf.y, 1e-9);
      expect(Math.abs(length(o.vf) - length(o.vi))).toBeLessThan(1e-9);
      // The construction is what the ball really does: advanceBall's velocity after the step.
      expect(state.ball.velocity).toBeVec(vf.x, vf.y, 1e-9);
      // The bounce normal is the wall's normal (up to sign) for an interior hit.
      if (!o.normal) throw new Error('no wall normal');
      expect(Math.abs(Math.abs(dot(o.normal, o.bounceNormal)) - 1)).toBeLessThan(1e-9);
      expect(contact.type === 'contact' && contact.restitution).toBeCloseTo(1, 9);
      expect(contact.type === 'contact' && contact.addsEnergy).toBe(false);
    });
  }

  it('the last bounce stays until the next one', () => {
    let s = applyWorksheetAction(createWorksheet(), {
      type: 'shoot',
      velocity: { x: 6, y: 0.5 },
    }).state;
    s = runToBounce(s).state;
    const first = s.lastBounce;
    for (let i = 0; i < 20; i++) s = stepWorksheet(s).state;
    expect(s.lastBounce).toBe(first);
  });

  it('records the swept capsule of the last step: from → from + v·dt', () => {
    const s0 = applyWorksheetAction(createWorksheet(), {
      type: 'shoot',
      velocity: { x: 2, y: 1 },
    }).state;
    const s1 = stepWorksheet(s0).state;
    expect(s1.lastSweep?.from).toBeVec(-4, -1);
    expect(s1.lastSweep?.to).toBeVec(-4 + 0.02, -1 + 0.01);
    expect(s1.lastSweep?.radius).toBe(0.5);
  });

  it('a ball that leaves the table goes back to where it was shot from, stopped', () => {
    let s = applyWorksheetAction(createWorksheet(), {
      type: 'shoot',
      velocity: { x: -10, y: 0 },
    }).state;
    let reset = false;
    for (let i = 0; i < 200 && !reset; i++) {
      const r = stepWorksheet(s);
      s = r.state;
      reset = r.events.some((e) => e.type === 'reset');
    }
    expect(reset).toBe(true);
    expect(s.ball.position).toBeVec(-4, -1);
    expect(s.ball.velocity).toBeVec(0, 0);
  });
});

describe('colliding: distance ≤ radius, updated at once by a drag (also while paused)', () => {
  it('toggles exactly at distance = radius', () => {
    // Wall along x = 0 from (0, −5) to (0, 5); radius 0.5.
    const s = createWorksheet({
      ball: { x: -3, y: 0 },
      radius: 0.5,
      wall: { a: { x: 0, y: -5 }, b: { x: 0, y: 5 } },
      table: DEFAULT_WORKSHEET_SPEC.table,
    });
    const at = (x: number) =>
      worksheetSnapshot(applyWorksheetAction(s, { type: 'moveBall', to: { x, y: 0 } }).state, true);
    expect(at(-0.5).colliding).toBe(true);
    expect(at(-0.5).overlay.distance).toBeCloseTo(0.5, 12);
    expect(at(-0.2).colliding).toBe(true);
    expect(at(-0.500001).colliding).toBe(false);
    expect(at(-3).colliding).toBe(false);
    expect(at(-3).overlay.distance).toBeCloseTo(3, 12);
  });

  it('dragging the ball never gives it velocity and stops a moving ball', () => {
    const moving = applyWorksheetAction(createWorksheet(), {
      type: 'shoot',
      velocity: { x: 5, y: 0 },
    }).state;
    const dragged = applyWorksheetAction(moving, { type: 'moveBall', to: { x: 1, y: 1 } }).state;
    expect(dragged.ball.velocity).toBeVec(0, 0);
    expect(dragged.ball.position).toBeVec(1, 1);
  });

  it('moving a handle moves that end; a wall shorter than half a radius is refused', () => {
    const s = createWorksheet();
    const moved = applyWorksheetAction(s, { type: 'moveHandle', end: 'b', to: { x: 6, y: 2 } });
    expect(moved.state.wall.b).toBeVec(6, 2);
    expect(moved.state.wall.a).toBeVec(3, -3);
    const overlay = worksheetOverlay(moved.state);
    expect(overlay.wallVec).toBeVec(3, 5);
    expect(overlay.wallCentre).toBeVec(4.5, -0.5);
    const n = overlay.normal;
    expect(n && Math.abs(dot(n, overlay.wallVec))).toBeLessThan(1e-12);
    // Perpendicular (−y, x) of (3, 5) is (−5, 3): the normal points left of a → b.
    expect(n).toBeVec(-5 / Math.hypot(5, 3), 3 / Math.hypot(5, 3));
    const refused = applyWorksheetAction(s, { type: 'moveHandle', end: 'b', to: { x: 3, y: -3 } });
    expect(refused.state).toBe(s);
    expect(refused.events[0]?.type).toBe('refused');
  });
});

describe('worksheet builder: bad input names the field', () => {
  const base = DEFAULT_WORKSHEET_SPEC;
  it.each([
    [{ ...base, ball: { x: NaN, y: 0 } }, /ball\.x/],
    [{ ...base, radius: -1 }, /radius/],
    [{ ...base, radius: 0 }, /radius/],
    [{ ...base, wall: { a: { x: 1, y: 1 }, b: { x: 1, y: 1 } } }, /wall has a = b/],
    [{ ...base, dt: -0.01 }, /dt/],
    [{ ...base, dt: Infinity }, /dt/],
    [{ ...base, substeps: 0 }, /substeps/],
    [{ ...base, substeps: 2.5 }, /substeps/],
    [{ ...base, method: 'magic' as Method }, /method/],
    [{ ...base, ball: { x: 1e300, y: 0 } }, /ball is outside the world/],
    [{ ...base, walls: [{ a: { x: 0, y: 0 }, b: { x: 0, y: 0 } }] }, /walls\[0\]/],
  ])('%# rejects with a RangeError', (spec, message) => {
    expect(() => resolveWorksheetSpec(spec)).toThrow(RangeError);
    expect(() => resolveWorksheetSpec(spec)).toThrow(message);
  });

  it('stepWorksheet rejects a negative or NaN dt', () => {
    const s = createWorksheet();
    expect(() => stepWorksheet(s, -1)).toThrow(/dt/);
    expect(() => stepWorksheet(s, NaN)).toThrow(/dt/);
  });

  it('fits a table around lab walls, 16:9, containing every wall and the ball', () => {
    const s = createWorksheet({
      ball: { x: 0, y: 0 },
      radius: 0.01,
      wall: { a: { x: 0.1, y: -0.05 }, b: { x: 0.1, y: 0.05 } },
    });
    const t = s.table;
    expect(t.min.x).toBeLessThan(-0.01);
    expect(t.max.x).toBeGreaterThan(0.1);
    expect((t.max.x - t.min.x) / (t.max.y - t.min.y)).toBeCloseTo(16 / 9, 9);
  });
});

describe('the cue', () => {
  const settings = { speedPerUnit: 4, maxSpeed: 20 };
  it('shoots from the pointer through the ball, with power from pulling away', () => {
    const ball = { x: 0, y: 0 };
    const aim = aimCue(ball, { x: -1, y: 0 }, { x: -3, y: 0 }, settings);
    expect(aim.direction).toBeVec(1, 0);
    expect(aim.pull).toBeCloseTo(2, 12);
    expect(aim.velocity).toBeVec(8, 0);
    expect(aim.power).toBeCloseTo(0.4, 12);
  });
  it('pushing toward the ball gives no power; the speed is capped', () => {
    const ball = { x: 0, y: 0 };
    expect(aimCue(ball, { x: -3, y: 0 }, { x: -1, y: 0 }, settings).velocity).toBeVec(0, 0);
    const hard = aimCue(ball, { x: -1, y: 0 }, { x: -100, y: 0 }, settings);
    expect(length(hard.velocity)).toBeCloseTo(20, 12);
    expect(hard.power).toBe(1);
  });
  it('a pointer on the ball centre gives zero, not NaN', () => {
    const aim = aimCue({ x: 0, y: 0 }, { x: 0, y: 0 }, { x: 0, y: 0 }, settings);
    expect(aim.velocity).toBeVec(0, 0);
    expect(Number.isNaN(aim.power)).toBe(false);
  });
});

describe('purity', () => {
  it('stepWorksheet and applyWorksheetAction do not modify their inputs', () => {
    const s = applyWorksheetAction(createWorksheet(), {
      type: 'shoot',
      velocity: { x: 6, y: 0.5 },
    }).state;
    const copy = JSON.parse(JSON.stringify(s));
    for (let i = 0; i < 150; i++) stepWorksheet(s);
    applyWorksheetAction(s, { type: 'moveBall', to: { x: 0, y: 0 } });
    applyWorksheetAction(s, {
      type: 'moveHandle',
      end: 'a',
      to: sub({ x: 0, y: 0 }, { x: 1, y: 1 }),
    });
    expect(JSON.parse(JSON.stringify(s))).toEqual(copy);
  });
});

describe('extra walls (lab cases opened in the debugger)', () => {
  it('a ball in a closed box bounces off extra walls, each contact naming its wall', () => {
    const box = [
      { a: { x: -2, y: -1 }, b: { x: 2, y: -1 } },
      { a: { x: 2, y: -1 }, b: { x: 2, y: 1 } },
      { a: { x: 2, y: 1 }, b: { x: -2, y: 1 } },
    ];
    let s = createWorksheet({
      ball: { x: 0, y: 0 },
      velocity: { x: 7, y: 3 },
      radius: 0.1,
      wall: { a: { x: -2, y: 1 }, b: { x: -2, y: -1 } },
      walls: box,
    });
    const hitWalls = new Set<number>();
    for (let i = 0; i < 2000; i++) {
      const r = stepWorksheet(s);
      s = r.state;
      for (const e of r.events) if (e.type === 'contact') hitWalls.add(e.wallIndex);
      expect(r.events.some((e) => e.type === 'reset')).toBe(false);
    }
    expect([...hitWalls].sort()).toEqual([0, 1, 2, 3]);
    expect(length(s.ball.velocity)).toBeCloseTo(Math.hypot(7, 3), 9);
  });
});
