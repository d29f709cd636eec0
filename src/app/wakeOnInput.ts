/**
 * Wakes a sleeping loop (src/app/loop.ts, `settled`) when the page may need a new picture: any
 * input, a resize, a tab shown again.
 */
import type { Loop } from './loop';

/** The events after which a sleeping loop must draw again: any input, a resize, a tab shown. */
const WAKING_EVENTS = [
  'pointerdown',
  'pointermove',
  'pointerup',
  'keydown',
  'keyup',
  'click',
  'input',
  'change',
  'wheel',
  'focusin',
] as const;

/**
 * Wakes the loop `current()` returns on any input to `doc`, a resize of its window and a shown
 * tab (capture phase, so a control that stops an event still wakes it). Returns a function that
 * removes the listeners.
 */
export function wakeOnInput(doc: Document, current: () => Loop): () => void {
  const wake = (): void => current().wake();
  const win = doc.defaultView;
  for (const e of WAKING_EVENTS) doc.addEventListener(e, wake, { capture: true, passive: true });
  doc.addEventListener('visibilitychange', wake);
  win?.addEventListener('resize', wake);
  return () => {
    for (const e of WAKING_EVENTS) doc.removeEventListener(e, wake, { capture: true });
    doc.removeEventListener('visibilitychange', wake);
    win?.removeEventListener('resize', wake);
  };
}
