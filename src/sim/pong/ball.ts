/**
 * The ball's motion for one step among the two boundary walls and the two paddles.
 *
 * The correct path (no bug switches) is continuous: the earliest time of impact over the walls
 * (sweepCircleSegment) and the paddles (sweepCircleAabb, in each paddle's moving frame), move
 * there, respond, repeat with the time left. So no speed lets the ball pass a paddle.
 *
 * With any classic-bug switch on, the ball takes the worksheet's discrete path instead (move by
 * v·dt, then test overlaps where it landed), and each switch removes one safeguard from it; see
 * BUG_INFO in config.ts for what each one breaks.
 */
import {
  type Aabb,
  type Ball,
  type Hit,
  type Segment,
  type Vec2,
  closestPointOnAabb,
  closestPointOnSegment,
  cosDet,
  sinDet,
  reflect,
  sweepCircleAabb,
  sweepCircleSegment,
} from '../../physics';
import { type PongConfig, hasBugs } from './config';
import {
  type Contact,
  type Side,
  type StepTrace,
  type WallName,
  fieldWalls,
  paddleCenterY,
  sideSign,
} from './state';

export type BallStep = Readonly<{ ball: Ball; trace: StepTrace }>;

/** The paddles for one step: boxes at the start of the step and their vertical velocities. */
export type PaddlesInMotion = Readonly<{
  start: readonly [Aabb, Aabb];
  velocity: readonly [number, number];
}>;

const SIDES: readonly [Side, Side] = ['left', 'right'];
const WALL_NAMES: readonly WallName[] = ['top', 'bottom'];

function translateBox(box: Aabb, dy: number): Aabb {
  return { min: { x: box.min.x, y: box.min.y + dy }, max: { x: box.max.x, y: box.max.y + dy } };
}

function speedOf(v: Vec2): number {
  return Math.hypot(v.x, v.y);
}

/** v scaled down to at most `max` in length (unchanged if already shorter). */
function capSpeed(v: Vec2, max: number): Vec2 {
  const s = speedOf(v);
  return s > max ? { x: (v.x * max) / s, y: (v.y * max) / s } : v;
}

/**
 * The return off a paddle's front, set by where the ball meets it (classic Pong):
 *   offset = clamp((ball.y − paddle.y) / (paddleHeight/2 + r), −1, 1)
 *   θ      = offset · maxBounceAngle
 *   s'     = min(|v| + speedUpPerHit, maxSpeed)
 *   v'     = s' · (sign · cos θ, sin θ)
 * where sign = +1 for the left paddle (the field is toward +x) and −1 for the right. A hit at the
 * paddle's centre goes back flat; one at its ends leaves at ±maxBounceAngle; nothing about the
 * incoming angle is kept, so the player, not the reflection, decides the angle. (sinDet/cosDet:
 * the same last bit in node and every browser, so replays match.)
 */
export function paddleReturnVelocity(
  config: PongConfig,
  side: Side,
  ballY: number,
  paddleY: number,
  incoming: Vec2,
): Vec2 {
  const reach = config.paddleHeight / 2 + config.ballRadius;
  const offset = Math.max(-1, Math.min(1, (ballY - paddleY) / reach));
  const theta = offset * config.maxBounceAngle;
  const s = Math.min(speedOf(incoming) + config.speedUpPerHit, config.maxSpeed);
  return { x: sideSign(side) * s * cosDet(theta), y: s * sinDet(theta) };
}

/** Moves the ball by one step with the rule path the config selects. */
export function moveBall(
  config: PongConfig,
  ball: Ball,
  paddles: PaddlesInMotion,
  dt: number,
): BallStep {
  return hasBugs(config)
    ? moveBallDiscrete(config, ball, paddles, dt)
    : moveBallSwept(config, ball, paddles, dt);
}

type Candidate = Readonly<{
  hit: Hit;
  kind: 'wall' | 'paddle';
  wall?: WallName;
  side?: Side;
  /** The contact point in the world (a paddle's moves during the step). */
  point: Vec2;
}>;

/**
 * The continuous path. Time τ ∈ [0, 1] is the fraction of the step done. Each round sweeps the
 * ball over what is left against each wall, and against each paddle in that paddle's own frame
 * (relative motion m_ball − m_paddle against the box where it is at τ), so a moving paddle is hit
 * exactly when it meets the ball. The response:
 * - wall: v' = reflect(v, n) = v + 2·proj(−v, n) (the worksheet's formula, restitution 1);
 * - paddle front (n has a component toward the field and the ball heads for the goal): the
 *   hit-position return above, with its speed-up;
 * - paddle end or corner otherwise: reflect the velocity relative to the paddle,
 *   v' = v_p + reflect(v − v_p, n), so a moving paddle end bats the ball away from itself.
 * The speed is capped at maxSpeed after every paddle contact. After `maxBounces` contacts the
 * ball waits at its last contact for the rest of the step (never seen in play: a paddle may not
 * close the gap between its end and a wall while the ball is in it, so it is never squeezed).
 */
export function moveBallSwept(
  config: PongConfig,
  ball: Ball,
  paddles: PaddlesInMotion,
  dt: number,
  options: Readonly<{ walls?: boolean }> = {},
): BallStep {
  const walls = fieldWalls(config);
  // walls: false leaves the top and bottom to someone else (the student's boundary, student.ts).
  const wallNames = options.walls === false ? [] : WALL_NAMES;
  const r = ball.radius;
  let pos = ball.position;
  let vel = ball.velocity;
  let tau = 0;
  const path: Vec2[] = [pos];
  const contacts: Contact[] = [];
  while (contacts.length < config.maxBounces) {
    const rem = 1 - tau;
    if (!(rem > 0)) break;
    const circle = { center: pos, radius: r };
    const motion = { x: vel.x * dt * rem, y: vel.y * dt * rem };
    let best: Candidate | null = null;
    for (const name of wallNames) {
      const hit = sweepCircleSegment(circle, motion, walls[name]);
      if (hit !== null && (best === null || hit.t < best.hit.t)) {
        best = { hit, kind: 'wall', wall: name, point: hit.point };
      }
    }
    for (let i = 0; i < 2; i++) {
      const vp = paddles.velocity[i]!;
      const box = translateBox(paddles.start[i]!, vp * dt * tau);
      const paddleMotion = vp * dt * rem;
      const rel = { x: motion.x, y: motion.y - paddleMotion };
      const hit = sweepCircleAabb(circle, rel, box);
      if (hit !== null && (best === null || hit.t < best.hit.t)) {
        const point = { x: hit.point.x, y: hit.point.y + paddleMotion * hit.t };
        best = { hit, kind: 'paddle', side: SIDES[i]!, point };
      }
    }
    if (best === null) {
      pos = { x: pos.x + motion.x, y: pos.y + motion.y };
      break;
    }
    const t = best.hit.t;
    pos = { x: pos.x + motion.x * t, y: pos.y + motion.y * t };
    tau += rem * t;
    const n = best.hit.normal;
    const before = vel;
    if (best.kind === 'wall') {
      const speed = -(vel.x * n.x + vel.y * n.y);
      vel = reflect(vel, n);
      contacts.push({
        kind: 'wall',
        target: best.wall!,
        center: pos,
        point: best.point,
        normal: n,
        speed,
        t: tau,
        velocityBefore: before,
        velocityAfter: vel,
      });
    } else {
      const side = best.side!;
      const i = side === 'left' ? 0 : 1;
      const vp = { x: 0, y: paddles.velocity[i]! };
      const paddleY = paddleCenterY(paddles.start[i]!) + vp.y * dt * tau;
      const relV = { x: vel.x - vp.x, y: vel.y - vp.y };
      const speed = -(relV.x * n.x + relV.y * n.y);
      const sign = sideSign(side);
      let face: 'front' | 'edge' = 'edge';
      let next: Vec2 | null = null;
      if (n.x * sign > 0 && vel.x * sign < 0) {
        const front = paddleReturnVelocity(config, side, pos.y, paddleY, vel);
        // Keep it only if it leaves the paddle (a fast paddle end could still be catching up).
        if ((front.x - vp.x) * n.x + (front.y - vp.y) * n.y > 0) {
          next = front;
          face = 'front';
        }
      }
      if (next === null) {
        const out = reflect(relV, n);
        next = capSpeed({ x: out.x + vp.x, y: out.y + vp.y }, config.maxSpeed);
      }
      vel = next;
      contacts.push({
        kind: 'paddle',
        target: side,
        center: pos,
        point: best.point,
        normal: n,
        speed,
        t: tau,
        face,
        velocityBefore: before,
        velocityAfter: vel,
      });
    }
    path.push(pos);
  }
  path.push(pos);
  return {
    ball: { position: pos, velocity: vel, radius: r },
    trace: { method: 'swept', from: ball.position, to: pos, path, contacts },
  };
}

/** Closest point and unit normal (toward the centre) for a circle overlapping a box, or null. */
function boxContact(p: Vec2, r: number, box: Aabb): { point: Vec2; normal: Vec2 } | null {
  const q = closestPointOnAabb(p, box);
  const ox = p.x - q.x;
  const oy = p.y - q.y;
  const dist = Math.hypot(ox, oy);
  if (dist > r) return null;
  if (dist > 0) return { point: q, normal: { x: ox / dist, y: oy / dist } };
  // The centre is inside: the face of least penetration (as sweepCircleAabb does at t = 0).
  const left = p.x - box.min.x;
  const right = box.max.x - p.x;
  const bottom = p.y - box.min.y;
  const top = box.max.y - p.y;
  const least = Math.min(left, right, bottom, top);
  if (least === left) return { point: { x: box.min.x, y: p.y }, normal: { x: -1, y: 0 } };
  if (least === right) return { point: { x: box.max.x, y: p.y }, normal: { x: 1, y: 0 } };
  if (least === bottom) return { point: { x: p.x, y: box.min.y }, normal: { x: 0, y: -1 } };
  return { point: { x: p.x, y: box.max.y }, normal: { x: 0, y: 1 } };
}

/** Closest point and unit normal (toward the centre) for a circle overlapping a wall, or null. */
function wallContact(
  p: Vec2,
  r: number,
  wall: Segment,
  inward: Vec2,
): { point: Vec2; normal: Vec2 } | null {
  const q = closestPointOnSegment(p, wall);
  const ox = p.x - q.x;
  const oy = p.y - q.y;
  const dist = Math.hypot(ox, oy);
  // A boundary is the edge of the field: a centre past it still counts (it is "beyond the wall").
  const beyond = (p.x - q.x) * inward.x + (p.y - q.y) * inward.y < 0;
  if (dist > r && !beyond) return null;
  if (dist > 0 && !beyond) return { point: q, normal: { x: ox / dist, y: oy / dist } };
  return { point: q, normal: inward };
}

/**
 * The worksheet's discrete path, for the classic-bugs panel. One step:
 *   move-then-check (default):  p += v·dt, then check at p
 *   check-then-move (bug):      check at p, then p += v·dt unchecked
 * The check, for each wall then each paddle (at its end-of-step position) the ball overlaps:
 *   bounce if approaching (v·n < 0), or always with noApproachCheck (bug);
 *   then push the centre out to q + r·n (just touching), unless noPositionCorrection (bug).
 * The bounce: walls reflect(v, n); a paddle's front (n toward the field) turns the ball round
 * with the hit-position return, but using the naive "reverse vx" — v' takes the direction
 * −sign(vₓ) — so a ball flipped while already leaving is sent back in; other paddle contacts
 * reflect(v, n). Approach is judged on the ball's own velocity (the worksheet's paddles are
 * kinematic and their motion is ignored).
 */
export function moveBallDiscrete(
  config: PongConfig,
  ball: Ball,
  paddles: PaddlesInMotion,
  dt: number,
): BallStep {
  const { bugs } = config;
  const r = ball.radius;
  const walls = fieldWalls(config);
  const inward: Readonly<Record<WallName, Vec2>> = { top: { x: 0, y: -1 }, bottom: { x: 0, y: 1 } };
  const boxes = [
    translateBox(paddles.start[0], paddles.velocity[0] * dt),
    translateBox(paddles.start[1], paddles.velocity[1] * dt),
  ] as const;
  let pos = ball.position;
  let vel = ball.velocity;
  const contacts: Contact[] = [];

  const check = (t: number): void => {
    for (const name of WALL_NAMES) {
      const c = wallContact(pos, r, walls[name], inward[name]);
      if (c === null) continue;
      const vn = vel.x * c.normal.x + vel.y * c.normal.y;
      if (vn < 0 || bugs.noApproachCheck) {
        const before = vel;
        vel = reflect(vel, c.normal);
        contacts.push({
          kind: 'wall',
          target: name,
          center: pos,
          point: c.point,
          normal: c.normal,
          speed: Math.abs(vn),
          t,
          velocityBefore: before,
          velocityAfter: vel,
        });
      }
      if (!bugs.noPositionCorrection) {
        pos = { x: c.point.x + c.normal.x * r, y: c.point.y + c.normal.y * r };
      }
    }
    for (let i = 0; i < 2; i++) {
      const side = SIDES[i]!;
      const box = boxes[i]!;
      const c = boxContact(pos, r, box);
      if (c === null) continue;
      const n = c.normal;
      const vn = vel.x * n.x + vel.y * n.y;
      if (vn < 0 || bugs.noApproachCheck) {
        const before = vel;
        const sign = sideSign(side);
        let face: 'front' | 'edge' = 'edge';
        if (n.x * sign > 0 && vel.x * sign < 0) {
          // Approaching the front: the hit-position return, which reverses vx.
          vel = paddleReturnVelocity(config, side, pos.y, paddleCenterY(box), vel);
          face = 'front';
        } else {
          // Anything else — including a front contact while already leaving — reflects:
          // this is the naive "vx = −vx" that sends a leaving ball back in.
          vel = reflect(vel, n);
        }
        contacts.push({
          kind: 'paddle',
          target: side,
          center: pos,
          point: c.point,
          normal: n,
          speed: Math.abs(vn),
          t,
          face,
          velocityBefore: before,
          velocityAfter: vel,
        });
      }
      if (!bugs.noPositionCorrection) {
        pos = { x: c.point.x + n.x * r, y: c.point.y + n.y * r };
      }
    }
  };

  const from = pos;
  if (bugs.checkBeforeMove) {
    check(0);
    pos = { x: pos.x + vel.x * dt, y: pos.y + vel.y * dt };
  } else {
    pos = { x: pos.x + vel.x * dt, y: pos.y + vel.y * dt };
    check(1);
  }
  return {
    ball: { position: pos, velocity: vel, radius: r },
    trace: {
      method: 'discrete',
      from,
      to: pos,
      path: [from, ...contacts.map((c) => c.center), pos],
      contacts,
    },
  };
}
