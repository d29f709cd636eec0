/**
 * The full pool table as pure rules: 15 racked balls and a cue ball, ball–ball and ball–cushion
 * impulses, rolling deceleration, pockets, scratches and ball in hand.
 *
 * For the lab and the debugger:
 * - `rackBreak(options)` builds a racked table, optionally with the cue ball already shot
 *   (a break: `speed`, `angle`, `offset`), seeded so a run can be repeated.
 * - `stepTable(state, dt, { method, substeps })` advances one step with any of the four methods:
 *   'swept' finds the earliest time of impact over every pair (ball–ball with `sweepCircles`,
 *   ball–cushion with `sweepCircleSegment`), advances every ball to it, resolves it and repeats
 *   with the time left, so nothing tunnels on the hardest break; 'discrete', 'pushout' and
 *   'substep' move first and fix overlaps after (cushions through the contract's `advanceBall`),
 *   so they can be compared.
 * Escapes (a ball centre crossing a cushion's nose instead of a pocket mouth) are counted, never
 * hidden: `state.escapes`.
 */
import {
  type Hit,
  type Method,
  type Segment,
  type Vec2,
  METHODS,
  advanceBall,
  atan2Det,
  cosDet,
  distanceToSegment,
  sinDet,
  sweepCircleSegment,
  sweepCircles,
} from '../../physics';
import { finite, integerIn, positive } from '../worksheet/checks';
import type { SweepCapsule } from '../worksheet/worksheetScene';
import { mulberry32 } from '../random';
import { POOL_PHYSICS } from './model';
import { type TableGeometry, buildTable, exitEdge, insideArea } from './table';

export type PoolBall = Readonly<{
  id: number; // 0 = the cue ball, 1..15 object balls
  position: Vec2;
  velocity: Vec2;
  radius: number;
  pocketed: boolean; // off the table: dropped in a pocket (or escaped)
  pocket: number | null; // which pocket, when it dropped
  escaped: boolean; // it left through a cushion: a tunnelling failure
}>;

/**
 * - 'aiming': everything is at rest; the cue may shoot.
 * - 'rolling': balls are moving.
 * - 'ballInHand': after a scratch; the cue ball may be dragged to any free spot, then shot.
 */
export type PoolPhase = 'aiming' | 'rolling' | 'ballInHand';

export type TableState = Readonly<{
  table: TableGeometry;
  balls: readonly PoolBall[];
  method: Method;
  substeps: number;
  dt: number;
  time: number;
  steps: number;
  shots: number;
  potted: number; // object balls potted since the rack
  racks: number;
  escapes: number;
  cappedSteps: number; // 'swept' steps that hit the event cap (balls waited for the next step)
  phase: PoolPhase;
  lastSweeps: readonly SweepCapsule[]; // each moving ball's straight motion over the last step
}>;

export type PoolContact = Readonly<{
  type: 'contact';
  kind: 'ball' | 'cushion';
  time: number;
  a: number; // ball id
  b: number; // the other ball's id, or the cushion's index
  point: Vec2;
  normal: Vec2; // unit, from b toward a
  speedIn: number; // approach speed along the normal
  speedOut: number; // separation speed along the normal
  restitution: number; // speedOut / speedIn
  addsEnergy: boolean; // kinetic energy of the balls involved went up: never allowed
}>;

export type PoolEvent =
  | PoolContact
  | Readonly<{ type: 'pocket'; id: number; pocket: number; time: number }>
  | Readonly<{ type: 'escape'; id: number; time: number }>
  | Readonly<{ type: 'shot'; velocity: Vec2 }>
  | Readonly<{ type: 'settled'; scratch: boolean; pottedThisShot: number }>
  | Readonly<{ type: 'refused'; reason: string }>
  | Readonly<{ type: 'capped'; time: number }>;

export type PoolResult = Readonly<{ state: TableState; events: readonly PoolEvent[] }>;

export type TableStepOptions = Readonly<{ method: Method; substeps?: number }>;

export type RackOptions = Readonly<{
  seed?: number; // for the rack's small random gaps; default 1
  gap?: number; // space between neighbouring rack balls (m); default 0.0004
  jitter?: number; // random offset of each rack ball, per axis (m); default 0.0001
  speed?: number; // cue ball speed (m/s); 0 = no shot yet (default 0)
  angle?: number; // degrees off the line from the head spot to the apex; default 0
  offset?: number; // the cue ball's sideways start offset from the head spot (m); default 0
  method?: Method; // default 'swept'
  substeps?: number; // default 4
  dt?: number; // default 1/120 s
}>;

export const DEFAULT_TABLE_DT = 1 / 120;
export const MAX_TABLE_SPEED = 1000;
const MAX_SUBSTEPS = 64;

/** The rack's seeded generator (src/sim/random.ts): the same seed gives the same rack. */
export { mulberry32 };

/** The order of ball numbers in the rack, row by row from the apex (8 in the middle). */
const RACK_ORDER = [1, 9, 2, 10, 8, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15];

function checkMethod(method: unknown): Method {
  if (typeof method !== 'string' || !(METHODS as readonly string[]).includes(method)) {
    throw new RangeError(`method must be one of ${METHODS.join(', ')} (got ${String(method)})`);
  }
  return method as Method;
}

/**
 * A racked table: the 15 balls in a triangle with its apex on the foot spot, the cue ball on the
 * head spot (moved sideways by `offset`), shot at `speed` toward the apex turned by `angle`.
 * RangeError naming the option for a bad value.
 */
export function rackBreak(options: RackOptions = {}): TableState {
  const table = buildTable();
  const r = table.dimensions.ballRadius;
  const seed = finite('seed', options.seed ?? 1);
  const gap = positive('gap', options.gap ?? 0.0004, true);
  const jitter = positive('jitter', options.jitter ?? 0.0001, true);
  if (jitter * 2 * Math.SQRT2 > gap + 1e-15 && jitter > 0) {
    throw new RangeError('jitter must be at most gap / (2√2), or rack balls could overlap');
  }
  const speed = positive('speed', options.speed ?? 0, true);
  if (speed > MAX_TABLE_SPEED) throw new RangeError(`speed must be ≤ ${MAX_TABLE_SPEED} m/s`);
  const angle = finite('angle', options.angle ?? 0);
  const offset = finite('offset', options.offset ?? 0);
  if (Math.abs(offset) > table.dimensions.width / 2 - 2 * r) {
    throw new RangeError('offset puts the cue ball into a cushion');
  }
  const method = checkMethod(options.method ?? 'swept');
  const substeps = integerIn('substeps', options.substeps ?? 4, 1, MAX_SUBSTEPS);
  const dt = positive('dt', options.dt ?? DEFAULT_TABLE_DT);
  if (dt > 1) throw new RangeError('dt must be ≤ 1 s');

  const random = mulberry32(seed);
  const pitch = 2 * r + gap;
  const balls: PoolBall[] = [];
  const cue = { x: table.headSpot.x, y: table.headSpot.y + offset };
  const toApex = atan2Det(table.footSpot.y - cue.y, table.footSpot.x - cue.x);
  const heading = toApex + (angle * Math.PI) / 180;
  balls.push({
    id: 0,
    position: cue,
    velocity: { x: speed * cosDet(heading), y: speed * sinDet(heading) },
    radius: r,
    pocketed: false,
    pocket: null,
    escaped: false,
  });
  let k = 0;
  for (let row = 0; row < 5; row++) {
    for (let i = 0; i <= row; i++) {
      const id = RACK_ORDER[k++] ?? k;
      balls.push({
        id,
        position: {
          x: table.footSpot.x + row * pitch * (Math.sqrt(3) / 2) + (random() * 2 - 1) * jitter,
          y: table.footSpot.y + (i - row / 2) * pitch + (random() * 2 - 1) * jitter,
        },
        velocity: { x: 0, y: 0 },
        radius: r,
        pocketed: false,
        pocket: null,
        escaped: false,
      });
    }
  }
  balls.sort((a, b) => a.id - b.id);
  return {
    table,
    balls,
    method,
    substeps,
    dt,
    time: 0,
    steps: 0,
    shots: speed > 0 ? 1 : 0,
    potted: 0,
    racks: 1,
    escapes: 0,
    cappedSteps: 0,
    phase: speed > 0 ? 'rolling' : 'aiming',
    lastSweeps: [],
  };
}

/** Internal mutable copy of a ball, for the inner loops (never escapes this module). */
type Body = {
  id: number;
  px: number;
  py: number;
  vx: number;
  vy: number;
  r: number;
  pocketed: boolean;
  pocket: number | null;
  escaped: boolean;
};

function toBodies(balls: readonly PoolBall[]): Body[] {
  return balls.map((b) => ({
    id: b.id,
    px: b.position.x,
    py: b.position.y,
    vx: b.velocity.x,
    vy: b.velocity.y,
    r: b.radius,
    pocketed: b.pocketed,
    pocket: b.pocket,
    escaped: b.escaped,
  }));
}

function fromBodies(bodies: readonly Body[]): PoolBall[] {
  return bodies.map((b) => ({
    id: b.id,
    position: { x: b.px, y: b.py },
    velocity: { x: b.vx, y: b.vy },
    radius: b.r,
    pocketed: b.pocketed,
    pocket: b.pocket,
    escaped: b.escaped,
  }));
}

type StepContext = {
  table: TableGeometry;
  events: PoolEvent[];
  escapes: number;
  potted: number;
  time0: number;
};

/**
 * After a straight move from (x0, y0): if the centre left the playing area, the ball dropped
 * (crossed a pocket mouth) or escaped (crossed a cushion nose: tunnelled).
 */
function checkLeft(ctx: StepContext, b: Body, x0: number, y0: number, time: number): void {
  if (b.pocketed) return;
  const p1 = { x: b.px, y: b.py };
  if (insideArea(ctx.table, p1)) return;
  const edge = exitEdge(ctx.table, { x: x0, y: y0 }, p1);
  b.pocketed = true;
  b.vx = 0;
  b.vy = 0;
  if (edge.pocket !== null) {
    b.pocket = edge.pocket;
    const pocket = ctx.table.pockets[edge.pocket];
    if (pocket) {
      b.px = pocket.center.x;
      b.py = pocket.center.y;
    }
    if (b.id !== 0) ctx.potted += 1;
    ctx.events.push({ type: 'pocket', id: b.id, pocket: edge.pocket, time });
  } else {
    b.escaped = true;
    ctx.escapes += 1;
    ctx.events.push({ type: 'escape', id: b.id, time });
  }
}

/**
 * Ball–cushion bounce with restitution e: v' = v − (1 + e)(v·n)n (DESIGN.md), n unit from the
 * cushion toward the centre.
 */
function bounceCushion(ctx: StepContext, b: Body, k: number, hit: Hit, time: number): void {
  const e = POOL_PHYSICS.cushionRestitution;
  const n = hit.normal;
  const vn = b.vx * n.x + b.vy * n.y;
  if (vn >= 0) return;
  const s0 = Math.hypot(b.vx, b.vy);
  b.vx -= (1 + e) * vn * n.x;
  b.vy -= (1 + e) * vn * n.y;
  const vn1 = b.vx * n.x + b.vy * n.y;
  const s1 = Math.hypot(b.vx, b.vy);
  ctx.events.push({
    type: 'contact',
    kind: 'cushion',
    time,
    a: b.id,
    b: k,
    point: hit.point,
    normal: n,
    speedIn: -vn,
    speedOut: vn1,
    restitution: vn1 / -vn,
    addsEnergy: s1 > s0 * (1 + 1e-9) + 1e-12,
  });
}

/**
 * Equal-mass ball–ball impulse along the unit normal n (from B toward A) with restitution e.
 * With u = (vA − vB)·n < 0 (approaching), the impulse per unit mass is j = −(1 + e)·u / 2
 * (1/mA + 1/mB = 2 for unit masses), vA += j·n, vB −= j·n. Momentum is conserved exactly; the
 * kinetic energy lost is (1 − e²)·m·u²/4 (Goldstein; any rigid-body text, e.g. Millington,
 * Game Physics Engine Development, §7.2).
 */
function collideBalls(
  ctx: StepContext,
  a: Body,
  b: Body,
  n: Vec2,
  point: Vec2,
  time: number,
): void {
  const e = POOL_PHYSICS.ballRestitution;
  const u = (a.vx - b.vx) * n.x + (a.vy - b.vy) * n.y;
  if (u >= 0) return;
  const ke0 = a.vx * a.vx + a.vy * a.vy + b.vx * b.vx + b.vy * b.vy;
  const j = (-(1 + e) * u) / 2;
  a.vx += j * n.x;
  a.vy += j * n.y;
  b.vx -= j * n.x;
  b.vy -= j * n.y;
  const u1 = (a.vx - b.vx) * n.x + (a.vy - b.vy) * n.y;
  const ke1 = a.vx * a.vx + a.vy * a.vy + b.vx * b.vx + b.vy * b.vy;
  ctx.events.push({
    type: 'contact',
    kind: 'ball',
    time,
    a: a.id,
    b: b.id,
    point,
    normal: n,
    speedIn: -u,
    speedOut: u1,
    restitution: u1 / -u,
    addsEnergy: ke1 > ke0 * (1 + 1e-9) + 1e-15,
  });
}

/**
 * 'swept': repeat { earliest time of impact over all ball–cushion and ball–ball pairs within
 * the time left; advance every ball to it; drop balls that crossed a mouth; resolve; } until the
 * step is used up or `maxEventsPerStep` impacts were resolved (then the balls wait: they stay at
 * the last contact for the rest of the step, which can lose time but never tunnels).
 */
function sweptTableStep(ctx: StepContext, bodies: Body[], dt: number): boolean {
  const cushions = ctx.table.cushions;
  let elapsed = 0;
  let count = 0;
  while (elapsed < dt) {
    const left = dt - elapsed;
    let bestT = Infinity;
    let bestHit: Hit | null = null;
    let bestA: Body | null = null;
    let bestB: Body | null = null;
    let bestCushion = -1;
    for (let i = 0; i < bodies.length; i++) {
      const a = bodies[i] as Body;
      if (a.pocketed) continue;
      const aMoving = a.vx !== 0 || a.vy !== 0;
      const ca = { center: { x: a.px, y: a.py }, radius: a.r };
      const ma = { x: a.vx * left, y: a.vy * left };
      if (aMoving) {
        for (let k = 0; k < cushions.length; k++) {
          const hit = sweepCircleSegment(ca, ma, cushions[k] as Segment);
          if (hit !== null && hit.t < bestT) {
            bestT = hit.t;
            bestHit = hit;
            bestA = a;
            bestB = null;
            bestCushion = k;
          }
        }
      }
      for (let j = i + 1; j < bodies.length; j++) {
        const b = bodies[j] as Body;
        if (b.pocketed) continue;
        if (!aMoving && b.vx === 0 && b.vy === 0) continue;
        // Cheap reject: too far apart to meet within the time left.
        const reach = a.r + b.r + (Math.hypot(a.vx, a.vy) + Math.hypot(b.vx, b.vy)) * left;
        const dx = a.px - b.px;
        const dy = a.py - b.py;
        if (dx * dx + dy * dy > reach * reach) continue;
        const hit = sweepCircles(
          ca,
          ma,
          { center: { x: b.px, y: b.py }, radius: b.r },
          { x: b.vx * left, y: b.vy * left },
        );
        if (hit !== null && hit.t < bestT) {
          bestT = hit.t;
          bestHit = hit;
          bestA = a;
          bestB = b;
          bestCushion = -1;
        }
      }
    }
    const tau = bestHit === null ? left : bestT * left;
    const time = ctx.time0 + elapsed + tau;
    for (const b of bodies) {
      if (b.pocketed || (b.vx === 0 && b.vy === 0)) continue;
      const x0 = b.px;
      const y0 = b.py;
      b.px += b.vx * tau;
      b.py += b.vy * tau;
      checkLeft(ctx, b, x0, y0, time);
    }
    elapsed = bestHit === null ? dt : elapsed + tau;
    if (bestHit === null || bestA === null) break;
    if (!bestA.pocketed && (bestB === null || !bestB.pocketed)) {
      if (bestB === null) bounceCushion(ctx, bestA, bestCushion, bestHit, time);
      else {
        // sweepCircles: point on b, normal from b toward a's centre.
        collideBalls(ctx, bestA, bestB, bestHit.normal, bestHit.point, time);
      }
    }
    count++;
    if (count >= POOL_PHYSICS.maxEventsPerStep) {
      ctx.events.push({ type: 'capped', time });
      return true;
    }
  }
  return false;
}

/**
 * 'discrete', 'pushout', 'substep': for each (sub)step, every ball goes through the contract's
 * `advanceBall` against the cushions (move, then bounce if overlapping and approaching; pushout
 * also moves it out), then every overlapping, approaching pair of balls gets the impulse
 * (pushout also separates them, half each, along the normal).
 */
function discreteTableStep(
  ctx: StepContext,
  bodies: Body[],
  dt: number,
  method: Method,
  substeps: number,
): void {
  const count = method === 'substep' ? substeps : 1;
  const pushOut = method === 'pushout';
  const h = dt / count;
  const cushions = ctx.table.cushions;
  for (let k = 0; k < count; k++) {
    const time = ctx.time0 + (k + 1) * h;
    const starts = bodies.map((b) => ({ x: b.px, y: b.py }));
    for (const b of bodies) {
      if (b.pocketed) continue;
      const result = advanceBall(
        { position: { x: b.px, y: b.py }, velocity: { x: b.vx, y: b.vy }, radius: b.r },
        cushions,
        h,
        {
          method: pushOut ? 'pushout' : 'discrete',
          restitution: POOL_PHYSICS.cushionRestitution,
        },
      );
      b.px = result.ball.position.x;
      b.py = result.ball.position.y;
      // Replay the hits to log each contact with its in/out speeds.
      for (const hit of result.hits) {
        let idx = 0;
        let bestD = Infinity;
        cushions.forEach((c, ci) => {
          const d = distanceToSegment(hit.point, c);
          if (d < bestD) {
            bestD = d;
            idx = ci;
          }
        });
        bounceCushion(ctx, b, idx, hit, time);
      }
      b.vx = result.ball.velocity.x;
      b.vy = result.ball.velocity.y;
    }
    for (let i = 0; i < bodies.length; i++) {
      const a = bodies[i] as Body;
      if (a.pocketed) continue;
      for (let j = i + 1; j < bodies.length; j++) {
        const b = bodies[j] as Body;
        if (b.pocketed) continue;
        const dx = a.px - b.px;
        const dy = a.py - b.py;
        const dist = Math.hypot(dx, dy);
        const minD = a.r + b.r;
        if (dist > minD) continue;
        let n: Vec2;
        if (dist > 0) n = { x: dx / dist, y: dy / dist };
        else {
          // Same centre: push along the relative velocity, or along x when that is zero too.
          const rv = Math.hypot(a.vx - b.vx, a.vy - b.vy);
          n = rv > 0 ? { x: -(a.vx - b.vx) / rv, y: -(a.vy - b.vy) / rv } : { x: 1, y: 0 };
        }
        const point = { x: b.px + n.x * b.r, y: b.py + n.y * b.r };
        collideBalls(ctx, a, b, n, point, time);
        if (pushOut) {
          const overlap = minD - dist;
          a.px += (n.x * overlap) / 2;
          a.py += (n.y * overlap) / 2;
          b.px -= (n.x * overlap) / 2;
          b.py -= (n.y * overlap) / 2;
        }
      }
    }
    bodies.forEach((b, i) => {
      const s = starts[i] as Vec2;
      checkLeft(ctx, b, s.x, s.y, time);
    });
  }
}

/**
 * Rolling deceleration a (constant, opposing the motion): |v| drops by a·dt each step, and a
 * ball slower than `stopSpeed` stops (so tables settle in finite time).
 */
function roll(bodies: Body[], dt: number): void {
  const a = POOL_PHYSICS.rollingDeceleration;
  for (const b of bodies) {
    if (b.pocketed) continue;
    const speed = Math.hypot(b.vx, b.vy);
    if (speed === 0) continue;
    const next = speed - a * dt;
    if (next < POOL_PHYSICS.stopSpeed) {
      b.vx = 0;
      b.vy = 0;
    } else {
      b.vx *= next / speed;
      b.vy *= next / speed;
    }
  }
}

/** True when every ball on the table is at rest. */
export function isSettled(state: TableState): boolean {
  return state.balls.every((b) => b.pocketed || (b.velocity.x === 0 && b.velocity.y === 0));
}

/**
 * One step of the table with `options.method` (default: the state's). Pure: the input state is
 * not changed. RangeError for a negative or non-finite dt or a bad method.
 */
export function stepTable(
  state: TableState,
  dt: number = state.dt,
  options: TableStepOptions = { method: state.method, substeps: state.substeps },
): PoolResult {
  positive('dt', dt, true);
  const method = checkMethod(options.method);
  const substeps = integerIn('substeps', options.substeps ?? state.substeps, 1, MAX_SUBSTEPS);
  if (dt === 0) return { state, events: [] };
  const bodies = toBodies(state.balls);
  const ctx: StepContext = {
    table: state.table,
    events: [],
    escapes: state.escapes,
    potted: state.potted,
    time0: state.time,
  };
  const sweeps: SweepCapsule[] = [];
  for (const b of bodies) {
    if (!b.pocketed && (b.vx !== 0 || b.vy !== 0)) {
      sweeps.push({
        from: { x: b.px, y: b.py },
        to: { x: b.px + b.vx * dt, y: b.py + b.vy * dt },
        radius: b.r,
      });
    }
  }
  let capped = false;
  if (method === 'swept') capped = sweptTableStep(ctx, bodies, dt);
  else discreteTableStep(ctx, bodies, dt, method, substeps);
  roll(bodies, dt);
  let next: TableState = {
    ...state,
    balls: fromBodies(bodies),
    time: state.time + dt,
    steps: state.steps + 1,
    escapes: ctx.escapes,
    potted: ctx.potted,
    cappedSteps: state.cappedSteps + (capped ? 1 : 0),
    lastSweeps: sweeps,
  };
  if (state.phase === 'rolling' && isSettled(next)) {
    const cue = next.balls.find((b) => b.id === 0);
    const scratch = cue === undefined || cue.pocketed;
    ctx.events.push({
      type: 'settled',
      scratch,
      pottedThisShot: ctx.events.filter((e) => e.type === 'pocket' && e.id !== 0).length,
    });
    next = scratch ? returnCueBall(next) : { ...next, phase: 'aiming' };
  }
  return { state: next, events: ctx.events };
}

/** Why a ball cannot be placed at `to`, or null when it can (touching is allowed). */
export function placementProblem(state: TableState, id: number, to: Vec2): string | null {
  const ball = state.balls.find((b) => b.id === id);
  if (!ball) return `there is no ball ${id}`;
  if (!Number.isFinite(to.x) || !Number.isFinite(to.y)) return 'that point is not a number';
  if (!insideArea(state.table, to)) return 'that is off the table';
  const r = ball.radius;
  for (const c of state.table.cushions) {
    if (distanceToSegment(to, c) < r) return 'it would overlap a cushion';
  }
  for (const other of state.balls) {
    if (other.id === id || other.pocketed) continue;
    const d = Math.hypot(other.position.x - to.x, other.position.y - to.y);
    if (d < r + other.radius) {
      return other.id === 0 ? 'it would overlap the cue ball' : `it would overlap ball ${other.id}`;
    }
  }
  return null;
}

/** After a scratch: the cue ball back on the table, at the head spot or the nearest free spot. */
function returnCueBall(state: TableState): TableState {
  const cue = state.balls.find((b) => b.id === 0);
  if (!cue) return { ...state, phase: 'aiming' };
  const r = cue.radius;
  const head = state.table.headSpot;
  const probe = { ...state, balls: state.balls.filter((b) => b.id !== 0) };
  let spot = head;
  search: for (let ring = 0; ring < 40; ring++) {
    for (let k = 0; k < Math.max(1, ring * 6); k++) {
      const a = (k / Math.max(1, ring * 6)) * 2 * Math.PI;
      const p = { x: head.x + ring * 2 * r * cosDet(a), y: head.y + ring * 2 * r * sinDet(a) };
      if (placementProblem({ ...probe, balls: [...probe.balls, cue] }, 0, p) === null) {
        spot = p;
        break search;
      }
    }
  }
  const balls = state.balls.map((b) =>
    b.id === 0
      ? {
          ...b,
          position: spot,
          velocity: { x: 0, y: 0 },
          pocketed: false,
          pocket: null,
          escaped: false,
        }
      : b,
  );
  return { ...state, balls, phase: 'ballInHand' };
}

export type PoolAction =
  | Readonly<{ type: 'shoot'; velocity: Vec2 }>
  | Readonly<{ type: 'placeBall'; id: number; to: Vec2 }>
  | Readonly<{ type: 'rerack' }>
  | Readonly<{ type: 'setMethod'; method: Method; substeps?: number }>;

/**
 * One user action. A shot needs the balls at rest and the cue ball on the table. Placing a ball
 * (a drag, or ball in hand) stops it and is refused where it would overlap a ball or a cushion
 * or be off the table. Re-rack starts a fresh rack with the same method.
 */
export function applyPoolAction(state: TableState, action: PoolAction): PoolResult {
  switch (action.type) {
    case 'shoot': {
      const v = action.velocity;
      if (!Number.isFinite(v.x) || !Number.isFinite(v.y)) {
        return { state, events: [{ type: 'refused', reason: 'the shot is not a number' }] };
      }
      const speed = Math.hypot(v.x, v.y);
      if (speed > MAX_TABLE_SPEED) {
        return { state, events: [{ type: 'refused', reason: 'that shot is too fast' }] };
      }
      if (speed === 0) return { state, events: [] };
      if (state.phase === 'rolling') {
        return { state, events: [{ type: 'refused', reason: 'wait until the balls stop' }] };
      }
      const cue = state.balls.find((b) => b.id === 0);
      if (!cue || cue.pocketed) {
        return { state, events: [{ type: 'refused', reason: 'the cue ball is not on the table' }] };
      }
      const balls = state.balls.map((b) => (b.id === 0 ? { ...b, velocity: v } : b));
      return {
        state: { ...state, balls, phase: 'rolling', shots: state.shots + 1 },
        events: [{ type: 'shot', velocity: v }],
      };
    }
    case 'placeBall': {
      const problem = placementProblem(state, action.id, action.to);
      const ball = state.balls.find((b) => b.id === action.id);
      if (problem !== null || !ball) {
        return { state, events: [{ type: 'refused', reason: problem ?? 'no such ball' }] };
      }
      if (ball.pocketed) {
        return { state, events: [{ type: 'refused', reason: 'that ball is in a pocket' }] };
      }
      const balls = state.balls.map((b) =>
        b.id === action.id ? { ...b, position: action.to, velocity: { x: 0, y: 0 } } : b,
      );
      const next = { ...state, balls };
      const phase = next.phase === 'rolling' && isSettled(next) ? 'aiming' : next.phase;
      return { state: { ...next, phase }, events: [] };
    }
    case 'rerack': {
      const fresh = rackBreak({
        method: state.method,
        substeps: state.substeps,
        dt: state.dt,
        seed: state.racks + 1,
      });
      return { state: { ...fresh, racks: state.racks + 1 }, events: [] };
    }
    case 'setMethod': {
      const method = checkMethod(action.method);
      const substeps =
        action.substeps === undefined
          ? state.substeps
          : integerIn('substeps', action.substeps, 1, MAX_SUBSTEPS);
      return { state: { ...state, method, substeps }, events: [] };
    }
  }
}

/**
 * The deepest overlap now, in metres: max over ball pairs of (rA + rB − distance) and over
 * balls and cushions of (r − distance); ≤ 0 means nothing overlaps.
 */
export function maxOverlap(state: TableState): number {
  let worst = -Infinity;
  const live = state.balls.filter((b) => !b.pocketed);
  for (let i = 0; i < live.length; i++) {
    const a = live[i] as PoolBall;
    for (const c of state.table.cushions) {
      worst = Math.max(worst, a.radius - distanceToSegment(a.position, c));
    }
    for (let j = i + 1; j < live.length; j++) {
      const b = live[j] as PoolBall;
      const d = Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y);
      worst = Math.max(worst, a.radius + b.radius - d);
    }
  }
  return worst;
}

/** Total kinetic energy per unit mass, ½Σ|v|² (all balls have the same mass). */
export function kineticEnergy(state: TableState): number {
  let e = 0;
  for (const b of state.balls) {
    if (!b.pocketed) e += 0.5 * (b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y);
  }
  return e;
}

/** The JSON snapshot `window.ricochet.state()` returns for the table. */
export function poolSnapshot(state: TableState, paused: boolean) {
  return {
    scene: 'pool' as const,
    paused,
    phase: state.phase,
    time: state.time,
    steps: state.steps,
    shots: state.shots,
    potted: state.potted,
    racks: state.racks,
    escapes: state.escapes,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    settled: isSettled(state),
    balls: state.balls,
    walls: state.table.cushions,
    pockets: state.table.pockets.map((p) => ({
      index: p.index,
      name: p.name,
      mouth: p.mouth,
      center: p.center,
    })),
    table: { length: state.table.dimensions.length, width: state.table.dimensions.width },
  };
}
