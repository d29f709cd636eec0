/**
 * "Your code" on the lab page: the student's isCollidingWith and
 * collisionResponse, as saved by the Your-code panel on the pool page, measured on the lab's
 * single-ball scenes (bounce house, paper wall, grazing; the Quick grid's 30 and 3000 r/s at
 * dt 1/60) in the code worker (src/student/labMethod.ts; the lab's own workers refuse student
 * code), shown as rows labelled "your code" beside the lab's discrete and swept rows for the same
 * cases when the lab has run them, and as "your code" points (▼) on the cost-against-error chart
 * when its scene is chosen (chartData.ts yourCodePointRow). The editor's worker code loads only
 * when the button is pressed.
 */
import type { Row } from '../../lab/run';
import { buildScene } from '../../lab/scenes';
import type { Exercise } from '../../student/exercises';
import type { CompiledProgram } from '../../student/language';
import {
  type YourCodeRow,
  YOUR_CODE_DT,
  YOUR_CODE_SCENES,
  YOUR_CODE_SPEEDS,
} from '../../student/protocol';
import { el } from '../dom';
import { pageStorage } from '../storage';
import { USE_MINE_HASH } from '../student/useMine';
import { type PointRow, yourCodePointRow } from './chartData';
import { caseHref } from './maps';

const USE: readonly Exercise[] = ['isColliding', 'response'];
const COMPARE = ['discrete', 'swept'] as const;

const fmtError = (x: number): string =>
  !Number.isFinite(x) ? '—' : x === 0 ? '0' : x < 1e-3 ? x.toExponential(1) : x.toPrecision(3);
const fmtCost = (ns: number): string =>
  ns >= 1e6 ? `${(ns / 1e6).toPrecision(3)} ms` : `${(ns / 1e3).toPrecision(3)} µs`;

export type YourCodeWiring = Readonly<{
  /** The lab's rows measured so far. */
  builtIn: () => readonly Row[];
  /** Called when a measurement arrives or the results are cleared (the page redraws its chart). */
  changed: () => void;
  /** Shows `scene` on the chart (the page's scene select), for the table's scene buttons. */
  show: (scene: YourCodeRow['scene']) => void;
}>;

/**
 * The pool.html link that opens a "your code" case as the lab's map cells open theirs
 * (src/lab/caseLink.ts): the scene's ball and walls, paused at the step before the first
 * failure (the start, for a case that did not fail), with the failure marked, and `#use=mine`
 * so the pool page plays it on the student's saved functions. The mark is where the worksheet's
 * move (the lab's `discrete`, whose move the student's method shares) crosses or leaves a wall.
 */
export function yourCodeHref(r: YourCodeRow): string {
  return (
    caseHref({
      scene: r.scene,
      method: 'discrete',
      speed: r.speed,
      dt: r.dt,
      failure: r.failure,
      failureBalls: r.failureBall ? [r.failureBall] : null,
    }) + USE_MINE_HASH
  );
}

/** The section's elements: the button, the status line and the table's body. */
function yourCodeSection(): {
  section: HTMLElement;
  run: HTMLButtonElement;
  status: HTMLElement;
  body: HTMLElement;
} {
  const status = el('p', { className: 'muted', attrs: { 'aria-live': 'polite' } });
  const body = el('tbody');
  const run = el('button', {
    className: 'primary',
    text: 'Measure your code',
    attrs: { type: 'button' },
  }) as HTMLButtonElement;
  const section = el(
    'section',
    { className: 'panel', attrs: { 'aria-labelledby': 'your-code-title' } },
    [
      el('h2', { text: 'Your code on the lab scenes', attrs: { id: 'your-code-title' } }),
      el('p', {
        text:
          'Your IsCollidingWith and collision response (saved from the Your-code panel on the Pool page) ' +
          'as a method: move, then check each wall and respond, as in Table2D.Update. It runs in the ' +
          'code worker. Its cases appear as ▼ points on the chart above when their scene is chosen ' +
          '(press a scene’s name below), and here beside the lab’s discrete and swept rows for the same ' +
          'cases (run the lab on that scene first to fill those).',
      }),
      run,
      status,
      el('div', { className: 'table-scroll' }, [
        el('table', { className: 'points', attrs: { id: 'your-code-table' } }, [
          el('thead', {}, [
            el('tr', {}, [
              el('th', { text: 'scene', attrs: { scope: 'col' } }),
              el('th', {
                text: 'r/s',
                attrs: { scope: 'col', title: 'ball speed, radii per second' },
              }),
              el('th', { text: 'method', attrs: { scope: 'col' } }),
              el('th', { text: 'failure', attrs: { scope: 'col' } }),
              el('th', { text: 'see it', attrs: { scope: 'col' } }),
              el('th', { text: 'max error (radii)', attrs: { scope: 'col' } }),
              el('th', { text: 'cost per simulated second', attrs: { scope: 'col' } }),
            ]),
          ]),
          body,
        ]),
      ]),
    ],
  );
  return { section, run, status, body };
}

// The table is redrawn as the lab's rows arrive: the three titles are built once, not per cell.
let titles: ReadonlyMap<string, string> | null = null;
const sceneTitle = (scene: string): string => {
  titles ??= new Map(YOUR_CODE_SCENES.map((id) => [id as string, buildScene(id, 0).title]));
  return titles.get(scene) ?? scene;
};

/** The table's rows: each "your code" case with the lab's discrete and swept rows beside it. */
function yourCodeRows(
  results: readonly YourCodeRow[],
  lab: readonly Row[],
  show: YourCodeWiring['show'],
): HTMLElement[] {
  const rowOf = (
    scene: string,
    speed: number,
    method: string,
    failure: string,
    error: number,
    ns: number | null,
    mine: boolean,
    href: string,
    problem: YourCodeRow['problem'] = null,
  ) =>
    el('tr', { className: mine ? 'your-code' : '' }, [
      el('td', {}, [mine ? sceneButton(scene) : sceneTitle(scene)]),
      el('td', { text: String(speed) }),
      el('th', { text: method, attrs: { scope: 'row' } }),
      el('td', {
        className: problem ? 'your-code-problem' : '',
        text: problem ? problem.message : failure === 'fine' ? 'none' : failure,
      }),
      el(
        'td',
        {},
        problem && problem.kind !== 'unstable' ? [] : [seeIt(href, mine, failure !== 'fine')],
      ),
      el('td', { text: fmtError(error) }),
      el('td', { text: ns === null || !Number.isFinite(ns) ? '—' : fmtCost(ns) }),
    ]);
  const seeIt = (href: string, mine: boolean, failed: boolean): HTMLAnchorElement => {
    const a = el('a', { text: failed ? 'see it fail' : 'open' }) as HTMLAnchorElement;
    a.href = href;
    a.target = '_blank';
    a.rel = 'noopener';
    a.title =
      (failed
        ? 'Opens this case on the Pool page, paused at the step before it failed, with the failure marked'
        : 'Opens this case on the Pool page, paused at the start') +
      (mine ? ', played by your code.' : ', played by the built-in method.');
    return a;
  };

  const sceneButton = (scene: string): HTMLButtonElement => {
    const b = el('button', {
      className: 'link-button',
      text: sceneTitle(scene),
      attrs: { type: 'button', title: 'Show this scene on the chart' },
    }) as HTMLButtonElement;
    b.addEventListener('click', () => show(scene as YourCodeRow['scene']));
    return b;
  };

  return results.flatMap((r) => [
    rowOf(
      r.scene,
      r.speed,
      'your code',
      r.failure,
      r.positionError,
      r.nsPerSimSecond,
      true,
      yourCodeHref(r),
      r.problem,
    ),
    ...COMPARE.flatMap((m) => {
      const b = lab.find(
        (x) => x.scene === r.scene && x.speed === r.speed && x.dt === r.dt && x.method === m,
      );
      return b
        ? [
            rowOf(
              b.scene,
              b.speed,
              m,
              b.outcome ?? b.failure,
              b.positionError,
              b.nsPerSimSecond,
              false,
              caseHref(b),
            ),
          ]
        : [];
    }),
  ]);
}

/** The saved IsCollidingWith and response (or their starters), compiled for the code worker. */
async function loadPrograms(): Promise<{
  programs: CompiledProgram[];
  starters: string[];
  problems: string[];
  unreadable: boolean;
}> {
  const storage = pageStorage();
  const { loadCode } = await import('../student/store');
  const { loadLanguage, starterFor } = await import('../student/language');
  const { compileIn } = await import('../student/checkTab');
  const programs: CompiledProgram[] = [];
  const starters: string[] = [];
  const problems: string[] = [];
  let unreadable = false;
  for (const ex of USE) {
    const language = loadLanguage(storage, ex);
    const saved = loadCode(storage, ex, language);
    if (saved.source === null)
      starters.push(ex === 'isColliding' ? 'IsCollidingWith' : 'the response');
    if (saved.notice) unreadable = true;
    const compiled = await compileIn(ex, saved.source ?? starterFor(ex, language), language);
    if (compiled.ok) programs.push(compiled.program);
    else problems.push(compiled.message);
  }
  return { programs, starters, problems, unreadable };
}

/** The status line once the cases are measured. */
function measuredStatus(
  results: readonly YourCodeRow[],
  starters: readonly string[],
  unreadable: boolean,
): string {
  const bad = results.filter((r) => r.problem && r.problem.kind !== 'unstable').length;
  return (
    (bad === 0
      ? `Measured ${results.length} cases.`
      : `Measured ${results.length - bad} of ${results.length} cases; ${bad} could not be measured (their rows say why).`) +
    (starters.length > 0
      ? ` No saved code for ${starters.join(' or ')}: the starter was used (write yours on the Pool page).`
      : '') +
    (unreadable
      ? ' Some saved code could not be read; the Pool page’s code panel keeps its text and offers it back.'
      : '')
  );
}

/** The "your code" section, after `after`. */
export function mountYourCode(after: Element, wiring: YourCodeWiring) {
  const { builtIn, changed, show } = wiring;
  const { section, run, status, body } = yourCodeSection();
  after.after(section);

  const results: YourCodeRow[] = [];
  const redraw = (): void => body.replaceChildren(...yourCodeRows(results, builtIn(), show));

  run.addEventListener('click', () => {
    void (async () => {
      run.disabled = true;
      results.length = 0;
      changed();
      status.textContent = 'Loading your code…';
      const { measureCells } = await import('./yourCodeRun');
      const { programs, starters, problems, unreadable } = await loadPrograms();
      try {
        if (problems.length > 0) {
          status.textContent = `Your code could not be loaded: ${problems.join(' ')}`;
          return;
        }
        const cells = YOUR_CODE_SCENES.flatMap((scene) =>
          YOUR_CODE_SPEEDS.map((speed) => ({ scene, speed, dt: YOUR_CODE_DT })),
        );
        await measureCells(cells, {
          programs,
          onRow: (row) => {
            results.push(row);
            changed();
          },
          onStatus: (text) => (status.textContent = text),
        });
        status.textContent = measuredStatus(results, starters, unreadable);
      } catch (err) {
        status.textContent = err instanceof Error ? err.message : String(err);
      } finally {
        run.disabled = false;
      }
    })();
  });

  return {
    redraw,
    results: (): readonly YourCodeRow[] => results,
    /** The measured cases of `scene` as chart rows (none until Measure your code has run). */
    pointRows: (scene: string): PointRow[] =>
      results
        .filter(
          (r) =>
            r.scene === scene &&
            Number.isFinite(r.positionError) &&
            Number.isFinite(r.nsPerSimSecond),
        )
        .map((r) => ({ ...yourCodePointRow(r), href: yourCodeHref(r) })),
  };
}
