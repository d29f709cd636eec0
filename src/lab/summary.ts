/**
 * The side-by-side cost ratios and the issue's targets, computed from one run's rows (so every
 * ratio compares cases measured in the same run, on the same machine). Shared by the bench and
 * the lab page.
 */
import { LAB_MAX_BOUNCES } from './names';
import type { MethodName } from './methods';
import type { Row } from './run';
import type { SceneId } from './scenes';

export type Ratio = Readonly<{
  scene: SceneId;
  a: MethodName;
  b: MethodName;
  /** Geometric mean of cost(a) / cost(b) over the (speed, dt) cells both ran. */
  mean: number;
  /** The largest cell ratio. */
  worst: number;
  cells: number;
}>;

/**
 * One target: `name`, `holds` and `detail` are the developer's wording (the bench prints them);
 * `goal` and `finding` say the same in plain words for the lab page, and `why` (for a target that
 * is not met) explains what the miss means, so a student does not read it as a broken program.
 */
export type Target = Readonly<{
  name: string;
  holds: boolean;
  detail: string;
  goal: string;
  finding: string;
  why?: string;
}>;

export type Summary = Readonly<{ ratios: Ratio[]; targets: Target[] }>;

/** Cases whose sensitivity is above this are chaotic: round-off alone grows past 1e-6 of the path. */
export const CHAOTIC_SENSITIVITY = 1e6;

const PAIRS: readonly [MethodName, MethodName][] = [
  ['swept', 'discrete'],
  ['auto', 'discrete'],
  ['swept', 'substep-8'],
  ['swept', 'matter-js-substep'],
  ['swept', 'planck-bullet'],
  ['matter-js', 'discrete'],
  ['planck', 'discrete'],
];

function cellKey(r: Row): string {
  return `${r.scene}|${r.speed}|${r.dt}`;
}

/** cost(a) / cost(b) per cell of `scene` where both have a finite cost. */
export function cellRatios(
  rows: readonly Row[],
  scene: SceneId,
  a: MethodName,
  b: MethodName,
): number[] {
  const bs = new Map<string, Row>();
  for (const r of rows) if (r.scene === scene && r.method === b) bs.set(cellKey(r), r);
  const out: number[] = [];
  for (const r of rows) {
    if (r.scene !== scene || r.method !== a) continue;
    const other = bs.get(cellKey(r));
    if (!other) continue;
    const q = r.nsPerSimSecond / other.nsPerSimSecond;
    if (Number.isFinite(q) && q > 0) out.push(q);
  }
  return out;
}

/**
 * cost(a) / cost(b) over the cells of `scene` where neither method failed: the like-for-like
 * comparison (a method that tunnels out of the table stops bouncing and so does less work).
 */
export function fairCellRatios(
  rows: readonly Row[],
  scene: SceneId,
  a: MethodName,
  b: MethodName,
): number[] {
  const fine = rows.filter((r) => r.failure === 'fine');
  return cellRatios(fine, scene, a, b);
}

/** "1 case" / "3 cases". */
function cases(n: number): string {
  return `${n} ${n === 1 ? 'case' : 'cases'}`;
}

const SCENE_WORDS: Record<SceneId, string> = {
  pong: 'Pong',
  'bounce-house': 'the bounce house',
  'paper-wall': 'the paper wall',
  'wedge-5': 'the 5° wedge',
  'wedge-15': 'the 15° wedge',
  'wedge-30': 'the 30° wedge',
  grazing: 'the grazing hits',
  'pool-break': 'the pool break',
};

/** A number for a sentence: two significant figures, no exponent below a million (30, 4.4, 0.62). */
function plain(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  return Math.abs(x) >= 1e6 || (x !== 0 && Math.abs(x) < 1e-3)
    ? x.toExponential(1)
    : Number(x.toPrecision(2)).toLocaleString('en-GB');
}

/** "2.5 times as long as" / "0.62 of the time of" for a cost ratio. */
function costWords(q: number): string {
  return q >= 1 ? `${plain(q)} times as long as` : `${plain(q)} of the time of`;
}

function geomean(xs: readonly number[]): number {
  return Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
}

function ratio(rows: readonly Row[], scene: SceneId, a: MethodName, b: MethodName): Ratio | null {
  const qs = cellRatios(rows, scene, a, b);
  if (qs.length === 0) return null;
  return { scene, a, b, mean: geomean(qs), worst: Math.max(...qs), cells: qs.length };
}

function fmt(x: number): string {
  return Number.isFinite(x)
    ? Math.abs(x) >= 100 || Math.abs(x) < 0.01
      ? x.toExponential(1)
      : x.toFixed(2)
    : String(x);
}

/** The exact methods let no ball through a wall or off the table. */
function cleanTarget(exact: readonly Row[]): Target {
  const bad = exact.filter((r) => r.tunnels > 0 || r.escapes > 0 || r.failure === 'error');
  return {
    name: 'swept and auto: zero tunnels and escapes',
    holds: bad.length === 0,
    detail: `${exact.length - bad.length}/${exact.length} cases clean`,
    goal: 'The exact methods (swept and auto) never let a ball through a wall or off the table.',
    finding:
      bad.length === 0
        ? `Met: no ball got through in any of the ${cases(exact.length)}.`
        : `Not met: a ball got through in ${bad.length} of the ${cases(exact.length)}.`,
    ...(bad.length > 0
      ? {
          why: `This would be a real bug in an exact method: open the cell on the maps to see it (${bad
            .slice(0, 3)
            .map((r) => `${r.method} in ${SCENE_WORDS[r.scene]} at ${r.speed} r/s`)
            .join('; ')}).`,
        }
      : {}),
  };
}

/** The exact methods follow the exact path to a millionth of the distance travelled. */
function positionTarget(exact: readonly Row[]): Target {
  const posBad = exact.filter((r) => !(r.positionError <= 1e-6 * r.pathLength));
  const chaotic = posBad.filter((r) => r.sensitivity > CHAOTIC_SENSITIVITY);
  const capped = posBad.filter(
    (r) => !(r.sensitivity > CHAOTIC_SENSITIVITY) && r.maxContactsPerStep >= LAB_MAX_BOUNCES,
  );
  const other = posBad.filter((r) => !chaotic.includes(r) && !capped.includes(r));
  return {
    name: 'swept and auto: position error ≤ 1e-6 of path length',
    holds: posBad.length === 0,
    detail:
      `${exact.length - posBad.length}/${exact.length} cases within; of the ${posBad.length} misses, ` +
      `${chaotic.length} are chaotic (a 1e-12 r nudge of the exact solution grows by more than ` +
      `${CHAOTIC_SENSITIVITY.toExponential(0)}×), ${capped.length} have ${LAB_MAX_BOUNCES} or more ` +
      `exact bounces in one step (the bounce cap binds), ${other.length} other` +
      (other.length > 0
        ? ` (${other
            .slice(0, 4)
            .map((r) => `${r.method} ${r.scene} ${r.speed} r/s dt ${r.dt.toPrecision(3)}`)
            .join('; ')})`
        : ''),
    goal: 'The exact methods follow the exact path: off by no more than a millionth of the distance the ball travels.',
    finding:
      posBad.length === 0
        ? `Met in all ${cases(exact.length)}.`
        : `Met in ${exact.length - posBad.length} of the ${cases(exact.length)}.`,
    ...(posBad.length > 0
      ? {
          why: [
            chaotic.length > 0
              ? `${cases(chaotic.length)} ${chaotic.length === 1 ? 'is' : 'are'} chaotic: moving the start by a trillionth of a radius moves the exact answer by more than a millionth of a radius later on, so no computer arithmetic can follow the path that closely (the ball is still never lost).`
              : '',
            capped.length > 0
              ? `${cases(capped.length)} bounce${capped.length === 1 ? 's' : ''} ${LAB_MAX_BOUNCES} times or more within one time step; the method stops there for the rest of that step, by design, and falls behind the exact path.`
              : '',
            other.length > 0
              ? `${cases(other.length)} ${other.length === 1 ? 'has' : 'have'} no such excuse and need${other.length === 1 ? 's' : ''} a closer look.`
              : '',
          ]
            .filter((x) => x !== '')
            .join(' '),
        }
      : {}),
  };
}

/** The exact methods keep the energy to a billionth per bounce. */
function energyTarget(exact: readonly Row[]): Target {
  const energyBad = exact.filter((r) => !(r.energyDrift <= 1e-9 * Math.max(1, r.bounces)));
  return {
    name: 'swept and auto: energy drift ≤ 1e-9 per bounce',
    holds: energyBad.length === 0,
    detail: `${exact.length - energyBad.length}/${exact.length} cases within; worst drift ${fmt(Math.max(...exact.map((r) => r.energyDrift)))}`,
    goal: 'The exact methods keep the energy: with perfect bounces it changes by less than a billionth per bounce.',
    finding:
      energyBad.length === 0
        ? `Met in all ${cases(exact.length)};${Math.max(...exact.map((r) => r.energyDrift)) === 0 ? ' the energy did not change at all.' : ` the largest change was ${fmt(Math.max(...exact.map((r) => r.energyDrift)))} of the starting energy.`}`
        : `Met in ${exact.length - energyBad.length} of the ${cases(exact.length)}.`,
    ...(energyBad.length > 0
      ? {
          why: 'An exact bounce keeps the speed, so a change in energy points to a bug: open those cells on the maps.',
        }
      : {}),
  };
}

/** The exact methods never stick to a wall. */
function stickTarget(exact: readonly Row[]): Target {
  const stickBad = exact.filter((r) => r.sticks > 0);
  return {
    name: 'swept and auto: zero sticking',
    holds: stickBad.length === 0,
    detail: `${exact.length - stickBad.length}/${exact.length} cases without a stick`,
    goal: 'The exact methods never stick to a wall (hit the same wall again and again).',
    finding:
      stickBad.length === 0
        ? `Met: no sticking in any of the ${cases(exact.length)}.`
        : `Not met: sticking in ${stickBad.length} of the ${cases(exact.length)}.`,
    ...(stickBad.length > 0
      ? {
          why: 'An exact bounce always leaves the wall, so this points to a bug: open those cells on the maps.',
        }
      : {}),
  };
}

type FindRatio = (scene: SceneId, a: MethodName, b: MethodName) => Ratio | undefined;

/** Swept's cost against the worksheet's discrete method on Pong and the pool break. */
function discreteCostTargets(rows: readonly Row[], find: FindRatio): Target[] {
  const targets: Target[] = [];
  for (const [scene, limit] of [
    ['pong', 2],
    ['pool-break', 3],
  ] as const) {
    const q = find(scene, 'swept', 'discrete');
    if (q) {
      const fair = fairCellRatios(rows, scene, 'swept', 'discrete');
      const fairMean = fair.length > 0 ? geomean(fair) : NaN;
      targets.push({
        name: `swept costs ≤ ${limit}× discrete on ${scene}`,
        holds: q.mean <= limit,
        detail: `swept/discrete = ${fmt(q.mean)}× (geometric mean of ${q.cells} cells; worst ${fmt(q.worst)}×)`,
        goal: `Exact collisions are affordable: swept takes at most ${limit} times as long as the worksheet's discrete method on ${SCENE_WORDS[scene]}.`,
        finding:
          `${q.mean <= limit ? 'Met' : 'Not met over every case'}: swept took ${costWords(q.mean)} discrete (average of ${cases(q.cells)}).` +
          (fair.length > 0
            ? ` On the ${cases(fair.length)} where both were right, swept took ${costWords(fairMean)} discrete.`
            : ''),
        ...(q.mean <= limit
          ? {}
          : {
              why:
                'Once discrete lets the ball through a wall, the ball flies off and has nothing left to bounce off, so discrete has less work to do than swept, which computes every bounce. Compare them where both are right' +
                (fair.length > 0
                  ? ` (${fmt(fairMean)} times above).`
                  : ': a run with slower cases shows it.'),
            }),
      });
    }
  }
  return targets;
}

/** Swept against eight substeps a frame, scene by scene. */
function substepTargets(ratios: readonly Ratio[]): Target[] {
  const targets: Target[] = [];
  const vs8 = ratios.filter((q) => q.a === 'swept' && q.b === 'substep-8');
  if (vs8.length > 0) {
    const worse = vs8.filter((q) => !(q.mean < 1));
    targets.push({
      name: 'swept cheaper than substep-8 everywhere',
      holds: worse.length === 0,
      detail: vs8.map((q) => `${q.scene} ${fmt(q.mean)}×`).join(', '),
      goal: 'Exact collisions cost less than the usual fix, 8 small steps per frame (substep-8), on every scene.',
      finding:
        worse.length === 0
          ? `Met on ${vs8.length === 1 ? 'the 1 scene' : `all ${vs8.length} scenes`} run.`
          : `Met on ${vs8.length - worse.length} of ${vs8.length} scenes; swept took longer on ${worse.map((q) => `${SCENE_WORDS[q.scene]} (${plain(q.mean)} times as long)`).join(', ')}.`,
      ...(worse.length === 0
        ? {}
        : {
            why: 'Where swept costs more, the balls are fast: swept computes every one of many bounces, while substep-8 tunnels through walls and skips them. It is a price for being right, not a bug.',
          }),
    });
  }
  return targets;
}

/** Swept against the game engines' own fixes for tunnelling, in time and in error. */
function engineTargets(rows: readonly Row[], find: FindRatio): Target[] {
  const targets: Target[] = [];
  for (const scene of ['bounce-house', 'paper-wall'] as const) {
    for (const engine of ['matter-js-substep', 'planck-bullet'] as const) {
      const q = find(scene, 'swept', engine);
      if (!q) continue;
      // Errors compared cell by cell: in how many cells is swept's error the lower one.
      const theirs = new Map<string, number>();
      for (const r of rows) {
        if (r.scene === scene && r.method === engine) theirs.set(cellKey(r), r.positionError);
      }
      let lower = 0;
      let cells = 0;
      for (const r of rows) {
        if (r.scene !== scene || r.method !== 'swept') continue;
        const other = theirs.get(cellKey(r));
        if (other === undefined) continue;
        cells++;
        if (r.positionError <= other) lower++;
      }
      targets.push({
        name: `swept faster than ${engine} on ${scene}, at lower error`,
        holds: q.mean < 1 && lower === cells,
        detail: `swept/${engine} = ${fmt(q.mean)}× (worst cell ${fmt(q.worst)}×); swept's position error is no higher in ${lower}/${cells} cells`,
        goal: `On ${SCENE_WORDS[scene]}, swept is faster than the game engine ${engine} and never less accurate.`,
        finding:
          `${q.mean < 1 && lower === cells ? 'Met' : 'Not met'}: swept took ${costWords(q.mean)} ${engine}, ` +
          `and was at least as accurate in ${lower} of ${cases(cells)}.`,
        ...(q.mean < 1 && lower === cells
          ? {}
          : {
              why:
                lower < cells
                  ? 'Where the engine looks more accurate the case is usually chaotic: both are as far off as the room is wide, and which one is "closer" is luck.'
                  : `Here the engine was cheaper in this run; timings in a browser are noisy, so run it again to compare.`,
            }),
      });
    }
  }
  return targets;
}

export function summarise(rows: readonly Row[]): Summary {
  const scenes = [...new Set(rows.map((r) => r.scene))];
  const ratios: Ratio[] = [];
  for (const scene of scenes) {
    for (const [a, b] of PAIRS) {
      const q = ratio(rows, scene, a, b);
      if (q) ratios.push(q);
    }
  }
  const find: FindRatio = (scene, a, b) =>
    ratios.find((q) => q.scene === scene && q.a === a && q.b === b);
  const exact = rows.filter((r) => r.method === 'swept' || r.method === 'auto');
  const targets: Target[] = [
    ...(exact.length > 0
      ? [cleanTarget(exact), positionTarget(exact), energyTarget(exact), stickTarget(exact)]
      : []),
    ...discreteCostTargets(rows, find),
    ...substepTargets(ratios),
    ...engineTargets(rows, find),
  ];
  return { ratios, targets };
}
