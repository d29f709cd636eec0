/**
 * The ball's motion for one step among the two boundary walls and the two paddles.
 *
 * The correct path (no bug switches) is continuous: src/physics's one swept loop (advanceBall)
 * with the walls, and the paddles as movers met in each paddle's moving frame; it moves to the
 * earliest time of impact, responds, repeats with the time left. So no speed lets it pass.
 *
 * With any classic-bug switch on, the ball takes the worksheet's discrete path instead (move by
 * v·dt, then test overlaps where it landed), and each switch removes one safeguard from it; see
 * BUG_INFO in config.ts for what each one breaks.
 */
import {
  type Aabb,
  type Ball,
  type MoverContact,
  type Segment,
  type Vec2,
  advanceBall,
  bounce,
  closestPointOnAabb,
  closestPointOnSegment,
  cosDet,
  sinDet,
  reflect,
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

/**
 * A paddle's response to a contact (the rules in moveBallSwept's comment): the hit-position
 * return off its front while the ball heads for the goal and the return leaves the paddle,
 * else the reflection in the paddle's frame, capped at maxSpeed.
 */
function paddleResponse(
  config: PongConfig,
  side: Side,
  paddleVelocity: number,
  c: MoverContact,
): { velocity: Vec2; face: 'front' | 'edge' } {
  const vp = { x: 0, y: paddleVelocity };
  const n = c.normal;
  const vel = c.velocity;
  const sign = sideSign(side);
  if (n.x * sign > 0 && vel.x * sign < 0) {
    const front = paddleReturnVelocity(config, side, c.position.y, paddleCenterY(c.box), vel);
    // Keep it only if it leaves the paddle (a fast paddle end could still be catching up).
    if ((front.x - vp.x) * n.x + (front.y - vp.y) * n.y > 0)
      return { velocity: front, face: 'front' };
  }
  const out = reflect({ x: vel.x - vp.x, y: vel.y - vp.y }, n);
  return {
    velocity: capSpeed({ x: out.x + vp.x, y: out.y + vp.y }, config.maxSpeed),
    face: 'edge',
  };
}

/**
 * The continuous path: src/physics's one swept loop (advanceBall 'swept', the event loop every
 * swept step runs on) with the two boundary walls and the two paddles as movers, kinematic
 * boxes it meets at their exact times of impact in each paddle's own moving frame. So no speed
 * lets the ball pass a paddle. The response:
 * - wall: v' = v − 2(v·n)n (bounce with restitution 1: the worksheet's reflection);
 * - paddle front (n has a component toward the field and the ball heads for the goal): the
 *   hit-position return above, with its speed-up;
 * - paddle end or corner otherwise: reflect the velocity relative to the paddle,
 *   v' = v_p + reflect(v − v_p, n), so a moving paddle end bats the ball away from itself.
 * The speed is capped at maxSpeed after every paddle contact. After `maxBounces` contacts the
 * ball waits where it meets the next one for the rest of the step, and the trace says how long
 * (`timeLeft`; never seen in play: a paddle may not close the gap between its end and a wall
 * while the ball is in it, so it is never squeezed).
 */
export function moveBallSwept(
  config: PongConfig,
  ball: Ball,
  paddles: PaddlesInMotion,
  dt: number,
  options: Readonly<{ walls?: boolean }> = {},
): BallStep {
  const field = fieldWalls(config);
  // walls: false leaves the top and bottom to someone else (the student's boundary, student.ts).
  const wallNames = options.walls === false ? [] : WALL_NAMES;
  const walls = wallNames.map((name) => field[name]);
  // What each paddle response chose, in contact order (a wall's bounce is recomputed below).
  const faces: ('front' | 'edge')[] = [];
  const returns: Vec2[] = [];
  const movers = SIDES.map((side, i) => ({
    box: paddles.start[i]!,
    velocity: { x: 0, y: paddles.velocity[i]! },
    respond: (c: MoverContact): Vec2 => {
      const out = paddleResponse(config, side, paddles.velocity[i]!, c);
      faces.push(out.face);
      returns.push(out.velocity);
      return out.velocity;
    },
  }));
  const result = advanceBall(ball, walls, dt, {
    method: 'swept',
    maxBounces: config.maxBounces,
    movers,
  });
  // The velocity is constant between contacts: before each, the one after the last; after a
  // wall, its bounce with restitution 1 (the very operations advanceBall used), after a paddle,
  // the response it returned.
  let vel = ball.velocity;
  let paddle = 0;
  const r = ball.radius;
  const contacts: Contact[] = result.hits.map((h) => {
    const n = h.normal;
    const before = vel;
    const center = { x: h.point.x + n.x * r, y: h.point.y + n.y * r };
    if (h.kind === 'wall') {
      vel = bounce(before, n, 1);
      return {
        kind: 'wall',
        target: wallNames[h.wall]!,
        center,
        point: h.point,
        normal: n,
        speed: -(before.x * n.x + before.y * n.y),
        t: h.t,
        velocityBefore: before,
        velocityAfter: vel,
      };
    }
    const vp = paddles.velocity[h.mover]!;
    vel = returns[paddle]!;
    return {
      kind: 'paddle',
      target: SIDES[h.mover]!,
      center,
      point: h.point,
      normal: n,
      speed: -(before.x * n.x + (before.y - vp) * n.y),
      t: h.t,
      face: faces[paddle++]!,
      velocityBefore: before,
      velocityAfter: vel,
    };
  });
  const to = result.ball.position;
  return {
    ball: result.ball,
    trace: {
      method: 'swept',
      from: ball.position,
      to,
      path: [ball.position, ...contacts.map((c) => c.center), to],
      contacts,
      timeLeft: result.timeLeft,
    },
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
