/**
 * The "Your code" panel on the pool page (issue 11), loaded on demand (src/app/studentLoader.ts).
 * With "Use my code", the worksheet scene plays on the student's wallVector, normalVector,
 * isCollidingWith and collisionResponse: the code worker takes the controller's steps through its
 * stepper seam and the overlay draws the worker's answers (src/app/student/worksheetPlay.ts).
 * A throw or a NaN pauses the scene with a notice naming the function; the watchdog (an endless
 * loop) hands the scene back to the built-in code with a notice. The table scene never plays
 * student code: `state().code` is null there.
 */
import { exercisesFor } from '../../student/exercises';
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
  /** The scene on screen now. */
  scene(): string;
}>;

export function attachPoolStudentCode(parts: PoolStudentParts) {
  let play: StudentWorksheet | null = null;
  const lazy = lazyStudentCode(
    parts.after,
    {
      scene: 'worksheet',
      exercises: exercisesFor('worksheet'),
      // The panel's pressed switch and its status line say which code plays (a notice here
      // would shift the scene under a pointer mid-drag).
      onUse: (fns) => play?.use(fns),
      pause: (reason) => {
        parts.pause();
        showNotice(`Paused: ${reason}`, { kind: 'warning' });
      },
    },
    async () => {
      const { createStudentWorksheet } = await import('../student/worksheetPlay');
      play = createStudentWorksheet(parts.worksheet, {
        onFault: (f) => lazy.fault(f),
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
