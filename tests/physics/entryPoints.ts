/**
 * One ball among walls, stepped through every swept entry point of src/physics, with the walls
 * as a plain array and as a WallIndex: advanceBall, advanceBall with a mover far away (the path
 * Pong's ball takes), advanceBalls with one ball, and a BallWorld. Each run is reduced to the
 * same record (contacts in seconds, the centre's path, the ball at the end), so a test can ask
 * that every entry point gives the same contacts and that none passes through a wall.
 */
import {
  type Ball,
  type Segment,
  type StepHit,
  type Vec2,
  advanceBall,
  bounce,
  advanceBalls,
  createBallWorld,
  createWallIndex,
  distanceToSegment,
} from '../../src/physics';

export type Contact = Readonly<{
  time: number;
  wall: number;
  point: Vec2;
  normal: Vec2;
  before: Vec2;
}>;
export type Run = Readonly<{
  entry: string;
  contacts: readonly Contact[];
  /** The centre at the start, at every contact, and at the end. */
  path: readonly Vec2[];
  ball: Ball;
  capped: boolean;
}>;

/** A mover (a kinematic box) so far away that it is never touched: Pong's path, walls only. */
const FAR_MOVER = {
  box: { min: { x: 1e9, y: 1e9 }, max: { x: 1e9 + 1, y: 1e9 + 1 } },
  velocity: { x: 0, y: 0 },
};

/** The centre at an advanceBall contact: point + r·normal. */
function centre(h: StepHit, r: number): Vec2 {
  return { x: h.point.x + h.normal.x * r, y: h.point.y + h.normal.y * r };
}

/**
 * advanceBall's contacts in seconds, with the velocity before each (constant between contacts:
 * the ball's own, then each bounce's with restitution 1).
 */
function stepContacts(ball: Ball, hits: readonly StepHit[], dt: number): Contact[] {
  let v = ball.velocity;
  return hits.map((h) => {
    const c = { time: h.t * dt, wall: h.wall, point: h.point, normal: h.normal, before: v };
    v = bounce(v, h.normal, 1);
    return c;
  });
}

/** Every entry point on one ball for one step of dt (maxBounces as given). */
export function everyEntryPoint(
  ball: Ball,
  walls: readonly Segment[],
  dt: number,
  maxBounces = 64,
): Run[] {
  const index = createWallIndex(walls);
  const runs: Run[] = [];
  for (const [label, w] of [
    ['array', walls],
    ['index', index],
  ] as const) {
    for (const movers of [undefined, [FAR_MOVER]]) {
      const one = advanceBall(ball, w, dt, { method: 'swept', maxBounces, movers });
      runs.push({
        entry: `advanceBall${movers ? '+movers' : ''}(${label})`,
        contacts: stepContacts(ball, one.hits, dt),
        path: [ball.position, ...one.hits.map((h) => centre(h, ball.radius)), one.ball.position],
        ball: one.ball,
        capped: one.capped,
      });
    }
    const many = advanceBalls([ball], w, dt, { method: 'swept', maxEvents: maxBounces });
    runs.push({
      entry: `advanceBalls(${label})`,
      contacts: many.hits.map((h) => ({
        time: h.time,
        wall: h.index,
        point: h.point,
        normal: h.normal,
        before: h.before,
      })),
      path: [ball.position, ...many.hits.map((h) => h.position), many.balls[0]!.position],
      ball: many.balls[0]!,
      capped: many.capped,
    });
    const world = createBallWorld([ball], w, { maxEvents: maxBounces });
    const step = world.step(dt);
    const end = world.balls()[0]!;
    runs.push({
      entry: `createBallWorld(${label})`,
      contacts: step.hits.map((h) => ({
        time: h.time,
        wall: h.index,
        point: h.point,
        normal: h.normal,
        before: h.before,
      })),
      path: [ball.position, ...step.hits.map((h) => h.position), end.position],
      ball: end,
      capped: step.capped,
    });
  }
  return runs;
}

/** x as an exact integer multiple of 2⁻¹⁰⁷⁴, the smallest subnormal (every double is one). */
function exact(x: number): bigint {
  const f = new Float64Array([x]);
  const bits = new BigUint64Array(f.buffer)[0]!;
  const sign = bits >> 63n ? -1n : 1n;
  const e = Number((bits >> 52n) & 0x7ffn);
  const m = bits & ((1n << 52n) - 1n);
  const k = e === 0 ? m : (m | (1n << 52n)) << BigInt(e - 1);
  return sign * k;
}

/** The exact sign of cross(q − p, a − p): which side of the line p → q the point a is on. */
function side(p: Vec2, q: Vec2, a: Vec2): number {
  const px = exact(p.x);
  const py = exact(p.y);
  const c = (exact(q.x) - px) * (exact(a.y) - py) - (exact(q.y) - py) * (exact(a.x) - px);
  return c > 0n ? 1 : c < 0n ? -1 : 0;
}

/**
 * True when the centre's straight path from p to q crosses wall w: p and q on opposite sides of
 * the wall's line by more than `tol` (a path that only reaches the wall, as a radius-0 ball's
 * does at its contact, does not cross it), and the wall's ends on opposite sides of the path's
 * line or on it, decided exactly (a path nearly parallel to a wall passing an ulp beside its end
 * does not cross it; one through a chain's joint crosses one of the two walls, whichever side
 * the joint is found on).
 */
export function crosses(p: Vec2, q: Vec2, w: Segment, tol: number): boolean {
  const dx = w.b.x - w.a.x;
  const dy = w.b.y - w.a.y;
  const len = Math.hypot(dx, dy);
  if (len === 0) return false;
  const sp = (dx * (p.y - w.a.y) - dy * (p.x - w.a.x)) / len;
  const sq = (dx * (q.y - w.a.y) - dy * (q.x - w.a.x)) / len;
  if (!((sp > tol && sq < -tol) || (sp < -tol && sq > tol))) return false;
  return side(p, q, w.a) * side(p, q, w.b) <= 0;
}

/** The deepest overlap of the ball with any wall (r − distance; ≤ 0 when clear). */
export function deepestOverlap(ball: Ball, walls: readonly Segment[]): number {
  let worst = -Infinity;
  for (const w of walls) worst = Math.max(worst, ball.radius - distanceToSegment(ball.position, w));
  return worst;
}
