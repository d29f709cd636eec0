/** Typed values (issue 14, item 5): good boxes make a scene; each bad one names itself. */
import { describe, expect, it } from 'vitest';
import { DEFAULT_TABLE, readTypedScene } from '../../../src/sim/worksheet';

const good = { ballX: '-4', ballY: '−1', vX: '6', vY: '0.5', aX: '3', aY: '-3', bX: '5', bY: '3' };

describe('readTypedScene', () => {
  it('reads good boxes, typographic minus included', () => {
    const r = readTypedScene(good, DEFAULT_TABLE, 0.5);
    expect(r).toEqual({
      ok: true,
      scene: {
        ball: { x: -4, y: -1 },
        velocity: { x: 6, y: 0.5 },
        wall: { a: { x: 3, y: -3 }, b: { x: 5, y: 3 } },
      },
    });
  });

  it.each([
    ['ballX', 'abc', /ball x: type a number/],
    ['vY', '', /velocity y: type a number/],
    ['aX', '1,5', /bottom \(a\) x: type a number/],
    ['bY', '1e400', /top \(b\) y: type a number/],
    ['ballY', 'NaN', /ball y: type a number/],
    ['ballX', '20', /ball x is off the table/],
    ['aY', '-9', /bottom \(a\) y is off the table/],
  ] as const)('refuses %s = %j', (field, text, why) => {
    const r = readTypedScene({ ...good, [field]: text }, DEFAULT_TABLE, 0.5);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors[field]).toMatch(why);
    expect(r.message).toMatch(/^Not applied: /);
  });

  it('refuses a wall shorter than half the radius (the drag rule)', () => {
    const r = readTypedScene({ ...good, bX: '3.1', bY: '-3' }, DEFAULT_TABLE, 0.5);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/at least 0.25/);
  });

  it('refuses a speed over the limit', () => {
    const r = readTypedScene({ ...good, vX: '1e8' }, DEFAULT_TABLE, 0.5);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.vX).toMatch(/faster than/);
  });
});
