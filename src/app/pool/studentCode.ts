/**
 * The "Your code" panel on the pool page, loaded on demand (src/app/studentLoader.ts).
 * With "Use my code", the worksheet scene plays on the student's wallVector, normalVector,
 * isCollidingWith and collisionResponse: the code worker takes the controller's steps through its
 * stepper seam and the overlay draws the worker's answers (src/app/student/worksheetPlay.ts).
 * A throw or a NaN pauses the scene with a notice naming the function; the watchdog (an endless
 * loop) hands the scene back to the built-in code with a notice. The table scene never plays
 * student code: `state().code` is null there.
 */
import { exercisesFor } from '../../student/exercises';
import { el } from '../dom';
import { showNotice } from '../notice';
import type { StudentWorksheet } from '../student/worksheetPlay';
import { lazyStudentCode } from '../studentLoader';
import type { WorksheetController } from './worksheetController';

export type PoolStudentParts = Readonly<{
  worksheet: WorksheetController;
  /** The panel goes right after this element. */
  after: Element;
  /** Pauses the scene's loop. */
  pause(): void;
  /** Draws the scene again (wakes its loop if it sleeps). */
  redraw?(): void;
  /** The scene on screen now. */
  scene(): string;
  /** The scene's stage (its canvas box): the "your code plays" badge goes on it. */
  stage?: HTMLElement | null;
}>;

export function attachPoolStudentCode(parts: PoolStudentParts) {
  let play: StudentWorksheet | null = null;
  // On the scene itself, while the student's code plays it: a badge that says so, with the way
  // back (the panel's switch is below the scene, often off the first screen).
  const back = el('button', {
    className: 'button',
    text: 'Built-in',
    attrs: { type: 'button', 'aria-label': 'Back to built-in' },
  });
  const badge = el('div', { className: 'code-badge', attrs: { role: 'status', hidden: '' } }, [
    el('span', { className: 'code-badge-long', text: 'Your code plays this scene' }),
    el('span', {
      className: 'code-badge-short',
      text: 'Your code',
      attrs: { 'aria-hidden': 'true' },
    }),
    back,
  ]);
  back.addEventListener('click', () => void lazy.automation.use(false));
  parts.stage?.append(badge);
  const showBadge = (on: boolean): void => {
    badge.hidden = !on;
  };
  const lazy = lazyStudentCode(
    parts.after,
    {
      scene: 'worksheet',
      exercises: exercisesFor('worksheet'),
      // The panel's pressed switch and its status line say which code plays (a notice here
      // would shift the scene under a pointer mid-drag).
      onUse: (fns) => {
        play?.use(fns);
        showBadge(fns !== null);
      },
      pause: (reason) => {
        parts.pause();
        showNotice(`Paused: ${reason}`, { kind: 'warning' });
      },
    },
    async () => {
      const { createStudentWorksheet } = await import('../student/worksheetPlay');
      play = createStudentWorksheet(parts.worksheet, {
        onFault: (f) => lazy.fault(f),
        onAnswer: () => parts.redraw?.(),
        onFallback: (message) => {
          lazy.fallBack(message);
          showNotice(`${message} The built-in code plays the scene now.`, { kind: 'warning' });
        },
      });
    },
  );
  return {
    /** `window.ricochet.studentCode`: set and use, and `stepsRun()`, the steps the worker took. */
    automation: { ...lazy.automation, stepsRun: () => play?.stepsRun ?? 0 },
    /** The exercises playing the worksheet scene, or null (the built-in code, or the table). */
    inUse: () => (parts.scene() === 'worksheet' && play?.active ? lazy.inUse() : null),
    /** The worksheet player, once the panel has loaded (for the tests' numbers). */
    play: () => play,
  };
}
