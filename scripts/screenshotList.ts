/**
 * Every picture the docs show (README.md and docs/*.md), and how `npm run screenshots` makes it:
 * a page of the built site, a window size, and the steps that bring the page to the state the
 * caption describes. tests/scripts/screenshots.test.ts keeps this list, the docs' image links and
 * the files in docs/screenshots the same set.
 */

/** What a shot does in the page before the picture is taken (run in order). */
export type ShotStep =
  /** Waits until the page's automation hook (window.ricochet) is installed. */
  | { kind: 'hook' }
  /** Clicks the element the selector names. */
  | { kind: 'click'; selector: string }
  /** Chooses `value` in the select the selector names. */
  | { kind: 'select'; selector: string; value: string }
  /**
   * Runs a JavaScript expression in the page, awaited (source text, so the page gets exactly it;
   * `window.ricochet` is the automation hook, src/app/automation.ts).
   */
  | { kind: 'run'; source: string }
  /** Waits until the element the selector names is visible. */
  | { kind: 'visible'; selector: string }
  /** Waits until a JavaScript expression in the page is true (polled). */
  | { kind: 'until'; source: string; timeoutMs?: number }
  /** Pool's table: pulls back from the cue ball by `pull` table units with the mouse, and lets go. */
  | { kind: 'shootCue'; pull: number }
  /** Lets the page draw: `ms` of real time (the picture's moment, not a test's wait). */
  | { kind: 'settle'; ms: number };

export type Shot = Readonly<{
  /** The file under docs/screenshots. */
  file: string;
  /** The page and its address, relative to the site's root. */
  path: string;
  width: number;
  height: number;
  steps: readonly ShotStep[];
  /** Only this element is pictured (the whole window if absent). */
  element?: string;
}>;

const hook: ShotStep = { kind: 'hook' };

export const SHOTS: readonly Shot[] = [
  {
    file: 'index-1024x768.png',
    path: 'index.html',
    width: 1024,
    height: 768,
    steps: [{ kind: 'settle', ms: 500 }],
  },
  {
    // A rally with the debugger open, paused just after the ball left the bottom wall.
    file: 'pong-debug.png',
    path: 'pong.html?debug=1&seed=4',
    width: 1280,
    height: 720,
    steps: [
      hook,
      { kind: 'run', source: "window.ricochet.start('watch')" },
      { kind: 'run', source: 'window.ricochet.pause()' },
      { kind: 'run', source: 'window.ricochet.step(Math.round(2.9 / window.ricochet.dt))' },
      { kind: 'settle', ms: 300 },
    ],
  },
  {
    // The worksheet's wall, a shot just after its bounce: wallVec, the normal, vi and vf drawn.
    file: 'pool-worksheet.png',
    path: 'pool.html?guide=q5-4',
    width: 1280,
    height: 720,
    steps: [
      hook,
      { kind: 'click', selector: '.guide .guide-head button' },
      { kind: 'settle', ms: 500 },
    ],
  },
  {
    file: 'pool-break.png',
    width: 1280,
    height: 720,
    // The break 60 steps in, paused: the pack spread, trails behind each ball.
    path: 'pool.html?scene=pool&paused=1',
    steps: [
      hook,
      { kind: 'shootCue', pull: 1.0 },
      { kind: 'run', source: 'window.ricochet.step(60)' },
      { kind: 'settle', ms: 500 },
    ],
  },
  {
    // The paper wall's grid run: cost against error, failed cases hollow, the Pareto front.
    file: 'lab-chart-1920x1080.png',
    path: 'lab.html?grid=scene&scene=paper-wall',
    width: 1920,
    height: 1080,
    element: 'section[aria-labelledby="chart-title"]',
    steps: [
      { kind: 'click', selector: '#run' },
      { kind: 'until', source: "document.body.dataset.labState === 'done'", timeoutMs: 300_000 },
      { kind: 'settle', ms: 800 },
    ],
  },
  {
    file: 'pong-compare-1280x720.png',
    path: 'pong.html?seed=5',
    width: 1280,
    height: 720,
    steps: [
      hook,
      { kind: 'click', selector: '#btn-compare' },
      { kind: 'visible', selector: '#compare' },
      {
        kind: 'run',
        source:
          "(async (c) => { c.hold(true); await c.open('shallow'); c.step(240); })(window.ricochet.compare)",
      },
      { kind: 'settle', ms: 500 },
    ],
  },
  {
    file: 'pool-guide-1280x720.png',
    path: 'pool.html?guide=q5-4',
    width: 1280,
    height: 720,
    steps: [hook, { kind: 'visible', selector: '.guide-nav' }, { kind: 'settle', ms: 500 }],
  },
  {
    file: 'pool-predict-390x844.png',
    path: 'pool.html?guide=predict',
    width: 390,
    height: 844,
    steps: [hook, { kind: 'visible', selector: '.guide-nav' }, { kind: 'settle', ms: 500 }],
  },
  {
    // The worksheet's Wall2D.cs in the editor, Run: the starter's missing normal fails its cases.
    file: 'pool-csharp-1280x720.png',
    path: 'pool.html?scene=worksheet',
    width: 1280,
    height: 720,
    element: '.student-code-box',
    steps: [
      hook,
      { kind: 'click', selector: 'button:has-text("Open the code editor")' },
      { kind: 'click', selector: '[role="tab"]:has-text("normalVec")' },
      { kind: 'click', selector: 'button:has-text("C# (Unity)")' },
      { kind: 'visible', selector: '.cm-content:has-text("MonoBehaviour")' },
      { kind: 'click', selector: 'button:text-is("Run")' },
      { kind: 'visible', selector: '.code-results' },
      { kind: 'settle', ms: 500 },
    ],
  },
  {
    file: 'findings-1280x720.png',
    path: 'findings.html',
    width: 1280,
    height: 720,
    steps: [{ kind: 'settle', ms: 500 }],
  },
];
