/**
 * The pointer's state machine in the pool scenes (docs/pool.md, "Pointer rules"):
 * press on a ball (or a wall handle) and drag it — a drag never gives velocity; press
 * anywhere else and pull away from the cue ball to aim, release to shoot; Esc, a second button or
 * the browser taking the pointer cancels and puts a dragged thing back. Pure: each function takes
 * the gesture and returns the next one and what the scene must do.
 */
import type { Vec2 } from '../../physics';

/** Something a press can grab. */
export type Target =
  Readonly<{ kind: 'ball'; id: number }> | Readonly<{ kind: 'handle'; end: 'a' | 'b' }>;

export type Gesture =
  | Readonly<{ kind: 'drag'; target: Target; offset: Vec2; start: Vec2 }>
  | Readonly<{ kind: 'cue'; press: Vec2; pointer: Vec2 }>;

export type Effect =
  | Readonly<{ type: 'move'; target: Target; to: Vec2 }>
  | Readonly<{ type: 'shoot'; press: Vec2; pointer: Vec2 }>;

export type Step = Readonly<{ gesture: Gesture | null; effects: readonly Effect[] }>;

/**
 * A press at `p`. `hit` is what lies under it (with where that thing is now); `cueProblem` is
 * why the cue cannot be used now (balls rolling, no cue ball), or null.
 */
export function press(
  p: Vec2,
  hit: Readonly<{ target: Target; origin: Vec2 }> | null,
  cueProblem: string | null,
): Step & { refused: string | null } {
  if (hit) {
    const offset = { x: hit.origin.x - p.x, y: hit.origin.y - p.y };
    return {
      gesture: { kind: 'drag', target: hit.target, offset, start: hit.origin },
      // Grabbing a ball stops it where it is.
      effects:
        hit.target.kind === 'ball' ? [{ type: 'move', target: hit.target, to: hit.origin }] : [],
      refused: null,
    };
  }
  if (cueProblem !== null) return { gesture: null, effects: [], refused: cueProblem };
  return { gesture: { kind: 'cue', press: p, pointer: p }, effects: [], refused: null };
}

/** The pointer moved to `p` while pressed. */
export function move(g: Gesture | null, p: Vec2): Step {
  if (!g) return { gesture: null, effects: [] };
  if (g.kind === 'cue') return { gesture: { ...g, pointer: p }, effects: [] };
  return {
    gesture: g,
    effects: [{ type: 'move', target: g.target, to: { x: p.x + g.offset.x, y: p.y + g.offset.y } }],
  };
}

/** The pointer was released at `p`: a cue shoots (the scene decides if the pull was enough). */
export function release(g: Gesture | null, p: Vec2): Step {
  if (g?.kind === 'cue')
    return { gesture: null, effects: [{ type: 'shoot', press: g.press, pointer: p }] };
  return { gesture: null, effects: [] };
}

/** Esc, a second button, or the browser took the pointer: a dragged thing goes back. */
export function cancel(g: Gesture | null): Step {
  if (g?.kind === 'drag')
    return { gesture: null, effects: [{ type: 'move', target: g.target, to: g.start }] };
  return { gesture: null, effects: [] };
}

/**
 * True when a pointermove's `buttons` shows a button other than the main one held during a drag.
 * Chromium sends no second pointerdown for a chord (a second button pressed while the first is
 * down), only a pointermove whose `buttons` changed, so the help's "a second button cancels"
 * never happened until the page looked at `buttons`.
 */
export function isChord(buttons: number): boolean {
  return (buttons & ~1) !== 0;
}
