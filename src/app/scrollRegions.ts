/**
 * Boxes that scroll sideways (a wide table on a phone, a long line of pseudo-code) can be
 * reached and scrolled from the keyboard: while a box's content overflows it, the box is a
 * named region in the Tab order (`tabindex="0"`, the arrow keys then scroll it); when it fits,
 * it leaves the Tab order again, so a keyboard user does not stop on boxes with nothing to
 * scroll. A box is named by its own label, its table's caption or the heading it sits under.
 */

/** The boxes on the pages that may scroll: table wrappers and code blocks. */
export const SCROLLER_SELECTOR = '.table-scroll, pre';

/** The heading a box sits under: the last h1–h4 or summary before it in the document. */
function headingBefore(box: HTMLElement): string | undefined {
  let found: HTMLElement | undefined;
  for (const h of box.ownerDocument.querySelectorAll<HTMLElement>('h1, h2, h3, h4, summary')) {
    if (h.compareDocumentPosition(box) & Node.DOCUMENT_POSITION_FOLLOWING) found = h;
    else break;
  }
  return found?.textContent?.trim() || undefined;
}

/** A name for the box no other box has: its table's caption, or its heading and kind. */
function regionName(box: HTMLElement, used: Set<string>): string {
  const caption = box.querySelector('caption')?.textContent?.trim();
  const kind = box.matches('pre') ? 'code' : 'table';
  const base = caption || `${headingBefore(box) ?? 'Page'}: ${kind}`;
  let name = base;
  for (let i = 2; used.has(name); i++) name = `${base} (${i})`;
  used.add(name);
  return name;
}

function sync(box: HTMLElement, used: Set<string>): void {
  const overflows =
    box.scrollWidth > box.clientWidth + 1 || box.scrollHeight > box.clientHeight + 1;
  if (overflows && box.tabIndex !== 0) {
    box.tabIndex = 0;
    if (!box.hasAttribute('aria-label')) box.setAttribute('aria-label', regionName(box, used));
    if (!box.hasAttribute('role')) box.setAttribute('role', 'region');
  } else if (!overflows && box.hasAttribute('tabindex')) {
    box.removeAttribute('tabindex');
  }
}

/**
 * Watches every box under `root` matching `selector`, now and as boxes are added (the lab adds
 * tables as results arrive). Returns a function that stops watching.
 */
export function keepScrollersReachable(
  root: ParentNode & Node = document.body,
  selector = SCROLLER_SELECTOR,
): () => void {
  const win = root.ownerDocument?.defaultView ?? window;
  const watched = new WeakSet<Element>();
  const used = new Set<string>();
  const sizes = new win.ResizeObserver((entries) => {
    for (const e of entries) sync(e.target as HTMLElement, used);
  });
  const scan = (): void => {
    for (const box of root.querySelectorAll<HTMLElement>(selector)) {
      if (!watched.has(box)) {
        watched.add(box);
        sizes.observe(box);
      }
      sync(box, used);
    }
  };
  // Rows arrive many times a second while the lab runs: one scan a frame is enough.
  let queued = false;
  const changes = new win.MutationObserver(() => {
    if (queued) return;
    queued = true;
    win.requestAnimationFrame(() => {
      queued = false;
      scan();
    });
  });
  changes.observe(root, { childList: true, subtree: true });
  scan();
  return () => {
    changes.disconnect();
    sizes.disconnect();
  };
}
