/**
 * The classic-bug magnifier's depth: how far the ball is inside a wall or a paddle. The demos
 * leave it 0.07–0.10 units in (about 5 px on a projector); the lens shows any depth above
 * MIN_DEPTH and nothing for a ball that only touches.
 */
import { describe, expect, it } from 'vitest';
import { createPongState } from '../../../src/sim/pong';
import { MIN_DEPTH, penetration } from '../../../src/render/overlays/pongPenetration';

const g = createPongState();
const r = g.ball.radius;
const top = g.config.height / 2;

describe('penetration', () => {
  it('is null for a ball in the open or just touching a wall', () => {
    expect(penetration(g, { x: 0, y: 0 }, g.paddles)).toBeNull();
    expect(penetration(g, { x: 0, y: top - r }, g.paddles)).toBeNull();
    expect(penetration(g, { x: 0, y: top - r + MIN_DEPTH / 2 }, g.paddles)).toBeNull();
  });

  it('measures a ball sunk into the top or bottom wall, with the wall’s inward normal', () => {
    const p = penetration(g, { x: 1, y: top - r + 0.067 }, g.paddles)!;
    expect(p.what).toBe('wall');
    expect(p.depth).toBeCloseTo(0.067, 12);
    expect(p.normal).toEqual({ x: 0, y: -1 });
    expect(p.surface).toEqual({ x: 1, y: top });
    const q = penetration(g, { x: -2, y: -top + r - 0.1 }, g.paddles)!;
    expect(q.depth).toBeCloseTo(0.1, 12);
    expect(q.normal).toEqual({ x: 0, y: 1 });
  });

  it('measures a ball in a paddle, from its face or with its centre inside the box', () => {
    const box = g.paddles[1];
    const face = { x: box.min.x - r + 0.08, y: (box.min.y + box.max.y) / 2 };
    const p = penetration(g, face, g.paddles)!;
    expect(p.what).toBe('paddle');
    expect(p.depth).toBeCloseTo(0.08, 12);
    expect(p.normal.x).toBeCloseTo(-1, 12);
    const inside = { x: box.min.x + 0.01, y: (box.min.y + box.max.y) / 2 };
    const q = penetration(g, inside, g.paddles)!;
    expect(q.depth).toBeCloseTo(r + 0.01, 12);
    expect(q.normal).toEqual({ x: -1, y: 0 });
  });
});
