/**
 * The student-code hook: a student's `boundary` function can take over the top and
 * bottom walls, the worksheet's way (Part 2, Q3: `HandleBoundaryCollision` in FixedUpdate).
 *
 *   stepPong(state, input, dt, { student: { boundary, order: 'move-then-check' } })
 *
 * One step of the ball with a boundary:
 *   'move-then-check' (the worksheet's FixedUpdate):  move by v·dt (paddles built in), then
 *                                                     { p, v } = boundary(ball, bounds)
 *   'check-then-move' (Q3c: the check moved to the top): { p, v } = boundary(ball, bounds),
 *                                                     then move by v·dt (paddles built in)
 * `bounds` is the field: min (−width/2, −height/2), max (width/2, height/2). The paddles stay the
 * built-in swept collision, so a student's wall code cannot break them. The point is scored from
 * the position the step ends with (whatever the boundary returned, moved or not): the left player
 * scores when x > width/2 + r, the right when x < −(width/2 + r), as in rules.ts.
 *
 * What 'check-then-move' does to a correct boundary (clamp to the wall, reflect vy) — derived in
 * tests/sim/pong/student.test.ts: the step that reaches the wall ends with the ball drawn past it,
 * by up to |vy|·dt, still heading out; the next step's check pulls it back and turns it. It never
 * escapes (the check sees it before it moves again) and does not stick (vy turns once per visit).
 *
 * Pure: the boundary is called once per step in phase 'play', with plain copies of the ball.
 */
import { requireVec } from '../../physics';
import type { Vec2 } from '../../physics';
import type { PongConfig } from './config';
import { type BallStep, type PaddlesInMotion, moveBallSwept } from './ball';
import type { Contact } from './state';

export type BoundaryFn = (
  ball: { position: Vec2; velocity: Vec2; radius: number },
  bounds: { min: Vec2; max: Vec2 },
) => { position: Vec2; velocity: Vec2 };

export type UpdateOrder = 'move-then-check' | 'check-then-move';

/** A ball as the student's functions see it and return it. */
export type StudentBallValue = { position: Vec2; velocity: Vec2; radius: number };

/**
 * The student's whole FixedUpdate (Part 2, Q3c), given the step's `moveBall` (the field's move:
 * paddles built in, the top and bottom left to the boundary) and `handleBoundaryCollision` (the
 * boundary in use); it returns the ball after the step.
 */
export type FixedUpdateFn = (
  ball: StudentBallValue,
  bounds: { min: Vec2; max: Vec2 },
  dt: number,
  moveBall: (ball: StudentBallValue, dt: number) => StudentBallValue,
  handleBoundaryCollision: (
    ball: StudentBallValue,
    bounds: { min: Vec2; max: Vec2 },
  ) => StudentBallValue,
) => unknown;

export type StudentPongHooks = Readonly<{
  boundary?: BoundaryFn;
  order?: UpdateOrder;
  /** With a boundary: the step is this FixedUpdate, whatever calls it makes (`order` unused). */
  fixedUpdate?: FixedUpdateFn;
}>;

/** The rectangle a student's boundary is given: the field, centred on the origin. */
export function studentBounds(config: PongConfig): { min: Vec2; max: Vec2 } {
  return {
    min: { x: -config.width / 2, y: -config.height / 2 },
    max: { x: config.width / 2, y: config.height / 2 },
  };
}

/**
 * Calls the student's boundary on a copy of the ball and checks what comes back: a result
 * without finite `position` and `velocity` throws a RangeError naming the bad part (the code
 * runner shows it), never a silent NaN in the game.
 */
function callBoundary(
  boundary: BoundaryFn,
  config: PongConfig,
  position: Vec2,
  velocity: Vec2,
  radius: number,
): { position: Vec2; velocity: Vec2 } {
  const out: unknown = boundary(
    { position: { ...position }, velocity: { ...velocity }, radius },
    studentBounds(config),
  );
  if (typeof out !== 'object' || out === null) {
    throw new RangeError(
      `boundary(ball, bounds) must return { position, velocity } (got ${String(out)})`,
    );
  }
  const o = out as { position?: unknown; velocity?: unknown };
  const p = requireVec('boundary(ball, bounds).position', o.position);
  const v = requireVec('boundary(ball, bounds).velocity', o.velocity);
  return { position: { x: p.x, y: p.y }, velocity: { x: v.x, y: v.y } };
}

/**
 * A wall contact for the events and the overlay when the boundary turned vy round (its sign
 * changed toward the field): the wall on the side the ball is, the point straight above or below
 * the centre on the wall line, the inward normal, the approach speed |vy| before.
 */
function boundaryContact(
  config: PongConfig,
  pos: Vec2,
  before: Vec2,
  after: Vec2,
  t: number,
): Contact | null {
  const top = before.y > 0 && after.y <= 0 && pos.y > 0;
  const bottom = before.y < 0 && after.y >= 0 && pos.y < 0;
  if (!top && !bottom) return null;
  const h = config.height / 2;
  return {
    kind: 'wall',
    target: top ? 'top' : 'bottom',
    center: pos,
    point: { x: pos.x, y: top ? h : -h },
    normal: { x: 0, y: top ? -1 : 1 },
    speed: Math.abs(before.y),
    t,
    velocityBefore: before,
    velocityAfter: after,
  };
}

/** One step of the ball with the student's boundary in charge of the top and bottom walls. */
export function moveBallStudent(
  config: PongConfig,
  ball: Readonly<{ position: Vec2; velocity: Vec2; radius: number }>,
  paddles: PaddlesInMotion,
  dt: number,
  boundary: BoundaryFn,
  order: UpdateOrder = 'move-then-check',
): BallStep {
  const r = ball.radius;
  if (order === 'check-then-move') {
    const checked = callBoundary(boundary, config, ball.position, ball.velocity, r);
    const contact = boundaryContact(config, checked.position, ball.velocity, checked.velocity, 0);
    const moved = moveBallSwept(
      config,
      { position: checked.position, velocity: checked.velocity, radius: r },
      paddles,
      dt,
      { walls: false },
    );
    const contacts = contact ? [contact, ...moved.trace.contacts] : moved.trace.contacts;
    return {
      ball: moved.ball,
      trace: {
        ...moved.trace,
        method: 'discrete',
        from: ball.position,
        path: [ball.position, ...moved.trace.path],
        contacts,
      },
    };
  }
  const moved = moveBallSwept(
    config,
    { position: ball.position, velocity: ball.velocity, radius: r },
    paddles,
    dt,
    { walls: false },
  );
  const v0 = moved.ball.velocity;
  const checked = callBoundary(boundary, config, moved.ball.position, v0, r);
  const contact = boundaryContact(config, checked.position, v0, checked.velocity, 1);
  return {
    ball: { position: checked.position, velocity: checked.velocity, radius: r },
    trace: {
      method: 'discrete',
      from: ball.position,
      to: checked.position,
      path: [...moved.trace.path, checked.position],
      contacts: contact ? [...moved.trace.contacts, contact] : moved.trace.contacts,
    },
  };
}

/**
 * One step of the ball by the student's FixedUpdate: whatever it calls, in whatever order and how
 * many times, is what the step does, and the ball it returns is the ball (checked as a boundary
 * result is), so the scene plays exactly what the checks judge by value. Each moveBall is the
 * swept move over the step's paddles; each handleBoundaryCollision call is the boundary, with its
 * contact when it turns the ball round.
 */
export function moveBallFixedUpdate(
  config: PongConfig,
  ball: Readonly<{ position: Vec2; velocity: Vec2; radius: number }>,
  paddles: PaddlesInMotion,
  dt: number,
  fixedUpdate: FixedUpdateFn,
  boundary: BoundaryFn,
): BallStep {
  const r = ball.radius;
  const path: Vec2[] = [ball.position];
  const contacts: Contact[] = [];
  const move = (b: StudentBallValue, stepDt: number): StudentBallValue => {
    const p = requireVec('moveBall(ball, dt): ball.position', b?.position);
    const v = requireVec('moveBall(ball, dt): ball.velocity', b?.velocity);
    const moved = moveBallSwept(config, { position: p, velocity: v, radius: r }, paddles, stepDt, {
      walls: false,
    });
    path.push(...moved.trace.path.slice(1));
    contacts.push(...moved.trace.contacts);
    return {
      position: { ...moved.ball.position },
      velocity: { ...moved.ball.velocity },
      radius: r,
    };
  };
  const check = (b: StudentBallValue): StudentBallValue => {
    const p = requireVec('handleBoundaryCollision(ball, bounds): ball.position', b?.position);
    const v = requireVec('handleBoundaryCollision(ball, bounds): ball.velocity', b?.velocity);
    const checked = callBoundary(boundary, config, p, v, r);
    const contact = boundaryContact(config, checked.position, v, checked.velocity, 1);
    if (contact) contacts.push(contact);
    path.push(checked.position);
    return { ...checked, radius: r };
  };
  const out = callBoundary(
    (b, bounds) => fixedUpdate(b, bounds, dt, move, check) as ReturnType<BoundaryFn>,
    config,
    ball.position,
    ball.velocity,
    r,
  );
  return {
    ball: { position: out.position, velocity: out.velocity, radius: r },
    trace: { method: 'discrete', from: ball.position, to: out.position, path, contacts },
  };
}
