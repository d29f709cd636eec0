/**
 * The full table's whole state in a link, so a reload (or a lab cell) gives the same positions
 * to the bit: every ball's position and velocity as the shortest decimal that reads back as the
 * same double (`String(n)`), which balls are in which pocket, and the tallies.
 *
 *   ?scene=pool&method=swept&substeps=4&dt=0.008333333333333333&paused=1
 *    &balls=0:-0.635,0;1:0.635,0.01:0.3,-0.2;5:p3;7:e&tally=1,1,1,0,0&clock=1.25,150&phase=rolling
 *
 * `balls`: one item per ball, `id:x,y` at rest or `id:x,y:vx,vy` moving, with `:pN` after it
 * when it is in pocket N, or `:e` when it escaped through a cushion. `tally` = shots, potted, racks, escapes, capped
 * steps; `clock` = time (s), steps, time lost to capped steps (s). The table geometry is the standard one (not in the link).
 * `rules` (src/sim/pool TableRules) is written only when they are not the table's default:
 * `rules=lab` for LAB_TABLE_RULES (the lab's break: closed, frictionless, e = 1), otherwise
 * `rules=R,P,eBall,eCushion` (R rolling and P pockets as 1 or 0, the restitutions as numbers).
 * DOM-free.
 */
import { METHODS, type Method, type Vec2 } from '../../physics';
import {
  type PoolBall,
  type PoolPhase,
  type TableRules,
  type TableState,
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  MAX_TABLE_SPEED,
  checkRules,
  maxOverlap,
  rackBreak,
  sameRules,
} from '../../sim/pool';
import { insideArea } from '../../sim/pool';
import { parseNumber } from '../params';

/** Shortest decimal text that reads back as the same number ('+' is escaped for URLs). */
export function num(n: number): string {
  if (Object.is(n, -0)) return '-0'; // String(-0) is "0": keep the sign, to the bit
  return String(n).replace('+', '%2B');
}

const PHASES: readonly PoolPhase[] = ['aiming', 'rolling', 'ballInHand'];

function ballItem(b: PoolBall): string {
  const at = `${b.id}:${num(b.position.x)},${num(b.position.y)}`;
  const v = b.velocity;
  const moving = v.x === 0 && v.y === 0 ? at : `${at}:${num(v.x)},${num(v.y)}`;
  // A potted ball keeps where it dropped (the snapshot shows it), so a reload is the same.
  if (b.escaped) return `${moving}:e`;
  if (b.pocketed) return `${moving}:p${b.pocket ?? 0}`;
  return moving;
}

/** The `rules=` value for `rules`, or null for the default table (which writes nothing). */
export function rulesText(rules: TableRules | undefined): string | null {
  if (rules === undefined || sameRules(rules, DEFAULT_TABLE_RULES)) return null;
  if (sameRules(rules, LAB_TABLE_RULES)) return 'lab';
  const bit = (b: boolean) => (b ? '1' : '0');
  return [
    bit(rules.rolling),
    bit(rules.pockets),
    num(rules.ballRestitution),
    num(rules.cushionRestitution),
  ].join(',');
}

/** The rules a `rules=` value names, or a reason it names none. */
export function parseRules(text: string): TableRules | { error: string } {
  if (text === 'lab') return LAB_TABLE_RULES;
  if (text === 'table') return DEFAULT_TABLE_RULES;
  const parts = text.split(',');
  const bits = parts.slice(0, 2).map((b) => (b === '1' ? true : b === '0' ? false : null));
  const e = parts.slice(2).map((x) => parseNumber(x, { min: 0, max: 1 }));
  if (parts.length !== 4 || bits.includes(null) || e.some((x) => typeof x !== 'number')) {
    return {
      error:
        'expected lab, table, or "R,P,eBall,eCushion" (rolling and pockets 1 or 0, restitutions from 0 to 1)',
    };
  }
  return checkRules({
    rolling: bits[0],
    pockets: bits[1],
    ballRestitution: e[0],
    cushionRestitution: e[1],
  });
}

/**
 * The fastest ball a link may hold: the table's own limit, or twice it under other rules (the
 * lab's fastest cell, 60000 radii per second, is 1714 m/s on this table).
 */
export function linkSpeedLimit(rules: TableRules): number {
  return sameRules(rules, DEFAULT_TABLE_RULES) ? MAX_TABLE_SPEED : 2 * MAX_TABLE_SPEED;
}

/** The query parts (no '?') that hold `state`; `encodeTableUrl` adds the scene and options. */
export function tableParams(state: TableState): string[] {
  const rules = rulesText(state.rules);
  return [
    ...(rules === null ? [] : [`rules=${rules}`]),
    `method=${state.method}`,
    `substeps=${state.substeps}`,
    `dt=${num(state.dt)}`,
    `balls=${state.balls.map(ballItem).join(';')}`,
    `tally=${[state.shots, state.potted, state.racks, state.escapes, state.cappedSteps].join(',')}`,
    `clock=${num(state.time)},${state.steps},${num(state.lostTime)}`,
    `phase=${state.phase}`,
  ];
}

/** What a link's table parameters say, before they are checked against the table. */
export type TableLinkText = Readonly<{
  balls: string;
  tally?: string;
  clock?: string;
  phase?: string;
}>;

const ANY = {} as const;

function pairOf(text: string, field: string): Vec2 {
  const parts = text.split(',');
  const x = parts.length === 2 ? parseNumber(parts[0] ?? '', ANY) : null;
  const y = parts.length === 2 ? parseNumber(parts[1] ?? '', ANY) : null;
  if (typeof x !== 'number' || typeof y !== 'number') {
    throw new RangeError(`${field}: expected two numbers "x,y", got "${text.slice(0, 40)}"`);
  }
  return { x, y };
}

function wholeNumbers(text: string, field: string, count: number): number[] {
  const parts = text.split(',');
  const out = parts.map((p) => parseNumber(p, { min: 0, integer: true }));
  if (parts.length !== count || out.some((n) => typeof n !== 'number')) {
    throw new RangeError(`${field}: expected ${count} whole numbers ≥ 0`);
  }
  return out as number[];
}

/**
 * The table state a link describes, on the standard table with `method`, `substeps`, `dt` and
 * `rules` (default: the table's own). RangeError naming what is wrong: a missing or repeated
 * ball, a number that is not one, a ball off the cloth, a speed over linkSpeedLimit, and on the
 * default table balls overlapping by more than half a radius. Under other rules (a lab case)
 * overlaps are kept: the lab's discrete methods leave them, and the link must open that moment.
 */
export function decodeTable(
  link: TableLinkText,
  options: Readonly<{ method: Method; substeps: number; dt: number; rules?: TableRules }>,
): TableState {
  if (!(METHODS as readonly string[]).includes(options.method)) {
    throw new RangeError(`unknown method ${options.method}`);
  }
  const base = rackBreak(options);
  const maxSpeed = linkSpeedLimit(base.rules);
  const byId = new Map<number, PoolBall>();
  const items = link.balls.split(';');
  for (const item of items) {
    const parts = item.split(':');
    const id = parseNumber(parts[0] ?? '', { min: 0, max: 15, integer: true });
    const template = typeof id === 'number' ? base.balls.find((b) => b.id === id) : undefined;
    const tail = parts[parts.length - 1] ?? '';
    const flag = /^(p\d+|e)$/.test(tail) ? tail : null;
    const nums = parts.slice(1, flag ? -1 : undefined);
    if (typeof id !== 'number' || !template || nums.length < 1 || nums.length > 2) {
      throw new RangeError(
        `balls: bad item "${item.slice(0, 40)}" (expected id:x,y[:vx,vy][:pN|:e])`,
      );
    }
    if (byId.has(id)) throw new RangeError(`balls: ball ${id} is listed twice`);
    const position = pairOf(nums[0] ?? '', `balls: ball ${id}`);
    const velocity =
      nums[1] === undefined ? { x: 0, y: 0 } : pairOf(nums[1], `balls: ball ${id} velocity`);
    if (Math.hypot(velocity.x, velocity.y) > maxSpeed) {
      throw new RangeError(`balls: ball ${id} is faster than ${maxSpeed} m/s`);
    }
    if (Math.abs(position.x) > 10 || Math.abs(position.y) > 10) {
      throw new RangeError(
        `balls: ball ${id} at (${position.x}, ${position.y}) is far off the table`,
      );
    }
    let ball: PoolBall;
    if (flag === 'e') {
      ball = { ...template, position, velocity, pocketed: true, escaped: true, pocket: null };
    } else if (flag) {
      const pocket = Number(flag.slice(1));
      if (pocket >= base.table.pockets.length) {
        throw new RangeError(
          `balls: ball ${id} is in pocket ${pocket}; the table has ${base.table.pockets.length}`,
        );
      }
      ball = { ...template, position, velocity, pocketed: true, pocket };
    } else {
      if (!insideArea(base.table, position)) {
        throw new RangeError(
          `balls: ball ${id} at (${position.x}, ${position.y}) is off the cloth`,
        );
      }
      ball = { ...template, position, velocity };
    }
    byId.set(id, ball);
  }
  for (const b of base.balls) {
    if (!byId.has(b.id)) throw new RangeError(`balls: ball ${b.id} is missing`);
  }
  const balls = base.balls.map((b) => byId.get(b.id) as PoolBall);
  const [shots, potted, racks, escapes, cappedSteps] = link.tally
    ? wholeNumbers(link.tally, 'tally', 5)
    : [0, 0, 1, 0, 0];
  let time = 0;
  let steps = 0;
  let lostTime = 0;
  if (link.clock) {
    const parts = link.clock.split(',');
    const tn = parseNumber(parts[0] ?? '', { min: 0 });
    const sn = parseNumber(parts[1] ?? '', { min: 0, integer: true });
    const ln = parts[2] === undefined ? 0 : parseNumber(parts[2], { min: 0 });
    if (
      typeof tn !== 'number' ||
      typeof sn !== 'number' ||
      typeof ln !== 'number' ||
      parts.length > 3
    ) {
      throw new RangeError('clock: expected "time,steps[,lostTime]", all ≥ 0');
    }
    time = tn;
    steps = sn;
    lostTime = ln;
  }
  const moving = balls.some((b) => !b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0));
  const phase = (link.phase ?? (moving ? 'rolling' : 'aiming')) as PoolPhase;
  if (!PHASES.includes(phase)) throw new RangeError(`phase must be one of ${PHASES.join(', ')}`);
  if (moving && phase !== 'rolling') throw new RangeError(`phase is ${phase} but balls are moving`);
  const state: TableState = {
    ...base,
    balls,
    time,
    steps,
    lostTime,
    shots: shots ?? 0,
    potted: potted ?? 0,
    racks: racks ?? 1,
    escapes: escapes ?? 0,
    cappedSteps: cappedSteps ?? 0,
    phase,
  };
  const r = base.table.dimensions.ballRadius;
  if (sameRules(base.rules, DEFAULT_TABLE_RULES) && maxOverlap(state) > r / 2) {
    throw new RangeError(
      'balls: two balls (or a ball and a cushion) overlap by more than half a radius',
    );
  }
  return state;
}
