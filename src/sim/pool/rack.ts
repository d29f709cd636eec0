/** Racking: the 15 balls in a triangle and the cue ball on the head spot, optionally shot. */
import { atan2Det, cosDet, sinDet } from '../../physics';
import { mulberry32 } from '../random';
import { checkMethod, finite, integerIn, positive } from './checks';
import { DEFAULT_TABLE_RULES, checkRules } from './rules';
import { type TableGeometry, buildTable } from './table';
import type { PoolBall, RackOptions, TableState } from './types';

export const DEFAULT_TABLE_DT = 1 / 120;
export const MAX_TABLE_SPEED = 1000;
export const MAX_SUBSTEPS = 64;

/** The order of ball numbers in the rack, row by row from the apex (8 in the middle). */
const RACK_ORDER = [1, 9, 2, 10, 8, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15];

/**
 * The standard table every rack is laid on, built once: a geometry is read-only, and stepTable
 * prepares a table's walls and sensors once per table object (its WallIndex, its cells' wall
 * lists, the solver's scene), so a new one every rack made each break start by building them
 * again.
 */
let standard: TableGeometry | null = null;
function standardTable(): TableGeometry {
  if (standard === null) standard = buildTable();
  return standard;
}

/**
 * A racked table: the 15 balls in a triangle with its apex on the foot spot, the cue ball on the
 * head spot (moved sideways by `offset`), shot at `speed` toward the apex turned by `angle`.
 * The rack's small random gaps come from the seeded generator (src/sim/random.ts), so the same
 * seed gives the same rack. RangeError naming the option for a bad value.
 */
export function rackBreak(options: RackOptions = {}): TableState {
  const table = standardTable();
  const r = table.dimensions.ballRadius;
  const seed = finite('seed', options.seed ?? 1);
  const gap = positive('gap', options.gap ?? 0.0004, true);
  const jitter = positive('jitter', options.jitter ?? 0.0001, true);
  if (jitter * 2 * Math.SQRT2 > gap + 1e-15 && jitter > 0) {
    throw new RangeError('jitter must be at most gap / (2√2), or rack balls could overlap');
  }
  const speed = positive('speed', options.speed ?? 0, true);
  if (speed > MAX_TABLE_SPEED) throw new RangeError(`speed must be ≤ ${MAX_TABLE_SPEED} m/s`);
  const angle = finite('angle', options.angle ?? 0);
  const offset = finite('offset', options.offset ?? 0);
  if (Math.abs(offset) > table.dimensions.width / 2 - 2 * r) {
    throw new RangeError('offset puts the cue ball into a cushion');
  }
  const method = checkMethod(options.method ?? 'swept');
  const substeps = integerIn('substeps', options.substeps ?? 4, 1, MAX_SUBSTEPS);
  const dt = positive('dt', options.dt ?? DEFAULT_TABLE_DT);
  if (dt > 1) throw new RangeError('dt must be ≤ 1 s');
  const rules = options.rules === undefined ? DEFAULT_TABLE_RULES : checkRules(options.rules);

  const random = mulberry32(seed);
  const pitch = 2 * r + gap;
  const balls: PoolBall[] = [];
  const cue = { x: table.headSpot.x, y: table.headSpot.y + offset };
  const toApex = atan2Det(table.footSpot.y - cue.y, table.footSpot.x - cue.x);
  const heading = toApex + (angle * Math.PI) / 180;
  balls.push({
    id: 0,
    position: cue,
    velocity: { x: speed * cosDet(heading), y: speed * sinDet(heading) },
    radius: r,
    pocketed: false,
    pocket: null,
    escaped: false,
  });
  let k = 0;
  for (let row = 0; row < 5; row++) {
    for (let i = 0; i <= row; i++) {
      const id = RACK_ORDER[k++] ?? k;
      balls.push({
        id,
        position: {
          x: table.footSpot.x + row * pitch * (Math.sqrt(3) / 2) + (random() * 2 - 1) * jitter,
          y: table.footSpot.y + (i - row / 2) * pitch + (random() * 2 - 1) * jitter,
        },
        velocity: { x: 0, y: 0 },
        radius: r,
        pocketed: false,
        pocket: null,
        escaped: false,
      });
    }
  }
  balls.sort((a, b) => a.id - b.id);
  return {
    table,
    rules,
    balls,
    method,
    substeps,
    dt,
    time: 0,
    steps: 0,
    shots: speed > 0 ? 1 : 0,
    potted: 0,
    racks: 1,
    escapes: 0,
    cappedSteps: 0,
    lostTime: 0,
    phase: speed > 0 ? 'rolling' : 'aiming',
    lastSweeps: [],
  };
}
