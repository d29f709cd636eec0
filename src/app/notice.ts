/**
 * Visible, accessible messages: fallbacks ("sound is off"), ignored URL parameters, reset
 * settings and unexpected errors. Messages go in one `aria-live="polite"` region at the top of
 * the page (class `notices`, each message `.notice` with a `data-kind`), so screen readers
 * announce them and e2e tests can find them. The same message is never shown twice at once.
 */

export type NoticeKind = 'info' | 'warning' | 'error';

export type NoticeOptions = Readonly<{
  kind?: NoticeKind;
  /** Hide after this many ms (default: stays until dismissed). */
  timeoutMs?: number;
}>;

const REGION_ID = 'ricochet-notices';

/** The notice region, created at the start of `<body>` (or inside `#notices` if present). */
function region(doc: Document): HTMLElement {
  const existing = doc.getElementById(REGION_ID);
  if (existing) return existing;
  const el = doc.createElement('div');
  el.id = REGION_ID;
  el.className = 'notices';
  el.setAttribute('role', 'status');
  el.setAttribute('aria-live', 'polite');
  // Never push the page down more than a few lines (issue 10, item 19): the region scrolls.
  el.style.maxHeight = 'min(9.5em, 30vh)';
  el.style.overflowY = 'auto';
  const host = doc.getElementById('notices') ?? doc.body;
  host.prepend(el);
  return el;
}

/**
 * Longest notice text shown (a 100 KB message would fill the screen). A longer one keeps its
 * beginning and its end and loses the middle: the last sentence often says what the page did
 * instead ("Showing the default worksheet scene"), so it must survive the cut.
 */
export const MAX_NOTICE_CHARS = 1200;

/** `raw`, or its first and last parts joined by " … " when longer than MAX_NOTICE_CHARS. */
export function shortenNotice(raw: string): string {
  if (raw.length <= MAX_NOTICE_CHARS) return raw;
  const tail = Math.floor(MAX_NOTICE_CHARS / 3);
  return `${raw.slice(0, MAX_NOTICE_CHARS - tail)} … ${raw.slice(raw.length - tail)}`;
}

/** Shows `message`; returns a function that removes it. */
export function showNotice(
  raw: string,
  options: NoticeOptions = {},
  doc: Document = document,
): () => void {
  const kind = options.kind ?? 'info';
  const message = shortenNotice(raw);
  const box = region(doc);
  for (const child of Array.from(box.children)) {
    if (child instanceof HTMLElement && child.dataset.message === message) {
      return () => child.remove();
    }
  }
  const item = doc.createElement('div');
  item.className = 'notice';
  item.dataset.kind = kind;
  item.dataset.message = message;
  const text = doc.createElement('span');
  text.className = 'notice-text';
  text.textContent = message;
  const close = doc.createElement('button');
  close.type = 'button';
  close.className = 'notice-close';
  close.setAttribute('aria-label', 'Dismiss message');
  close.textContent = '×';
  const remove = (): void => item.remove();
  close.addEventListener('click', remove);
  item.append(text, close);
  box.append(item);
  if (options.timeoutMs !== undefined) setTimeout(remove, options.timeoutMs);
  return remove;
}

function describeError(err: unknown): string {
  if (err instanceof Error) return `${err.name}: ${err.message}`;
  if (typeof err === 'string') return err;
  try {
    return JSON.stringify(err);
  } catch {
    return String(err);
  }
}

/**
 * Shows uncaught errors and unhandled promise rejections as a visible error notice instead of a
 * silently frozen page. Returns a function that removes the handlers.
 */
export function installGlobalErrorHandler(win: Window = window): () => void {
  const show = (what: string): void => {
    showNotice(
      `Something went wrong: ${what}. Reload the page to start again.`,
      { kind: 'error' },
      win.document,
    );
  };
  const onError = (e: ErrorEvent): void => show(describeError(e.error ?? e.message));
  const onRejection = (e: PromiseRejectionEvent): void => show(describeError(e.reason));
  win.addEventListener('error', onError);
  win.addEventListener('unhandledrejection', onRejection);
  return () => {
    win.removeEventListener('error', onError);
    win.removeEventListener('unhandledrejection', onRejection);
  };
}
