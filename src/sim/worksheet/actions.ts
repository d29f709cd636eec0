/**
 * User actions on the worksheet scene, applied at once (also while paused): drags and shots.
 */
import { length, wallVector } from '../../physics';
import { requireIntegerIn, requirePoint } from '../../physics/validate';
import { MAX_SUBSTEPS, SPEED_LIMIT, requireMethod } from './spec';
import {
  type WorksheetAction,
  type WorksheetResult,
  type WorksheetState,
  clampToBox,
  minWallLength,
} from './state';

/**
 * Dragging the ball sets its position and stops it — a drag never gives velocity. Dragging a
 * handle moves that end of the wall, refused when the wall would get shorter than half a radius.
 * A shot sets the velocity (cue impulse).
 */
export function applyWorksheetAction(
  state: WorksheetState,
  action: WorksheetAction,
): WorksheetResult {
  switch (action.type) {
    case 'moveBall': {
      const to = clampToBox(requirePoint('to', action.to), state.table);
      return {
        state: {
          ...state,
          ball: { ...state.ball, position: to, velocity: { x: 0, y: 0 } },
          home: to,
        },
        events: [],
      };
    }
    case 'moveHandle': {
      const to = clampToBox(requirePoint('to', action.to), state.table);
      const wall = action.end === 'a' ? { a: to, b: state.wall.b } : { a: state.wall.a, b: to };
      if (length(wallVector(wall)) < minWallLength(state)) {
        return {
          state,
          events: [{ type: 'refused', reason: 'the wall would be too short to have a normal' }],
        };
      }
      return { state: { ...state, wall }, events: [] };
    }
    case 'shoot': {
      const v = requirePoint('velocity', action.velocity);
      if (length(v) > SPEED_LIMIT) {
        return { state, events: [{ type: 'refused', reason: 'that shot is too fast' }] };
      }
      return {
        state: {
          ...state,
          ball: { ...state.ball, velocity: v },
          home: state.ball.position,
          shots: state.shots + 1,
        },
        events: [{ type: 'shot', velocity: v }],
      };
    }
    case 'setMethod': {
      const method = requireMethod(action.method);
      const substeps =
        action.substeps === undefined
          ? state.substeps
          : requireIntegerIn('substeps', action.substeps, 1, MAX_SUBSTEPS);
      return { state: { ...state, method, substeps }, events: [] };
    }
    case 'resetBall':
      return {
        state: {
          ...state,
          ball: { ...state.ball, position: state.home, velocity: { x: 0, y: 0 } },
        },
        events: [{ type: 'reset', reason: 'ball reset' }],
      };
  }
}
