/** What a player does to the table: shoot, place a ball (drag or ball in hand), re-rack, switch method. */
import { type Vec2, cosDet, distanceToSegment, sinDet } from '../../physics';
import { checkMethod, integerIn } from './checks';
import { isSettled } from './diagnostics';
import { MAX_SUBSTEPS, MAX_TABLE_SPEED, rackBreak } from './rack';
import { tableWalls } from './rules';
import { withBall, withState } from './records';
import { insideArea } from './table';
import type { PoolAction, PoolResult, TableState } from './types';

/** Why a ball cannot be placed at `to`, or null when it can (touching is allowed). */
export function placementProblem(state: TableState, id: number, to: Vec2): string | null {
  const ball = state.balls.find((b) => b.id === id);
  if (!ball) return `there is no ball ${id}`;
  if (!Number.isFinite(to.x) || !Number.isFinite(to.y)) return 'that point is not a number';
  if (!insideArea(state.table, to)) return 'that is off the table';
  const r = ball.radius;
  for (const c of tableWalls(state.table, state.rules)) {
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

/**
 * After a scratch: the cue ball back on the table, at the head spot or the nearest free spot
 * (rings of 2r around it, searched outward, each ring in angle order).
 */
export function returnCueBall(state: TableState): TableState {
  const cue = state.balls.find((b) => b.id === 0);
  if (!cue) return withState(state, { phase: 'aiming' });
  const r = cue.radius;
  const head = state.table.headSpot;
  const probe = withState(state, { balls: state.balls.filter((b) => b.id !== 0) });
  let spot = head;
  search: for (let ring = 0; ring < 40; ring++) {
    for (let k = 0; k < Math.max(1, ring * 6); k++) {
      const a = (k / Math.max(1, ring * 6)) * 2 * Math.PI;
      const p = { x: head.x + ring * 2 * r * cosDet(a), y: head.y + ring * 2 * r * sinDet(a) };
      if (placementProblem(withState(probe, { balls: [...probe.balls, cue] }), 0, p) === null) {
        spot = p;
        break search;
      }
    }
  }
  const balls = state.balls.map((b) =>
    b.id === 0
      ? withBall(b, {
          position: spot,
          velocity: { x: 0, y: 0 },
          pocketed: false,
          pocket: null,
          escaped: false,
        })
      : b,
  );
  return withState(state, { balls, phase: 'ballInHand' });
}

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
      const balls = state.balls.map((b) => (b.id === 0 ? withBall(b, { velocity: v }) : b));
      return {
        state: withState(state, { balls, phase: 'rolling', shots: state.shots + 1 }),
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
        b.id === action.id ? withBall(b, { position: action.to, velocity: { x: 0, y: 0 } }) : b,
      );
      const next = withState(state, { balls });
      const phase = next.phase === 'rolling' && isSettled(next) ? 'aiming' : next.phase;
      return { state: withState(next, { phase }), events: [] };
    }
    case 'rerack': {
      const fresh = rackBreak({
        method: state.method,
        substeps: state.substeps,
        dt: state.dt,
        seed: state.racks + 1,
        rules: state.rules,
      });
      return { state: withState(fresh, { racks: state.racks + 1 }), events: [] };
    }
    case 'setMethod': {
      const method = checkMethod(action.method);
      const substeps =
        action.substeps === undefined
          ? state.substeps
          : integerIn('substeps', action.substeps, 1, MAX_SUBSTEPS);
      return { state: withState(state, { method, substeps }), events: [] };
    }
  }
}
