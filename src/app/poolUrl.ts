/**
 * The pool page's URL state, so a teacher (or the lab) can share one exact collision:
 *
 *   pool.html?scene=worksheet&ball=-4,-1&v=6,0.5&r=0.5&wall=3,-3,5,3
 *            &walls=ax,ay,bx,by;ax,ay,bx,by&method=swept&substeps=4&dt=0.01&paused=1
 *
 * `wall` is the wall with the draggable handles (a = bottom, b = top); `walls` are extra walls
 * (lab cases). `table=minx,miny,maxx,maxy` is optional; without it the view fits the walls.
 * `scene=pool` opens the full table instead (method, substeps, dt and paused apply to it too);
 * with `balls=…` (see pool/tableLink.ts, written by `encodeTableUrl`) it is that exact table, and
 * `rules=lab` (or `R,P,eBall,eCushion`) gives it other rules than the pool table's own.
 *
 * Both scenes take `mark=KIND,x,y[,fx,fy]` (KIND tunnel, stuck, escaped or energy: a marker such
 * as "tunnelled here" drawn at world point x,y, with the view framed on it and on fx,fy when
 * given) and `steps=K` (advance K
 * fixed steps after loading, then stay paused): the lab's links open a case at the step before it
 * failed, with the failure marked.
 *
 * DOM-free: it runs in node, in a worker and on the page.
 */
import type { Method, Segment, Vec2 } from '../physics';
import {
  DEFAULT_WORKSHEET_SPEC,
  MAX_DT,
  MAX_EXTRA_WALLS,
  MAX_SUBSTEPS,
  METHODS,
  MIN_DT,
  SPEED_LIMIT,
  WORLD_LIMIT,
  type FullWorksheetSpec,
  type WorksheetSpec,
  resolveWorksheetSpec,
} from '../sim/worksheet';
import { DEFAULT_TABLE_DT, DEFAULT_TABLE_RULES } from '../sim/pool';
import type { TableRules, TableState } from '../sim/pool';
import { type GuideStepId, readGuideParam } from './guide/ids';
import { ParamReader, parseNumber } from './params';
import { decodeTable, num, parseRules, tableParams } from './pool/tableLink';

export type PoolScene = 'worksheet' | 'pool';

/** What a link's marker says went wrong at that point. */
export const MARK_KINDS = ['tunnel', 'stuck', 'escaped', 'energy'] as const;
export type MarkKind = (typeof MARK_KINDS)[number];
/**
 * `focus`, when given, is a second point the view is framed on with the mark (the lab's table
 * cases: the ball that is about to fail); without it the page frames the mark and the cue ball.
 */
export type Mark = Readonly<{ kind: MarkKind; at: Vec2; focus?: Vec2 }>;

/** `KIND,x,y[,fx,fy]`: the `mark=` value, numbers that read back exactly. */
export function markText(mark: Mark): string {
  return `${mark.kind},${pair(mark.at)}${mark.focus ? `,${pair(mark.focus)}` : ''}`;
}

/** Most steps a link may ask for (they run in chunks; a bigger K is a typo or an attack). */
export const MAX_LINK_STEPS = 200_000;

/** What a link may add to either scene. */
export type LinkExtras = Readonly<{ mark?: Mark; steps?: number; paused?: boolean }>;

/** What the URL asked for, with every problem found, one sentence each. */
export type ParsedPoolUrl = Readonly<{
  scene: PoolScene;
  spec: FullWorksheetSpec; // the default scene when anything in it was bad
  problems: readonly string[];
  fellBack: boolean; // true when a bad value made us show the default worksheet scene
  /** Which parameters were present (so the table scene can take method/substeps/dt/paused). */
  given: Readonly<{ method: boolean; substeps: boolean; dt: boolean; paused: boolean }>;
  /** The table's fixed step: `dt` when the link gave a good one, else the table's default. */
  tableDt: number;
  /** The exact table from `balls=…`, or null for a fresh rack. */
  table: TableState | null;
  mark: Mark | null;
  /** Fixed steps to run after loading (then paused); 0 for none. */
  steps: number;
  /** The table's rules (`rules=`; src/app/pool/tableLink.ts): the default table without it. */
  rules: TableRules;
  /**
   * The guide step `guide=` opens (src/app/guide/ids.ts; an unknown id: the first step), kept in
   * the address while the guide loads and then while it shows a step; null without `guide`.
   */
  guide: GuideStepId | null;
}>;

function extrasParams(extras: LinkExtras): string[] {
  const parts: string[] = [];
  if (extras.paused !== undefined) parts.push(`paused=${extras.paused ? 1 : 0}`);
  if (extras.steps !== undefined && extras.steps > 0) parts.push(`steps=${extras.steps}`);
  if (extras.mark) parts.push(`mark=${markText(extras.mark)}`);
  return parts;
}

/**
 * The query string that opens this exact table in pool.html: `'pool.html' + encodeTableUrl(s)`.
 * Every position and velocity reads back as the same double. `extras` adds paused, steps, mark.
 */
export function encodeTableUrl(state: TableState, extras: LinkExtras = {}): string {
  return `?${['scene=pool', ...tableParams(state), ...extrasParams(extras)].join('&')}`;
}

function pair(v: Vec2): string {
  return `${num(v.x)},${num(v.y)}`;
}

function seg(s: Segment): string {
  return `${pair(s.a)},${pair(s.b)}`;
}

/**
 * The query string (starting with '?') that opens `spec` in the worksheet debugger of pool.html.
 * Stable signature, used by the lab: `'pool.html' + encodeWorksheetUrl(spec)`. Only the fields
 * given are written (the rest take their defaults when parsed); numbers round-trip exactly.
 */
export function encodeWorksheetUrl(spec: WorksheetSpec, extras: LinkExtras = {}): string {
  const parts = [`scene=worksheet`, `ball=${pair(spec.ball)}`];
  if (spec.velocity) parts.push(`v=${pair(spec.velocity)}`);
  if (spec.radius !== undefined) parts.push(`r=${num(spec.radius)}`);
  if (spec.wall) parts.push(`wall=${seg(spec.wall)}`);
  if (spec.walls && spec.walls.length > 0) parts.push(`walls=${spec.walls.map(seg).join(';')}`);
  if (spec.method) parts.push(`method=${spec.method}`);
  if (spec.substeps !== undefined) parts.push(`substeps=${num(spec.substeps)}`);
  if (spec.dt !== undefined) parts.push(`dt=${num(spec.dt)}`);
  if (spec.paused !== undefined) parts.push(`paused=${spec.paused ? 1 : 0}`);
  if (spec.table) parts.push(`table=${pair(spec.table.min)},${pair(spec.table.max)}`);
  const { paused: _paused, ...rest } = extras; // the spec's own paused wins
  void _paused;
  parts.push(...extrasParams(spec.paused === undefined ? extras : rest));
  return `?${parts.join('&')}`;
}

const COORD = { min: -WORLD_LIMIT, max: WORLD_LIMIT } as const;

/** Four numbers "ax,ay,bx,by" within the world, or a reason. */
function parseFour(text: string): readonly [number, number, number, number] | string {
  const parts = text.split(',');
  if (parts.length !== 4) return 'expected four numbers "ax,ay,bx,by"';
  const out: number[] = [];
  for (const p of parts) {
    const n = parseNumber(p, COORD);
    if (typeof n !== 'number')
      return `expected four numbers from ${-WORLD_LIMIT} to ${WORLD_LIMIT}`;
    out.push(n);
  }
  return [out[0] ?? 0, out[1] ?? 0, out[2] ?? 0, out[3] ?? 0];
}

function parseSegment(text: string): Segment | string {
  const f = parseFour(text);
  if (typeof f === 'string') return f;
  const s = { a: { x: f[0], y: f[1] }, b: { x: f[2], y: f[3] } };
  if (s.a.x === s.b.x && s.a.y === s.b.y) return 'a wall with a = b has no direction';
  return s;
}

/** `wall=ax,ay,bx,by`, or `fallback` (and a problem) when it is bad. */
function readWall(p: ParamReader, fallback: Segment): Segment {
  const text = p.raw('wall');
  if (text === undefined) return fallback;
  const s = parseSegment(text);
  if (typeof s !== 'string') return s;
  p.reject('wall', text, s, seg(fallback));
  return fallback;
}

/** `walls=ax,ay,bx,by;…`: the extra walls, none when absent or bad (with a problem). */
function readWalls(p: ParamReader): readonly Segment[] {
  const text = p.raw('walls');
  if (text === undefined || text === '') return [];
  const items = text.split(';');
  const parsed: Segment[] = [];
  let bad: string | null =
    items.length > MAX_EXTRA_WALLS ? `at most ${MAX_EXTRA_WALLS} walls` : null;
  for (let i = 0; bad === null && i < items.length; i++) {
    const s = parseSegment(items[i] ?? '');
    if (typeof s === 'string') bad = `wall ${i + 1}: ${s}`;
    else parsed.push(s);
  }
  if (bad === null) return parsed;
  p.reject('walls', text, bad, 'no extra walls');
  return [];
}

/** `table=minx,miny,maxx,maxy`: the worksheet's view rectangle, or undefined (a fitted view). */
function readView(p: ParamReader): FullWorksheetSpec['table'] | undefined {
  const text = p.raw('table');
  if (text === undefined) return undefined;
  const f = parseFour(text);
  if (typeof f === 'string') p.reject('table', text, f, 'a fitted view');
  else if (!(f[2] > f[0] && f[3] > f[1]))
    p.reject('table', text, 'expected max > min on both axes', 'a fitted view');
  else return { min: { x: f[0], y: f[1] }, max: { x: f[2], y: f[3] } };
  return undefined;
}

/** `mark=KIND,x,y[,fx,fy]`, or null (with a problem when it was there but bad). */
function readMark(p: ParamReader): Mark | null {
  const value = p.raw('mark');
  if (value === undefined) return null;
  const [kind, ...coords] = value.split(',');
  const n = coords.map((c) => parseNumber(c, COORD));
  if (
    (coords.length === 2 || coords.length === 4) &&
    (MARK_KINDS as readonly string[]).includes(kind ?? '') &&
    n.every((v) => typeof v === 'number')
  ) {
    const [x, y, fx, fy] = n as number[];
    return {
      kind: kind as MarkKind,
      at: { x: x!, y: y! },
      ...(fx !== undefined && fy !== undefined ? { focus: { x: fx, y: fy } } : {}),
    };
  }
  p.reject(
    'mark',
    value,
    `expected "KIND,x,y" (or "KIND,x,y,fx,fy") with KIND one of ${MARK_KINDS.join(', ')}`,
    'no mark',
  );
  return null;
}

/** The exact table of `balls=…` (with tally, clock, phase) on the table scene, or null. */
function readTableState(
  p: ParamReader,
  scene: PoolScene,
  options: Parameters<typeof decodeTable>[1],
): TableState | null {
  const balls = p.raw('balls');
  const tally = p.raw('tally');
  const clock = p.raw('clock');
  const phase = p.raw('phase');
  if (scene !== 'pool' || balls === undefined) return null;
  try {
    return decodeTable(
      {
        balls,
        ...(tally !== undefined ? { tally } : {}),
        ...(clock !== undefined ? { clock } : {}),
        ...(phase !== undefined ? { phase } : {}),
      },
      options,
    );
  } catch (err) {
    p.problems.push(
      `Ignored the table in the link (${(err as Error).message}); showing a fresh rack.`,
    );
    return null;
  }
}

/**
 * Reads the pool page's URL. Never throws. Any bad scene value (NaN, out of range, a negative
 * radius, a wall with a = b, garbage) gives the default worksheet scene and a problem saying
 * what was ignored; unknown parameters are reported and otherwise ignored.
 */
export function parseWorksheetUrl(search: string): ParsedPoolUrl {
  const p = new ParamReader(search);
  const d = DEFAULT_WORKSHEET_SPEC;
  const scene = p.oneOf('scene', ['worksheet', 'pool'] as const, 'worksheet');
  const before = p.problems.length;
  const ball = p.vector('ball', d.ball, COORD);
  const velocity = p.vector('v', d.velocity, { min: -SPEED_LIMIT, max: SPEED_LIMIT });
  const radius = p.number('r', d.radius, { min: 1e-9, max: WORLD_LIMIT });
  const wall = readWall(p, d.wall);
  const walls = readWalls(p);
  const table = readView(p);
  const method: Method = p.oneOf('method', METHODS, d.method);
  const substeps = p.number('substeps', d.substeps, { min: 1, max: MAX_SUBSTEPS, integer: true });
  const dt = p.number('dt', d.dt, { min: MIN_DT, max: MAX_DT });
  const paused = p.boolean('paused', d.paused);
  const given = {
    method: p.has('method'),
    substeps: p.has('substeps'),
    dt: p.has('dt'),
    paused: p.has('paused'),
  };
  const sceneProblems = p.problems.length > before;
  const dtText = p.raw('dt');
  const tableDt =
    dtText !== undefined && typeof parseNumber(dtText, { min: MIN_DT, max: MAX_DT }) === 'number'
      ? dt
      : DEFAULT_TABLE_DT;
  const steps = p.number('steps', 0, { min: 0, max: MAX_LINK_STEPS, integer: true });
  const mark = readMark(p);
  let rules: TableRules = DEFAULT_TABLE_RULES;
  const rulesValue = p.raw('rules');
  if (rulesValue !== undefined) {
    const r = parseRules(rulesValue);
    if ('error' in r) p.reject('rules', rulesValue, r.error, 'the pool table');
    else rules = r;
  }
  const tableState = readTableState(p, scene, { method, substeps, dt: tableDt, rules });
  p.has('guide'); // its notice is the guide's own (src/app/guide/url.ts)
  const guide = readGuideParam(search)?.id ?? null;
  p.reportUnknown();
  const problems = [...p.problems];

  // Only geometry that was given makes a custom scene; otherwise the default table is kept.
  const custom = ['ball', 'v', 'r', 'wall', 'walls', 'table'].some((k) => p.has(k));
  let spec: FullWorksheetSpec = { ...d, method, substeps, dt, paused };
  let fellBack = false;
  if (sceneProblems) {
    fellBack = true;
    spec = d;
  } else if (custom) {
    try {
      spec = resolveWorksheetSpec({
        ball,
        velocity,
        radius,
        wall,
        walls,
        method,
        substeps,
        dt,
        paused,
        ...(table ? { table } : {}),
      });
    } catch (err) {
      problems.push(`Ignored the scene in the URL (${(err as Error).message}).`);
      fellBack = true;
      spec = d;
    }
  }
  if (fellBack) problems.push('Showing the default worksheet scene instead.');
  return {
    scene,
    spec,
    problems,
    fellBack,
    given,
    tableDt,
    table: tableState,
    mark,
    steps,
    rules,
    guide,
  };
}
