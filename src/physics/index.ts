/**
 * Ricochet's collision maths: pure functions over readonly {x, y} values, no DOM, no timers, no
 * randomness. The names and meanings below are the contract in docs/architecture.md ("Physics contract");
 * tests outside the repo and the lab depend on them.
 */
export {
  type Vec2,
  vec2,
  ZERO,
  add,
  sub,
  scale,
  mulAdd,
  negate,
  dot,
  cross,
  length,
  hypot,
  lengthSquared,
  distance,
  normalize,
  unitOrNull,
  perpendicular,
  project,
  reflect,
  bounce,
  lerp,
  isFiniteVec,
} from './vec2';
export {
  type Segment,
  type Circle,
  type Aabb,
  segment,
  wallVector,
  wallCenter,
  wallNormal,
} from './shapes';
export {
  closestPointOnSegment,
  segmentParameter,
  distanceToSegment,
  circleHitsSegment,
  closestPointOnAabb,
  distanceToAabb,
  circleHitsAabb,
  circlesOverlap,
} from './closest';
export { type Hit, sweepCircleSegment, sweepCircleAabb, sweepCircles } from './sweep';
export {
  type Ball,
  type Method,
  type StepOptions,
  type StepResult,
  type StepHit,
  METHODS,
  DEFAULT_SUBSTEPS,
  DEFAULT_MAX_BOUNCES,
  advanceBall,
} from './advance';
export {
  requireFinite,
  requireNonNegative,
  requireInteger,
  requirePositive,
  requireVec,
} from './validate';
export { sinDet, cosDet, atan2Det } from './trig';
export { type WallIndex, createWallIndex, isWallIndex, queryWalls } from './wallIndex';
export { chain, capHidden } from './joints';
export {
  type BallsOptions,
  type BallsResult,
  type BallHit,
  type Capture,
  DEFAULT_CONTACT_DURATION,
} from './ballsTypes';
export { type Mover, type MoverContact } from './movers';
export {
  advanceBalls,
  advanceBallsFlat,
  type FlatBallsResult,
  DEFAULT_MAX_EVENTS_PER_BALL,
} from './balls';
export {
  type BallWorld,
  type BallWorldOptions,
  type BallWorldStep,
  createBallWorld,
} from './world';
export { sensorCrossing } from './sensors';
export { gainsEnergy, measuredRestitution } from './energy';
