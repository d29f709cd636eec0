/**
 * A text alternative for a canvas scene that keeps up with it: a visually hidden paragraph with
 * `aria-live="polite"` that the canvas names with `aria-describedby`, rewritten at most once per
 * `everyMs` and only when the words change, so a screen reader hears the scene now and then
 * (where the ball is, how it moves, what it touches), not a stream. The page offers a text every
 * frame as a function; it is called only when a rewrite is due.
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

export function attachLiveDescription(
  canvas: HTMLElement,
  options: Readonly<{ everyMs?: number; clock?: () => number }> = {},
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
  let last = -Infinity;
  const out = element;
  const write = (make: () => string): void => {
    last = clock();
    const text = make();
    if (out.textContent !== text) out.textContent = text;
  };
  return {
    offer(make) {
      if (clock() - last >= every) write(make);
    },
    now: write,
    element: out,
  };
}
