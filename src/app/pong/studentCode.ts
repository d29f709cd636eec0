/**
 * The "Your code" panel on the Pong page (issue 11): mounts the student-code panel after the
 * game and, with "Play with my code" on, lets the code worker take the match's fixed steps with
 * the student's boundary and update order (src/app/student/pongPlay.ts). The worker's answers
 * become the session's state through `session.applyStep`, with the same events a local step has.
 */
import { exercisesFor } from '../../student/exercises';
import { el } from '../dom';
import { mountStudentCode } from '../student';
import { createStudentPong } from '../student/pongPlay';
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
  const box = el('section', { className: 'panel student-code-box' });
  parts.after.after(box);
  // The page now scrolls down to the panel; the first screen stays header + notices + game
  // (student.css reads --above), so the field and the debugger are never pushed off it.
  const above = [...document.querySelectorAll<HTMLElement>('body > .page-header, #notices')];
  const measure = (): void => {
    const h = above.reduce((sum, e) => sum + e.getBoundingClientRect().height, 0);
    document.documentElement.style.setProperty('--above', `${Math.ceil(h)}px`);
  };
  measure();
  if (typeof ResizeObserver !== 'undefined') {
    const watch = new ResizeObserver(measure);
    for (const e of above) watch.observe(e);
  }
  let fault: ((f: Parameters<ReturnType<typeof mountStudentCode>['fault']>[0]) => void) | null =
    null;
  const play = createStudentPong(
    (state, events) => parts.onStep(parts.session.applyStep(state, events)),
    (f) => fault?.(f),
  );
  parts.session.setStepper((input, dt) => play.queue(input, dt));
  const panel = mountStudentCode(box, {
    scene: 'pong',
    exercises: exercisesFor('pong'),
    onUse: (fns) => play.use(fns),
    pause: parts.pause,
  });
  fault = (f) => panel.fault(f);
  return {
    /** Once per frame: sends the queued steps to the worker. */
    flush: () => play.flush(parts.session.game),
    inUse: () => panel.inUse(),
    automation: panel.automation,
  };
}
