/**
 * One step of the table: the balls move and collide by src/physics's advanceBalls (the same
 * multi-ball step the lab measures), with the table's cushions as walls (a WallIndex built once
 * per table) and the playing area's edges as sensors: a centre crossing a pocket mouth drops into
 * that pocket; one crossing a cushion's nose has tunnelled and escaped (counted, never hidden).
 * Rolling deceleration is applied after the collisions, once per step. `state.rules` (rules.ts)
 * switch rolling and pockets off and set the two restitutions (the lab's closed e = 1 break).
 */
import {
  type Ball,
  type BallHit,
  type BallsOptions,
  type Method,
  type Capture,
  type FlatBallsResult,
  type Segment,
  type Vec2,
  type WallIndex,
  advanceBallsFlat,
  createWallIndex,
  gainsEnergy,
  hypot,
  measuredRestitution,
} from '../../physics';
import type { SweepCapsule } from '../worksheet';
import { checkMethod, integerIn, positive } from './checks';
import { isSettled } from './diagnostics';
import { POOL_PHYSICS } from './model';
import { MAX_SUBSTEPS } from './rack';
import { returnCueBall } from './actions';
import { withBall, withState } from './records';
import { DEFAULT_TABLE_RULES, type TableRules, tableWalls } from './rules';
import type { TableGeometry } from './table';
import type {
  PoolBall,
  PoolContact,
  PoolEvent,
  PoolResult,
  TableState,
  TableStepOptions,
} from './types';

type Prepared = { walls: WallIndex; sensors: Segment[] };

/**
 * A table's walls under its rules (tableWalls: the cushions, plus the mouths when the pockets
 * are closed) as a WallIndex, and its area's edges as sensors; built once per table and rules.
 */
const prepared = new WeakMap<TableGeometry, { open?: Prepared; closed?: Prepared }>();

function prepare(table: TableGeometry, rules: TableRules): Prepared {
  let slot = prepared.get(table);
  if (slot === undefined) {
    slot = {};
    prepared.set(table, slot);
  }
  const key = rules.pockets ? 'open' : 'closed';
  let p = slot[key];
  if (p === undefined) {
    // The area is counter-clockwise: inside is the left of each edge, which a sensor's
    // left-to-right crossing leaves.
    p = {
      walls: createWallIndex(tableWalls(table, rules)),
      sensors: table.area.map((e) => ({ a: e.a, b: e.b })),
    };
    slot[key] = p;
  }
  return p;
}

/** stepTable's balls still on the table, refilled every step. */
const liveScratch: PoolBall[] = [];

/** The last step's options for advanceBalls, kept while the table's settings stay the same. */
let lastOptions: BallsOptions | null = null;

/** advanceBalls' options for a step: the same read-only object as long as nothing changes. */
function ballsOptions(
  method: Method,
  substeps: number,
  rules: TableRules,
  sensors: readonly Segment[],
): BallsOptions {
  const o = lastOptions;
  if (
    o !== null &&
    o.method === method &&
    o.substeps === substeps &&
    o.restitution === rules.cushionRestitution &&
    o.ballRestitution === rules.ballRestitution &&
    o.sensors === sensors
  ) {
    return o;
  }
  lastOptions = {
    method,
    substeps,
    restitution: rules.cushionRestitution,
    ballRestitution: rules.ballRestitution,
    maxEvents: POOL_PHYSICS.maxEventsPerStep,
    sensors,
  };
  return lastOptions;
}

/** |v| (hypot: Math.hypot's bits, without its call's garbage). */
const speed = (v: Vec2) => hypot(v.x, v.y);

/**
 * A contact event from advanceBalls' hit (live: the table's balls it was given; `rules`
 * the restitutions it was given, reported on a graze, where no ratio can be measured).
 */
function contactOf(
  hit: BallHit,
  live: readonly PoolBall[],
  time0: number,
  rules: TableRules,
): PoolContact {
  const n = hit.normal;
  const sq = (v: Vec2) => v.x * v.x + v.y * v.y;
  if (hit.kind === 'wall') {
    const vn = hit.before.x * n.x + hit.before.y * n.y;
    const vn1 = hit.after.x * n.x + hit.after.y * n.y;
    return {
      type: 'contact',
      kind: 'cushion',
      time: time0 + hit.time,
      a: live[hit.ball]!.id,
      b: hit.index,
      point: hit.point,
      normal: n,
      speedIn: -vn,
      speedOut: vn1,
      restitution: measuredRestitution(vn, vn1, speed(hit.before), rules.cushionRestitution),
      addsEnergy: gainsEnergy(sq(hit.before), sq(hit.after)),
    };
  }
  const ob = hit.otherBefore!;
  const oa = hit.otherAfter!;
  const w = { x: hit.before.x - ob.x, y: hit.before.y - ob.y };
  const u = w.x * n.x + w.y * n.y;
  const u1 = (hit.after.x - oa.x) * n.x + (hit.after.y - oa.y) * n.y;
  return {
    type: 'contact',
    kind: 'ball',
    time: time0 + hit.time,
    a: live[hit.ball]!.id,
    b: live[hit.index]!.id,
    point: hit.point,
    normal: n,
    speedIn: -u,
    speedOut: u1,
    restitution: measuredRestitution(u, u1, speed(w), rules.ballRestitution),
    addsEnergy: gainsEnergy(sq(hit.before) + sq(ob), sq(hit.after) + sq(oa)),
  };
}

/**
 * Rolling deceleration a (constant, opposing the motion): |v| drops by a·dt each step, and a
 * ball slower than `stopSpeed` stops (so tables settle in finite time). `v` is the velocity
 * after the collisions; a zero one is returned as it is.
 */
function roll(v: Vec2, dt: number): Vec2 {
  const s = speed(v);
  if (s === 0) return v;
  const next = s - POOL_PHYSICS.rollingDeceleration * dt;
  if (next < POOL_PHYSICS.stopSpeed) return { x: 0, y: 0 };
  return { x: (v.x * next) / s, y: (v.y * next) / s };
}

/** (x, y) as `was` itself when its bits are the same (Object.is: −0 stays −0), else a new vector. */
function sameOr(was: Vec2, x: number, y: number): Vec2 {
  return Object.is(was.x, x) && Object.is(was.y, y) ? was : { x, y };
}

/**
 * Ball b after the step, ball i of the flat result `r` (its position and velocity after the
 * collisions), rolled. A position or velocity whose bits are unchanged is b's own object, and a
 * ball at rest and untouched is b itself (roll keeps a zero velocity): the state keeps the same
 * read-only objects, and a moving ball costs only its new ball, position and velocity.
 */
function movedBall(
  b: PoolBall,
  r: FlatBallsResult,
  i: number,
  rules: TableRules,
  dt: number,
): PoolBall {
  const p = r.positions;
  const v = r.velocities;
  const position = sameOr(b.position, p[2 * i]!, p[2 * i + 1]!);
  const after = sameOr(b.velocity, v[2 * i]!, v[2 * i + 1]!);
  const velocity = rules.rolling ? roll(after, dt) : after;
  if (position === b.position && velocity === b.velocity && b.pocket === null && !b.escaped) {
    return b;
  }
  return {
    id: b.id,
    position,
    velocity,
    radius: b.radius,
    pocketed: false,
    pocket: null,
    escaped: false,
  };
}

/**
 * One step of the table with `options.method` (default: the state's). Pure: the input state is
 * not changed. RangeError for a negative or non-finite dt or a bad method. A 'swept' step that
 * reaches POOL_PHYSICS.maxEventsPerStep contacts stops there (the balls wait), emits 'capped'
 * with the time it could not simulate, and adds that to `lostTime`.
 */
export function stepTable(
  state: TableState,
  dt: number = state.dt,
  options?: TableStepOptions,
): PoolResult {
  positive('dt', dt, true);
  // Without options, the state's method and substeps (read here: no object is made for them).
  const method = checkMethod(options === undefined ? state.method : options.method);
  const substeps = integerIn('substeps', options?.substeps ?? state.substeps, 1, MAX_SUBSTEPS);
  if (dt === 0) return { state, events: [] };
  const rules = state.rules ?? DEFAULT_TABLE_RULES; // a state from before rules existed
  const { walls, sensors } = prepare(state.table, rules);
  // Loops, not filter and map: a callback closing over this step's variables makes a context
  // and a closure every step, and in a break the table's own objects are its garbage. `live`
  // is scratch, read only within this step (steps never overlap), so it is one array reused.
  const live = liveScratch;
  live.length = 0;
  for (let i = 0; i < state.balls.length; i++) {
    const b = state.balls[i]!;
    if (!b.pocketed) live.push(b);
  }
  const result = advanceBallsFlat(
    live as readonly Ball[],
    walls,
    dt,
    ballsOptions(method, substeps, rules, sensors),
  );
  const moved: PoolBall[] = [];
  const sweeps: SweepCapsule[] = [];
  for (let i = 0; i < live.length; i++) {
    const b = live[i]!;
    const m = movedBall(b, result, i, rules, dt);
    moved.push(m);
    if (b.velocity.x !== 0 || b.velocity.y !== 0) sweeps.push(sweepOf(b, m, dt));
  }
  let escapes = state.escapes;
  let potted = state.potted;
  let events: PoolEvent[] = [];
  for (let i = 0; i < result.hits.length; i++) {
    events.push(contactOf(result.hits[i]!, live, state.time, rules));
  }
  if (result.captured.length > 0) {
    // Loops into a literal array: a map() of no hits makes an array of another element kind
    // than one of some, and the push below then met two shapes of array.
    const timed: { time: number; event: PoolEvent }[] = [];
    for (let k = 0; k < result.hits.length; k++) {
      timed.push({ time: result.hits[k]!.time, event: events[k]! });
    }
    for (let k = 0; k < result.captured.length; k++) {
      const c = result.captured[k]!;
      const event = capture(state.table, rules, moved, c, state.time);
      // Counted from the ball, not the event: balls have one shape, the events several.
      const dropped = moved[c.ball]!;
      if (dropped.escaped) escapes++;
      else if (dropped.id !== 0) potted++;
      timed.push({ time: c.time, event });
    }
    // In time order; at equal times, as listed (contacts, then drops). Array sort is stable.
    timed.sort((x, y) => x.time - y.time);
    events = timed.map((t) => t.event);
  }
  let balls = moved;
  if (live.length < state.balls.length) {
    balls = [];
    for (let i = 0, k = 0; i < state.balls.length; i++) {
      const b = state.balls[i]!;
      balls.push(b.pocketed ? b : moved[k++]!);
    }
  }
  if (result.capped) {
    events.push({
      type: 'capped',
      time: state.time + dt - result.timeLeft,
      timeLeft: result.timeLeft,
    });
  }
  // Every field written out, in TableState's order (rackBreak's): a spread of `state` took a
  // third of the table's own time in a break (states come from several builders, so the copy
  // met several shapes), and this keeps one shape for every stepped state.
  let next: TableState = {
    table: state.table,
    rules: state.rules,
    balls,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    time: state.time + dt,
    steps: state.steps + 1,
    shots: state.shots,
    potted,
    racks: state.racks,
    escapes,
    cappedSteps: state.cappedSteps + (result.capped ? 1 : 0),
    lostTime: (state.lostTime ?? 0) + result.timeLeft,
    phase: state.phase,
    lastSweeps: sweeps,
  };
  if (state.phase === 'rolling' && isSettled(next)) {
    const scratch = !cueOnTable(next.balls);
    // This step's object balls potted (counted above, without reading its events' shapes).
    events.push({ type: 'settled', scratch, pottedThisShot: potted - state.potted });
    next = scratch ? returnCueBall(next) : withState(next, { phase: 'aiming' });
  }
  return { state: next, events };
}

/** Whether the cue ball (id 0) is among `balls` and not pocketed. */
function cueOnTable(balls: readonly PoolBall[]): boolean {
  for (let i = 0; i < balls.length; i++) {
    const b = balls[i]!;
    if (b.id === 0) return !b.pocketed;
  }
  return false;
}

/**
 * Ball b's straight motion over the step, p → p + v·dt. Under 'swept', 'discrete' and
 * 'pushout' a ball that met nothing ends the step there to the bit (the solver moves it by the
 * same product), so its new position object (m's) serves as the end and no vector is made for
 * it; otherwise (a contact, a pocket, 'substep''s several moves) the end is a vector of its own.
 */
function sweepOf(b: PoolBall, m: PoolBall, dt: number): SweepCapsule {
  const x = b.position.x + b.velocity.x * dt;
  const y = b.position.y + b.velocity.y * dt;
  const end = m.position;
  return {
    from: b.position,
    to: Object.is(end.x, x) && Object.is(end.y, y) ? end : { x, y },
    radius: b.radius,
  };
}

/** A captured ball: dropped into the pocket whose mouth it crossed, or escaped through a cushion. */
function capture(
  table: TableGeometry,
  rules: TableRules,
  moved: PoolBall[],
  c: Capture,
  time0: number,
): PoolEvent {
  const b = moved[c.ball]!;
  const id = b.id;
  // With the pockets closed a mouth is a cushion: crossing it is tunnelling, an escape.
  const pocketIndex = rules.pockets ? (table.area[c.sensor]?.pocket ?? null) : null;
  const time = time0 + c.time;
  if (pocketIndex !== null) {
    const pocket = table.pockets[pocketIndex];
    moved[c.ball] = withBall(b, {
      position: pocket ? pocket.center : c.position,
      velocity: { x: 0, y: 0 },
      pocketed: true,
      pocket: pocketIndex,
    });
    return { type: 'pocket', id, pocket: pocketIndex, time };
  }
  moved[c.ball] = withBall(b, {
    position: c.position,
    velocity: { x: 0, y: 0 },
    pocketed: true,
    escaped: true,
  });
  return { type: 'escape', id, time };
}
