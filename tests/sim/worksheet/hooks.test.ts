/**
 * The student-code hooks: the step, the overlay and the bounce construction use the functions
 * given, and the worksheet's own answers fill the gaps. Expectations are worked by hand for a
 * vertical wall at x = 0 from (0, −5) to (0, 5) and a ball of radius 0.5.
 */
import { describe, expect, it } from 'vitest';
import { worksheetSnapshot } from '../../../src/app/snapshots/worksheet';
import {
  type WorksheetHooks,
  applyWorksheetAction,
  createWorksheet,
  normalDistance,
  stepWorksheet,
  worksheetOverlay,
} from '../../../src/sim/worksheet';
import '../../matchers';

const WALL = { a: { x: 0, y: -5 }, b: { x: 0, y: 5 } };
const TABLE = { min: { x: -8, y: -6 }, max: { x: 8, y: 6 } };

/** The ball at (x, 0), moving at v, with the default step 0.01 s. */
function scene(x: number, v: { x: number; y: number }) {
  const s = createWorksheet({
    ball: { x, y: 0 },
    radius: 0.5,
    wall: WALL,
    table: TABLE,
    method: 'swept',
  });
  return applyWorksheetAction(s, { type: 'shoot', velocity: v }).state;
}

describe('worksheet hooks: the step', () => {
  it("runs move-then-check with the student's response", () => {
    // Ball at x = −0.55 moving right at 10: after 0.01 s it is at −0.45, 0.45 from the wall.
    const calls: Array<{ vi: { x: number; y: number } }> = [];
    const hooks: WorksheetHooks = {
      collisionResponse: (vi) => {
        calls.push({ vi });
        return { x: -1, y: 2 }; // deliberately not a reflection
      },
    };
    const r = stepWorksheet(scene(-0.55, { x: 10, y: 0 }), 0.01, hooks);
    expect(r.state.ball.position).toBeVec(-0.45, 0, 1e-12); // moved by v·dt first
    expect(calls).toEqual([{ vi: { x: 10, y: 0 } }]);
    expect(r.state.ball.velocity).toEqual({ x: -1, y: 2 });
    const contact = r.events.find((e) => e.type === 'contact');
    expect(contact && contact.type === 'contact' && contact.vf).toEqual({ x: -1, y: 2 });
    // The construction beside it is the slide's, from the (default) normal: P = proj(−vi, n).
    expect(r.state.lastBounce?.projection).toBeVec(-10, 0);
    expect(r.state.lastBounce?.vf).toEqual({ x: -1, y: 2 });
  });

  it("asks the student's IsCollidingWith; a false answer lets the ball pass through", () => {
    const asked: number[] = [];
    const hooks: WorksheetHooks = {
      isCollidingWith: (ball) => {
        asked.push(ball.position.x);
        return false;
      },
    };
    let s = scene(-0.55, { x: 10, y: 0 });
    for (let i = 0; i < 20; i++) s = stepWorksheet(s, 0.01, hooks).state;
    expect(s.ball.position.x).toBeCloseTo(-0.55 + 20 * 0.1, 9); // straight on, through the wall
    expect(s.lastBounce).toBeNull();
    expect(asked).toHaveLength(20);
    expect(asked[0]).toBeCloseTo(-0.45, 12); // asked after the move, as in Table2D.Update
  });

  it('the default IsCollidingWith measures to the segment, not to the infinite line', () => {
    // Issue 11: the worksheet's pool default used the infinite line while the reference and the
    // checks used the segment, so "collision detected" lit up past the wall's end where the
    // ball misses. Beyond the top end (y = 7, the wall ends at 5), 0.3 from the line: the
    // distance to the segment is √(0.3² + 2²) ≈ 2.02 > r, so not colliding — with the default
    // test in the student's step too (only the response given), not only the built-in one.
    const s = createWorksheet({ ball: { x: -0.3, y: 7 }, radius: 0.5, wall: WALL, table: TABLE });
    const hooks: WorksheetHooks = { collisionResponse: (vi) => vi };
    expect(worksheetSnapshot(s, true, hooks).colliding).toBe(false);
    expect(worksheetSnapshot(s, true).colliding).toBe(false);
    // A student's line test is what the scene then plays (and it says colliding here).
    const line: WorksheetHooks = {
      ...hooks,
      isCollidingWith: (ball, wall) =>
        Math.abs(normalDistance(ball.position, wall, { x: -1, y: 0 })) <= ball.radius,
    };
    expect(worksheetSnapshot(s, true, line).colliding).toBe(true);
    const o = worksheetOverlay(s);
    expect(o.normalDistance).toBeCloseTo(0.3, 12); // n = normalize(perp(0, 10)) = (−1, 0)
    expect(o.distance).toBeCloseTo(Math.hypot(0.3, 2), 12);
    // Beside the wall the default still detects a touch (distance exactly r counts).
    const beside = createWorksheet({
      ball: { x: -0.5, y: 0 },
      radius: 0.5,
      wall: WALL,
      table: TABLE,
    });
    expect(worksheetSnapshot(beside, true, hooks).colliding).toBe(true);
  });

  it("the default IsCollidingWith follows the student's wallVector (segment a → a + wallVec)", () => {
    // A wallVec half as long ends the wall at y = 0: a ball beside y = 3 then misses it.
    const s = createWorksheet({ ball: { x: -0.3, y: 3 }, radius: 0.5, wall: WALL, table: TABLE });
    const half: WorksheetHooks = {
      wallVector: (w) => ({ x: (w.b.x - w.a.x) / 2, y: (w.b.y - w.a.y) / 2 }),
      collisionResponse: (vi) => vi,
    };
    expect(worksheetSnapshot(s, true, { collisionResponse: (vi) => vi }).colliding).toBe(true);
    expect(worksheetSnapshot(s, true, half).colliding).toBe(false);
  });

  it('names the hook that returned a bad value', () => {
    const s = scene(-0.55, { x: 10, y: 0 });
    expect(() =>
      stepWorksheet(s, 0.01, { collisionResponse: () => ({ x: Number.NaN, y: 0 }) }),
    ).toThrow(/collisionResponse/);
    expect(() =>
      stepWorksheet(s, 0.01, { isCollidingWith: () => 'yes' as unknown as boolean }),
    ).toThrow(/isCollidingWith/);
  });
});

describe('worksheet hooks: the overlay and the construction', () => {
  it("draws the student's wallVector, and the default normal is built on it", () => {
    const s = scene(-3, { x: 0, y: 0 });
    const o = worksheetOverlay(s, { wallVector: () => ({ x: 4, y: 0 }) });
    expect(o.wallVec).toEqual({ x: 4, y: 0 });
    // normalize(perpendicular((4, 0))) = normalize((−0, 4)) = (0, 1).
    expect(o.normal).toBeVec(0, 1);
  });

  it("uses the student's normalVector for n·(p − centre) and for the bounce's P", () => {
    const hooks: WorksheetHooks = {
      normalVector: () => ({ x: 0.6, y: 0.8 }),
      collisionResponse: (vi) => ({ x: -vi.x, y: vi.y }),
    };
    const s = scene(-0.55, { x: 10, y: 0 });
    const o = worksheetOverlay(s, hooks);
    // Ball (−0.55, 0), centre (0, 0): n·(p − c) = 0.6 × −0.55 = −0.33.
    expect(o.normalDistance).toBeCloseTo(-0.33, 12);
    const r = stepWorksheet(s, 0.01, hooks);
    const b = r.state.lastBounce;
    if (!b) throw new Error('no bounce');
    // The drawn normal points at the ball: n = −(0.6, 0.8). −vi·n = (−10, 0)·(−0.6, −0.8) = 6,
    // so P = proj(−vi, n) = 6n = (−3.6, −4.8) and 2P = (−7.2, −9.6).
    expect(b.normal).toBeVec(-0.6, -0.8);
    expect(b.projection).toBeVec(-3.6, -4.8, 1e-12);
    expect(b.twoP).toBeVec(-7.2, -9.6, 1e-12);
  });
});
