/**
 * Purity: every physics function treats its inputs as values. Inputs are deep-frozen (so any
 * write throws in a module, which is strict) and compared with a copy afterwards.
 */
import { describe, expect, it } from 'vitest';
import * as physics from '../../src/physics';

function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null) {
    for (const v of Object.values(value)) deepFreeze(v);
    Object.freeze(value);
  }
  return value;
}

const v = deepFreeze(physics.vec2(1.5, -2));
const w = deepFreeze(physics.vec2(-0.5, 3));
const seg = deepFreeze({ a: physics.vec2(0, 0), b: physics.vec2(4, 1) });
const circle = deepFreeze({ center: physics.vec2(1, 3), radius: 0.5 });
const circle2 = deepFreeze({ center: physics.vec2(3, 3), radius: 0.7 });
const box = deepFreeze({ min: physics.vec2(-1, -1), max: physics.vec2(1, 2) });
const ball = deepFreeze({
  position: physics.vec2(1, 1.2),
  velocity: physics.vec2(3, -8),
  radius: 0.5,
});
const ball2 = deepFreeze({
  position: physics.vec2(2.5, 1.2),
  velocity: physics.vec2(-3, 1),
  radius: 0.5,
});
const walls = deepFreeze([seg, { a: physics.vec2(4, 1), b: physics.vec2(4, 6) }]);

const calls: [string, () => unknown][] = [
  ['add', () => physics.add(v, w)],
  ['sub', () => physics.sub(v, w)],
  ['scale', () => physics.scale(v, 3)],
  ['dot', () => physics.dot(v, w)],
  ['cross', () => physics.cross(v, w)],
  ['length', () => physics.length(v)],
  ['normalize', () => physics.normalize(v)],
  ['perpendicular', () => physics.perpendicular(v)],
  ['project', () => physics.project(v, w)],
  ['reflect', () => physics.reflect(v, w)],
  ['bounce', () => physics.bounce(v, physics.normalize(w), 0.8)],
  ['wallVector', () => physics.wallVector(seg)],
  ['wallNormal', () => physics.wallNormal(seg)],
  ['closestPointOnSegment', () => physics.closestPointOnSegment(v, seg)],
  ['distanceToSegment', () => physics.distanceToSegment(v, seg)],
  ['circleHitsSegment', () => physics.circleHitsSegment(circle, seg)],
  ['circleHitsAabb', () => physics.circleHitsAabb(circle, box)],
  ['sweepCircleSegment', () => physics.sweepCircleSegment(circle, w, seg)],
  ['sweepCircleAabb', () => physics.sweepCircleAabb(circle, physics.vec2(0, -5), box)],
  ['sweepCircles', () => physics.sweepCircles(circle, v, circle2, w)],
  ...physics.METHODS.map((method): [string, () => unknown] => [
    `advanceBall ${method}`,
    () => physics.advanceBall(ball, walls, 0.1, { method, restitution: 0.9 }),
  ]),
  ...physics.METHODS.map((method): [string, () => unknown] => [
    `advanceBalls ${method}`,
    () =>
      physics.advanceBalls([ball, ball2], walls, 0.1, {
        method,
        restitution: 0.9,
        ballRestitution: 0.8,
        sensors: walls,
      }),
  ]),
  ['createWallIndex', () => physics.createWallIndex(walls)],
  ['chain', () => physics.chain([v, w], { closed: true })],
];

describe('physics functions never modify their inputs', () => {
  const snapshot = () => JSON.stringify([v, w, seg, circle, circle2, box, ball, ball2, walls]);
  const before = snapshot();
  for (const [name, call] of calls) {
    it(name, () => {
      expect(call).not.toThrow();
      expect(snapshot()).toBe(before);
    });
  }

  it('returns new objects, never an input', () => {
    expect(physics.add(v, physics.ZERO)).not.toBe(v);
    const { ball: after } = physics.advanceBall(ball, [], 0, { method: 'swept' });
    expect(after).not.toBe(ball);
  });
});
