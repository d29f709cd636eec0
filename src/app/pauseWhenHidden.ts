/**
 * A loop pauses when its page is hidden or loses focus (a class switching tabs does not lose a
 * point), and a pause the user made is never undone here.
 */
import type { Loop } from './loop';

/** The parts of `document`/`window` that `pauseWhenHidden` listens to. */
export type VisibilitySource = EventTarget & { readonly hidden: boolean };

export type PauseWhenHiddenOptions = Readonly<{
  /** Also pause on window blur (default true). Needs `blurTarget` (default: `window` if any). */
  blur?: boolean;
  blurTarget?: EventTarget;
  /**
   * Resume by itself when the tab is shown/focused again, if it was this hook that paused it
   * (default false: a class returning to the tab finds the game paused and presses resume).
   */
  resumeOnShow?: boolean;
}>;

/**
 * Pauses `loop` when `doc` becomes hidden (and on window blur). A pause the user made is never
 * undone by this hook. Returns a function that removes the listeners.
 */
export function pauseWhenHidden(
  loop: Loop,
  doc: VisibilitySource,
  options: PauseWhenHiddenOptions = {},
): () => void {
  const resumeOnShow = options.resumeOnShow ?? false;
  const useBlur = options.blur ?? true;
  const blurTarget =
    options.blurTarget ?? (typeof window !== 'undefined' ? (window as EventTarget) : undefined);

  const hide = (reason: 'hidden' | 'blur'): void => {
    if (!loop.paused) loop.pause(reason);
  };
  const show = (): void => {
    if (
      resumeOnShow &&
      loop.paused &&
      (loop.pauseReason === 'hidden' || loop.pauseReason === 'blur')
    ) {
      loop.resume();
    }
  };
  const onVisibility = (): void => {
    if (doc.hidden) hide('hidden');
    else show();
  };
  const onBlur = (): void => hide('blur');
  const onFocus = (): void => {
    if (!doc.hidden) show();
  };

  doc.addEventListener('visibilitychange', onVisibility);
  if (useBlur && blurTarget) {
    blurTarget.addEventListener('blur', onBlur);
    blurTarget.addEventListener('focus', onFocus);
  }
  if (doc.hidden) hide('hidden');
  return () => {
    doc.removeEventListener('visibilitychange', onVisibility);
    if (useBlur && blurTarget) {
      blurTarget.removeEventListener('blur', onBlur);
      blurTarget.removeEventListener('focus', onFocus);
    }
  };
}
