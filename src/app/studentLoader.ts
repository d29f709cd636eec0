/**
 * The "Your code" panel, loaded on demand. The editor and
 * the TypeScript stripper are about 700 KB (210 KB compressed), more than a whole page may
 * weigh before the player touches anything, so a page shows a small "Your code" box and
 * fetches the panel when the student opens it — or at once when the address carries shared
 * code (`#code=…`), so a link's code is shown as promised, or asks for the student's own saved
 * code to play the scene (`#use=mine`, src/app/student/useMine.ts). `window.ricochet.studentCode` works
 * before the panel is loaded: its calls load it first.
 */
import { el } from './dom';
import { showNotice } from './notice';
import { asksForMine, carriesCode } from './student/useMine';
import './studentBox.css';
import type { MountHost, Report, StudentCodeAutomation, Fault } from './student';
import type { SetOptions } from './student/panelTypes';
import type { Exercise } from '../student/exercises';
import type { CSharpCompiled } from '../student/csharp/compile';

type Mounted = Awaited<ReturnType<typeof load>>;

/**
 * The address hash as the page was opened, read when this module is first evaluated: before the
 * page's own code runs. The pool page writes its scene into the address (src/app/pool/links.ts,
 * `history.replaceState` with a query only), which drops the hash, so a shared `#code=…` link
 * or `#use=mine` read later was lost there (regression test: tests/e2e/student-lab.test.ts).
 */
const OPENED_HASH = globalThis.location?.hash ?? '';

async function load(box: HTMLElement, host: MountHost, prepare?: () => Promise<void>) {
  await prepare?.();
  const { mountStudentCode } = await import('./student');
  box.replaceChildren();
  return mountStudentCode(box, { ...host, hash: host.hash ?? OPENED_HASH });
}

export type LazyStudentCode = Readonly<{
  /** Also `compileCSharp(exercise, source)`: the C# compiler alone (its worker loads on demand). */
  automation: StudentCodeAutomation & {
    compileCSharp(exercise: Exercise, source: string): Promise<CSharpCompiled>;
    /** The four Unity scripts with the saved code of every tab in place. */
    unityExport(): Promise<{ name: string; text: string }[]>;
  };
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
    open()
      .then(() => {
        // The pressed button is gone with the box's old content: focus the exercise shown,
        // so a keyboard user carries on in the panel rather than from the top of the page.
        const doc = box.ownerDocument;
        if (doc.activeElement && doc.activeElement !== doc.body) return; // the user moved on
        const tab =
          box.querySelector<HTMLElement>('[role="tab"][aria-selected="true"]') ??
          box.querySelector<HTMLElement>('[role="tab"], button');
        tab?.focus();
      })
      .catch(() => undefined);
  });
  const hash = host.hash ?? OPENED_HASH;
  if (carriesCode(hash)) {
    open().catch(() => undefined);
    // A link's own code never plays before Run, even when the link also asks for "your code".
    if (asksForMine(hash))
      showNotice(
        'This link carries code: it is shown in the editor and runs only when you press Run. Then choose Use my code to play it.',
        { kind: 'info', timeoutMs: Infinity },
      );
  } else if (asksForMine(hash)) {
    // From the lab's "your code" rows: the scene plays on the student's saved functions.
    open()
      .then((m) => m.automation.use(true))
      .catch(() => undefined);
  }

  return {
    automation: {
      set: async (exercise: Exercise, source: string, options?: SetOptions): Promise<Report> =>
        (await open()).automation.set(exercise, source, options),
      use: async (on: boolean) => (await open()).automation.use(on),
      compileCSharp: async (exercise: Exercise, source: string) =>
        (await import('./student/csharpCompiler')).compileCSharpInWorker(exercise, source),
      unityExport: async () => {
        const [{ unityScripts, tabsForUnity }, { pageStorage }] = await Promise.all([
          import('./student/unityDownload'),
          import('./storage'),
        ]);
        return [...(await unityScripts(tabsForUnity(pageStorage()))).scripts];
      },
    },
    inUse: () => mounted?.inUse() ?? null,
    fault: (f) => mounted?.fault(f),
    fallBack: (reason) => void mounted?.fallBack(reason),
    open,
  };
}
