/**
 * One fixed step of the worksheet scene: the built-in methods through the contract's
 * `advanceBall`, or — when the student's detection or response is given — the worksheet's own
 * Table2D.Update: move by v·dt, then ask each wall IsCollidingWith and set v = response(v).
 */
import {
  type StepHit,
  type Vec2,
  add,
  advanceBall,
  closestPointOnSegment,
  dot,
  gainsEnergy,
  length,
  measuredRestitution,
  scale,
} from '../../physics';
import { requirePositive } from '../../physics/validate';
import { bounceConstruction } from './bounce';
import { type WorksheetHooks, normalDistance, resolveHooks, usesStudentStep } from './hooks';
import {
  type Bounce,
  type ContactEvent,
  type WorksheetEvent,
  type WorksheetResult,
  type WorksheetState,
  allWalls,
} from './state';

/** A contact event and the bounce it leaves, for vi → vf at `point` with unit `normal`. */
function contact(
  state: WorksheetState,
  time: number,
  wallIndex: number,
  point: Vec2,
  normal: Vec2,
  vi: Vec2,
  vf: Vec2,
): { event: ContactEvent; bounce: Bounce } {
  const c = bounceConstruction(vi, normal);
  const vin = dot(vi, normal);
  const vout = dot(vf, normal);
  const speedIn = length(vi);
  const speedOut = length(vf);
  return {
    event: {
      type: 'contact',
      time,
      wallIndex,
      point,
      normal,
      vi,
      vf,
      speedIn,
      speedOut,
      // A graze (or a student's response to a contact it did not approach) has no ratio to
      // measure: the built-in restitution, 1, is shown.
      restitution: measuredRestitution(vin, vout, speedIn, 1),
      addsEnergy: gainsEnergy(speedIn * speedIn, speedOut * speedOut),
    },
    bounce: {
      time,
      wallIndex,
      point,
      center: add(point, scale(normal, state.ball.radius)),
      normal,
      vi,
      negVi: c.negVi,
      projection: c.projection,
      twoP: c.twoP,
      vf, // the response's vf (a student's may differ from vi + 2P: the inset shows both)
    },
  };
}

/**
 * One fixed step of length dt. Built in: the state's method through `advanceBall`
 * (restitution 1); the hits it reports are replayed through `bounceConstruction` in order, so
 * each contact event and the last bounce carry the slide's vectors (the tests check that the
 * replayed vf equals the velocity `advanceBall` returns). With `hooks.isCollidingWith` or
 * `hooks.collisionResponse`: the worksheet's move-then-check step with the student's functions
 * (the others are the worksheet's answers). A ball that leaves the table goes home.
 */
export function stepWorksheet(
  state: WorksheetState,
  dt: number = state.dt,
  hooks?: WorksheetHooks,
): WorksheetResult {
  requirePositive('dt', dt, true);
  if (dt === 0) return { state, events: [] };
  const walls = allWalls(state);
  const from = state.ball.position;
  const v0 = state.ball.velocity;
  const events: WorksheetEvent[] = [];
  let lastBounce = state.lastBounce;
  let ball = state.ball;
  if (usesStudentStep(hooks)) {
    const h = resolveHooks(hooks);
    ball = { ...ball, position: add(from, scale(v0, dt)) };
    walls.forEach((wall, wallIndex) => {
      if (!h.isCollidingWith(ball, wall)) return;
      const vi = ball.velocity;
      const vf = h.collisionResponse(vi, wall);
      let n = h.normalVector(wall);
      // The normal as drawn points from the wall toward the ball.
      if (normalDistance(ball.position, wall, n) < 0) n = scale(n, -1);
      const c = contact(
        state,
        state.time + dt,
        wallIndex,
        closestPointOnSegment(ball.position, wall),
        n,
        vi,
        vf,
      );
      events.push(c.event);
      lastBounce = c.bounce;
      ball = { ...ball, velocity: vf };
    });
  } else {
    const result = advanceBall(state.ball, walls, dt, {
      method: state.method,
      substeps: state.substeps,
      restitution: 1,
    });
    let v = v0;
    result.hits.forEach((hit: StepHit) => {
      const vf = bounceConstruction(v, hit.normal).vf;
      // A hit's t is the fraction of dt at which advanceBall resolved it.
      const time = state.time + Math.min(1, Math.max(0, hit.t)) * dt;
      const c = contact(state, time, hit.wall, hit.point, hit.normal, v, vf);
      events.push(c.event);
      lastBounce = c.bounce;
      v = vf;
    });
    ball = result.ball;
  }
  const r = ball.radius;
  const t = state.table;
  const p = ball.position;
  if (p.x < t.min.x - r || p.x > t.max.x + r || p.y < t.min.y - r || p.y > t.max.y + r) {
    ball = { ...ball, position: state.home, velocity: { x: 0, y: 0 } };
    events.push({ type: 'reset', reason: 'the ball left the table, so it went back' });
  }
  return {
    state: {
      ...state,
      ball,
      time: state.time + dt,
      steps: state.steps + 1,
      lastBounce,
      lastSweep: { from, to: add(from, scale(v0, dt)), radius: r },
    },
    events,
  };
}
