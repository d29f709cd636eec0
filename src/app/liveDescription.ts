/**
 * A text alternative for a canvas scene that keeps up with it: a visually hidden paragraph with
 * `aria-live="polite"` that the canvas names with `aria-describedby`, rewritten at most once per
 * `everyMs` and only when the words change, so a screen reader hears the scene now and then
 * (where the ball is, how it moves, what it touches), not a stream. The page offers a text every
 * frame as a function; it is called only when a rewrite is due. An offer that comes too soon is
 * kept and written when it falls due, so the last picture is described even when no frame
 * follows it (a loop that sleeps once its scene comes to rest).
 */

export type LiveDescription = Readonly<{
  /** Offers the scene's description; `make` runs only when a rewrite is due. */
  offer(make: () => string): void;
  /** Writes at once (a user action: a drag released, a step taken). */
  now(make: () => string): void;
  readonly element: HTMLElement;
}>;

/** How often a moving scene is described, at most. */
export const DESCRIBE_EVERY_MS = 4000;

export type LiveDescriptionOptions = Readonly<{
  everyMs?: number;
  clock?: () => number;
  /** Runs `fn` after `ms` milliseconds, like setTimeout (tests pass their own). */
  later?: (fn: () => void, ms: number) => void;
}>;

export function attachLiveDescription(
  canvas: HTMLElement,
  options: LiveDescriptionOptions = {},
): LiveDescription {
  const doc = canvas.ownerDocument;
  const id = `${canvas.id || 'scene'}-description`;
  let element = doc.getElementById(id);
  if (!element) {
    element = doc.createElement('p');
    element.id = id;
    element.className = 'visually-hidden';
    element.setAttribute('aria-live', 'polite');
    canvas.after(element);
  }
  const described = new Set((canvas.getAttribute('aria-describedby') ?? '').split(/\s+/));
  described.delete('');
  described.add(id);
  canvas.setAttribute('aria-describedby', [...described].join(' '));
  const every = options.everyMs ?? DESCRIBE_EVERY_MS;
  const clock = options.clock ?? (() => performance.now());
  const later = options.later ?? ((fn, ms) => void setTimeout(fn, ms));
  let last = -Infinity;
  /** The newest offer not yet written, and whether a timer will write it. */
  let pending: (() => string) | null = null;
  let timed = false;
  const out = element;
  const write = (make: () => string): void => {
    last = clock();
    pending = null;
    const text = make();
    if (out.textContent !== text) out.textContent = text;
  };
  const due = (): void => {
    timed = false;
    if (pending) write(pending);
  };
  return {
    offer(make) {
      const wait = last + every - clock();
      if (wait <= 0) return write(make);
      pending = make;
      if (!timed) {
        timed = true;
        later(due, wait);
      }
    },
    now: write,
    element: out,
  };
}
