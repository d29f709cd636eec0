/** The pool table's state, events and actions: plain data (the rules are in the other files). */
import type { Method, Vec2 } from '../../physics';
import type { SweepCapsule } from '../worksheet';
import type { TableRules } from './rules';
import type { TableGeometry } from './table';

export type PoolBall = Readonly<{
  id: number; // 0 = the cue ball, 1..15 object balls
  position: Vec2;
  velocity: Vec2;
  radius: number;
  pocketed: boolean; // off the table: dropped in a pocket (or escaped)
  pocket: number | null; // which pocket, when it dropped
  escaped: boolean; // it left through a cushion: a tunnelling failure
}>;

/**
 * - 'aiming': everything is at rest; the cue may shoot.
 * - 'rolling': balls are moving.
 * - 'ballInHand': after a scratch; the cue ball may be dragged to any free spot, then shot.
 */
export type PoolPhase = 'aiming' | 'rolling' | 'ballInHand';

export type TableState = Readonly<{
  table: TableGeometry;
  rules: TableRules; // what stepTable applies (rules.ts); DEFAULT_TABLE_RULES for the pool page
  balls: readonly PoolBall[];
  method: Method;
  substeps: number;
  dt: number;
  time: number;
  steps: number;
  shots: number;
  potted: number; // object balls potted since the rack
  racks: number;
  escapes: number;
  cappedSteps: number; // 'swept' steps that hit the event cap (balls waited for the next step)
  lostTime: number; // simulated seconds those capped steps could not simulate (their timeLeft)
  phase: PoolPhase;
  lastSweeps: readonly SweepCapsule[]; // each moving ball's straight motion over the last step
}>;

export type PoolContact = Readonly<{
  type: 'contact';
  kind: 'ball' | 'cushion';
  time: number;
  a: number; // ball id
  b: number; // the other ball's id, or the cushion's index
  point: Vec2;
  normal: Vec2; // unit, from b toward a
  speedIn: number; // approach speed along the normal
  speedOut: number; // separation speed along the normal
  restitution: number; // speedOut / speedIn
  addsEnergy: boolean; // kinetic energy of the balls involved went up: never allowed
}>;

export type PoolEvent =
  | PoolContact
  | Readonly<{ type: 'pocket'; id: number; pocket: number; time: number }>
  | Readonly<{ type: 'escape'; id: number; time: number }>
  | Readonly<{ type: 'shot'; velocity: Vec2 }>
  | Readonly<{ type: 'settled'; scratch: boolean; pottedThisShot: number }>
  | Readonly<{ type: 'refused'; reason: string }>
  | Readonly<{ type: 'capped'; time: number; timeLeft: number }>;

export type PoolResult = Readonly<{ state: TableState; events: readonly PoolEvent[] }>;

export type TableStepOptions = Readonly<{ method: Method; substeps?: number }>;

export type RackOptions = Readonly<{
  seed?: number; // for the rack's small random gaps; default 1
  gap?: number; // space between neighbouring rack balls (m); default 0.0004
  jitter?: number; // random offset of each rack ball, per axis (m); default 0.0001
  speed?: number; // cue ball speed (m/s); 0 = no shot yet (default 0)
  angle?: number; // degrees off the line from the head spot to the apex; default 0
  offset?: number; // the cue ball's sideways start offset from the head spot (m); default 0
  method?: Method; // default 'swept'
  substeps?: number; // default 4
  dt?: number; // default 1/120 s
  rules?: TableRules; // default DEFAULT_TABLE_RULES (rules.ts)
}>;

export type PoolAction =
  | Readonly<{ type: 'shoot'; velocity: Vec2 }>
  | Readonly<{ type: 'placeBall'; id: number; to: Vec2 }>
  | Readonly<{ type: 'rerack' }>
  | Readonly<{ type: 'setMethod'; method: Method; substeps?: number }>;
