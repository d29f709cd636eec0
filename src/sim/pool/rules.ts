/**
 * The table's rules: which effects stepTable applies on top of advanceBalls. The default is the
 * pool page's table (rolling deceleration, six pockets, e = 0.95 ball–ball, 0.8 ball–cushion);
 * LAB_TABLE_RULES is the lab's `pool-break` (closed, frictionless, e = 1), so the lab and the
 * pool page run one code path on one geometry and a lab cell's balls can be opened on the table.
 */
import type { Segment } from '../../physics';
import { POOL_PHYSICS } from './model';
import type { TableGeometry } from './table';

export type TableRules = Readonly<{
  /** Rolling deceleration (POOL_PHYSICS) once per step, and stopping below stopSpeed. */
  rolling: boolean;
  /**
   * true: a centre crossing a pocket mouth drops into that pocket. false: each mouth is a cushion
   * too (the walls are the 18 cushions then the 6 mouths), so the table is closed and a centre
   * crossing any edge of the playing area has escaped.
   */
  pockets: boolean;
  /** Ball–ball restitution, in [0, 1]. */
  ballRestitution: number;
  /** Ball–cushion restitution, in [0, 1]. */
  cushionRestitution: number;
}>;

/** Today's table exactly (the determinism hashes are of this). */
export const DEFAULT_TABLE_RULES: TableRules = {
  rolling: true,
  pockets: true,
  ballRestitution: POOL_PHYSICS.ballRestitution,
  cushionRestitution: POOL_PHYSICS.cushionRestitution,
};

/** The lab's break: no rolling, no pockets (mouths closed), e = 1 for balls and cushions. */
export const LAB_TABLE_RULES: TableRules = {
  rolling: false,
  pockets: false,
  ballRestitution: 1,
  cushionRestitution: 1,
};

function restitution(field: string, value: unknown): number {
  if (typeof value !== 'number' || !(value >= 0 && value <= 1)) {
    throw new RangeError(`rules.${field} must be a number from 0 to 1 (got ${String(value)})`);
  }
  return value;
}

function flag(field: string, value: unknown): boolean {
  if (typeof value !== 'boolean') {
    throw new RangeError(`rules.${field} must be true or false (got ${String(value)})`);
  }
  return value;
}

/** `rules` checked field by field (RangeError naming the field), as a fresh frozen object. */
export function checkRules(rules: unknown): TableRules {
  if (typeof rules !== 'object' || rules === null) {
    throw new RangeError(`rules must be an object (got ${String(rules)})`);
  }
  const r = rules as Record<string, unknown>;
  return Object.freeze({
    rolling: flag('rolling', r.rolling),
    pockets: flag('pockets', r.pockets),
    ballRestitution: restitution('ballRestitution', r.ballRestitution),
    cushionRestitution: restitution('cushionRestitution', r.cushionRestitution),
  });
}

/** True when `a` and `b` are the same rules, field by field. */
export function sameRules(a: TableRules, b: TableRules): boolean {
  return (
    a.rolling === b.rolling &&
    a.pockets === b.pockets &&
    a.ballRestitution === b.ballRestitution &&
    a.cushionRestitution === b.cushionRestitution
  );
}

/**
 * What the balls bounce off under `rules`: the cushions (6 noses, then 12 jaws), and with the
 * pockets closed also the 6 mouths after them, so cushion indices 0–17 mean the same either way.
 */
export function tableWalls(table: TableGeometry, rules: TableRules): readonly Segment[] {
  if (rules.pockets) return table.cushions;
  let walls = closedWalls.get(table);
  if (walls === undefined) {
    walls = Object.freeze([...table.cushions, ...table.pockets.map((p) => p.mouth)]);
    closedWalls.set(table, walls);
  }
  return walls;
}

/** The closed table's walls, built once per geometry. */
const closedWalls = new WeakMap<TableGeometry, readonly Segment[]>();
