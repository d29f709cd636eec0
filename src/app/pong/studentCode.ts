/**
 * The "Your code" panel on the Pong page, loaded on demand (src/app/studentLoader.ts).
 * With "Play with my code" on, the code worker takes the match's fixed steps with the student's
 * boundary and update order (src/app/student/pongPlay.ts); its answers become the session's
 * state through `session.applyStep`, with the same events a local step has.
 */
import { exercisesFor } from '../../student/exercises';
import type { StudentPong } from '../student/pongPlay';
import { lazyStudentCode } from '../studentLoader';
import type { PongSession, TickResult } from './session';

export type PongStudentParts = Readonly<{
  session: PongSession;
  /** The panel goes right after this element. */
  after: HTMLElement;
  /** Sound and announcements for a step the worker ran. */
  onStep(out: TickResult): void;
  /** Pauses the game with a sentence saying why (a student function failed mid-game). */
  pause(reason: string): void;
}>;

export function attachPongStudentCode(parts: PongStudentParts) {
  // The page now scrolls down to the panel; the first screen stays header + notices + game
  // (student.css reads --above), so the field and the debugger are never pushed off it.
  const above = [...document.querySelectorAll<HTMLElement>('body > .page-header, #notices')];
  const measure = (): void => {
    const h = above.reduce((sum, e) => sum + e.getBoundingClientRect().height, 0);
    document.documentElement.style.setProperty('--above', `${Math.ceil(h)}px`);
  };
  let play: StudentPong | null = null;
  parts.session.setStepper((input, dt) => play?.queue(input, dt) ?? false);
  const lazy = lazyStudentCode(
    parts.after,
    {
      scene: 'pong',
      exercises: exercisesFor('pong'),
      onUse: (fns) => play?.use(fns),
      pause: parts.pause,
    },
    async () => {
      const { createStudentPong } = await import('../student/pongPlay');
      play = createStudentPong(
        (state, events) => parts.onStep(parts.session.applyStep(state, events)),
        (f) => lazy.fault(f),
      );
    },
  );
  measure();
  if (typeof ResizeObserver !== 'undefined') {
    const watch = new ResizeObserver(measure);
    for (const e of above) watch.observe(e);
  }
  return {
    /** Once per frame: sends the queued steps to the worker. */
    flush: () => play?.flush(parts.session.game),
    inUse: () => lazy.inUse(),
    automation: lazy.automation,
  };
}
