/**
 * Visible, accessible messages: fallbacks ("sound is off"), ignored URL parameters, reset
 * settings and unexpected errors. Messages go in one `aria-live="polite"` region (class
 * `notices`, each message `.notice` with a `data-kind`), so screen readers announce them and e2e
 * tests can find them. The same message is never shown twice at once.
 *
 * The region is a strip fixed over the top of the window, laid over the page header (theme.css):
 * a message never pushes the game down or resizes it under a student's hands, and the strip is
 * never taller than the header (`--notice-room`), so it covers no part of a scene. What is only
 * news ("info": available offline, link copied) closes itself; a warning or an error stays until
 * its × is pressed. A timer waits while the pointer or the focus is on the message.
 */

import { revealBuilt } from './dom';

export type NoticeKind = 'info' | 'warning' | 'error';

export type NoticeOptions = Readonly<{
  kind?: NoticeKind;
  /**
   * Hide after this many ms. Default: `NEWS_MS` for 'info'; a warning or an error stays until
   * dismissed. `Infinity` keeps an 'info' notice until dismissed.
   */
  timeoutMs?: number;
}>;

/** How long a piece of news ('info') stays before it closes itself. */
export const NEWS_MS = 8000;

/** How long a notice stays, in ms, or null for "until dismissed". */
export function noticeLifetime(kind: NoticeKind, timeoutMs?: number): number | null {
  const ms = timeoutMs ?? (kind === 'info' ? NEWS_MS : Infinity);
  return Number.isFinite(ms) && ms >= 0 ? ms : null;
}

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
  const host = doc.getElementById('notices') ?? doc.body;
  host.prepend(el);
  fitToHeader(doc, el);
  return el;
}

/** Keeps `--notice-room` (the strip's greatest height, theme.css) at the page header's height. */
function fitToHeader(doc: Document, strip: HTMLElement): void {
  const header = doc.querySelector<HTMLElement>('body > .page-header');
  const view = doc.defaultView;
  if (!header || !view || typeof view.ResizeObserver !== 'function') return;
  const fit = (): void => strip.style.setProperty('--notice-room', `${header.offsetHeight}px`);
  new view.ResizeObserver(fit).observe(header);
  fit();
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
  let timer: ReturnType<typeof setTimeout> | undefined;
  const remove = (): void => {
    clearTimeout(timer);
    item.remove();
  };
  close.addEventListener('click', remove);
  item.append(text, close);
  box.append(item);
  const lifetime = noticeLifetime(kind, options.timeoutMs);
  if (lifetime !== null) {
    // A reader whose pointer or focus is on the message keeps it; the clock restarts after.
    const arm = (): void => {
      clearTimeout(timer);
      timer = setTimeout(remove, lifetime);
    };
    const hold = (): void => clearTimeout(timer);
    item.addEventListener('pointerenter', hold);
    item.addEventListener('focusin', hold);
    item.addEventListener('pointerleave', arm);
    item.addEventListener('focusout', arm);
    arm();
  }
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
    revealBuilt(win.document);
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

/**
 * A notice that lasts as long as a condition does, such as the loop's "Can't keep up": `set(true)`
 * shows it once the condition has held for `delayMs` (a single slow frame while a page loads is
 * not news), `set(false)` removes it at once.
 */
export function conditionNotice(
  text: string,
  options: Readonly<{ kind?: NoticeKind; delayMs?: number }> = {},
  doc: Document = document,
): (on: boolean) => void {
  let pending: ReturnType<typeof setTimeout> | undefined;
  let hide: (() => void) | null = null;
  return (on) => {
    clearTimeout(pending);
    pending = undefined;
    if (!on) {
      hide?.();
      hide = null;
    } else if (!hide) {
      pending = setTimeout(() => {
        hide = showNotice(text, { kind: options.kind ?? 'warning', timeoutMs: Infinity }, doc);
      }, options.delayMs ?? 1000);
    }
  };
}
