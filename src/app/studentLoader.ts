/**
 * The "Your code" panel, loaded on demand (issue 10, "Light pages"; issue 11). The editor and
 * the TypeScript stripper are about 700 KB (210 KB compressed), more than a whole page may
 * weigh before the player touches anything, so a page shows a small "Your code" box and
 * fetches the panel when the student opens it — or at once when the address carries shared
 * code (`#code=…`), so a link's code is shown as promised. `window.ricochet.studentCode` works
 * before the panel is loaded: its calls load it first.
 */
import { el } from './dom';
import './studentBox.css';
import type { MountHost, Report, StudentCodeAutomation, Fault } from './student';
import type { Exercise } from '../student/exercises';

type Mounted = Awaited<ReturnType<typeof load>>;

async function load(box: HTMLElement, host: MountHost, prepare?: () => Promise<void>) {
  await prepare?.();
  const { mountStudentCode } = await import('./student');
  box.replaceChildren();
  return mountStudentCode(box, host);
}

export type LazyStudentCode = Readonly<{
  automation: StudentCodeAutomation;
  /** The exercises in use in the scene, or null (also while the panel is not loaded). */
  inUse(): readonly Exercise[] | null;
  fault(f: Fault): void;
  /** The watchdog stopped the student's code mid-play: the built-in code plays, and why. */
  fallBack(reason: string): void;
  /** Loads and shows the panel (idempotent). */
  open(): Promise<Mounted>;
}>;

/**
 * A "Your code" box after `after`; the panel itself loads on the first open. `prepare` runs
 * first (a page loads what it plays the student's code with, e.g. Pong's code-worker player).
 */
export function lazyStudentCode(
  after: Element,
  host: MountHost,
  prepare?: () => Promise<void>,
): LazyStudentCode {
  const box = el('section', {
    className: 'panel student-code-box',
    attrs: { 'aria-label': 'Your code' },
  });
  const button = el('button', {
    className: 'primary',
    text: 'Open the code editor',
    attrs: { type: 'button' },
  });
  const status = el('p', { className: 'muted', attrs: { 'aria-live': 'polite' } });
  box.append(
    el('h2', { text: 'Your code' }),
    el('p', {
      text: "Write the worksheet's functions yourself, check them case by case, then play the scene with them.",
    }),
    button,
    status,
  );
  after.after(box);

  let mounted: Mounted | null = null;
  let loading: Promise<Mounted> | null = null;
  const open = (): Promise<Mounted> => {
    loading ??= load(box, host, prepare).then(
      (m) => (mounted = m),
      (err: unknown) => {
        loading = null;
        button.disabled = false;
        status.textContent = `The code editor could not load (${String(err)}). Check the connection and try again.`;
        throw err;
      },
    );
    button.disabled = true;
    status.textContent = 'Loading the code editor…';
    return loading;
  };
  button.addEventListener('click', () => {
    open().catch(() => undefined);
  });
  if (/(?:^#|&)code=/.test(globalThis.location?.hash ?? '')) open().catch(() => undefined);

  return {
    automation: {
      set: async (exercise: Exercise, source: string): Promise<Report> =>
        (await open()).automation.set(exercise, source),
      use: async (on: boolean) => (await open()).automation.use(on),
    },
    inUse: () => mounted?.inUse() ?? null,
    fault: (f) => mounted?.fault(f),
    fallBack: (reason) => void mounted?.fallBack(reason),
    open,
  };
}
