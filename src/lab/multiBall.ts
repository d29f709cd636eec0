/**
 * The event-driven contact log the double-precision reference (reference.ts) is built from, on
 * src/physics's advanceBalls (the one multi-ball step; its 'swept' is the event loop): one call
 * over the whole duration, then the state after each contact rebuilt from the hits. Between its
 * contacts a ball moves in a straight line, so every other ball is at its last contact's centre
 * plus velocity × elapsed time, the same p + v·(t − tl) the solver itself uses.
 */
import { advanceBalls, type Ball, type Segment, type WallIndex } from '../physics/index';

/** One resolved contact at absolute time `time` from the start, with every ball just after it. */
export type ContactEvent = Readonly<{
  time: number;
  balls: readonly Ball[];
  /** The ball that bounced, and the other ball (−1 for a wall). */
  i: number;
  j: number;
}>;

/**
 * Event-driven motion over `duration` with restitution `wallRestitution` / `ballRestitution`;
 * `onEvent` sees the state after each contact, in time order. RangeError after `maxEvents`
 * contacts (a sign of a trapped, Zeno-like state).
 */
export function advanceEvents(
  start: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  duration: number,
  wallRestitution: number,
  ballRestitution: number,
  maxEvents: number,
  onEvent?: (e: ContactEvent) => void,
): Ball[] {
  const result = advanceBalls(start, walls, duration, {
    method: 'swept',
    restitution: wallRestitution,
    ballRestitution,
    maxEvents,
  });
  if (result.capped) throw new RangeError(`more than ${maxEvents} contacts in ${duration} s`);
  if (onEvent !== undefined) {
    const at = start.map(() => 0);
    const balls: Ball[] = start.slice();
    for (const h of result.hits) {
      for (let k = 0; k < balls.length; k++) {
        const b = balls[k]!;
        const dt = h.time - at[k]!;
        if (dt !== 0) {
          balls[k] = {
            position: { x: b.position.x + b.velocity.x * dt, y: b.position.y + b.velocity.y * dt },
            velocity: b.velocity,
            radius: b.radius,
          };
          at[k] = h.time;
        }
      }
      balls[h.ball] = { position: h.position, velocity: h.after, radius: balls[h.ball]!.radius };
      if (h.kind === 'ball') {
        balls[h.index] = {
          position: h.otherPosition!,
          velocity: h.otherAfter!,
          radius: balls[h.index]!.radius,
        };
      }
      onEvent({ time: h.time, balls, i: h.ball, j: h.kind === 'ball' ? h.index : -1 });
    }
  }
  return result.balls.slice();
}
