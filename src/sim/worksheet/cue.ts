/**
 * The pool cue, shared by the worksheet scene and the table. The pointer is pressed somewhere
 * near the cue ball and pulled away from it: the ball is shot from the pointer toward the ball
 * (the cue points through the ball), and the power grows with how far the pointer has been
 * pulled back since the press. Pressing and releasing without pulling back shoots nothing.
 */
import { type Vec2, distance, normalize, scale, sub } from '../../physics';

/** How pull distance turns into speed. */
export type CueSettings = Readonly<{
  speedPerUnit: number; // speed (world units / s) per world unit pulled back
  maxSpeed: number; // speed cap (world units / s)
}>;

/** The cue as it is aimed now: the velocity it would give and the 0..1 power shown. */
export type CueAim = Readonly<{ velocity: Vec2; direction: Vec2; pull: number; power: number }>;

/**
 * The aim for a cue pressed at `press` and now at `pointer`, for a ball centred at `ball`.
 * direction = normalize(ball − pointer); pull = max(0, |ball − pointer| − |ball − press|), so only
 * pulling *away* from the ball adds power; speed = min(pull·speedPerUnit, maxSpeed).
 */
export function aimCue(ball: Vec2, press: Vec2, pointer: Vec2, settings: CueSettings): CueAim {
  const direction = normalize(sub(ball, pointer));
  const pull = Math.max(0, distance(ball, pointer) - distance(ball, press));
  const speed = Math.min(pull * settings.speedPerUnit, settings.maxSpeed);
  const safe = Number.isFinite(speed) ? speed : 0;
  return {
    velocity: scale(direction, safe),
    direction,
    pull,
    power: settings.maxSpeed > 0 ? safe / settings.maxSpeed : 0,
  };
}
