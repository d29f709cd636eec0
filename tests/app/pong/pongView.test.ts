/**
 * pongView's `reserveBottom`: room under the field for the pause bar. Expectations are derived
 * from the fit by hand: field 16 × 9 plus 0.35 each side = 16.7 × 9.7 world units.
 */
import { describe, expect, it } from 'vitest';
import { pongView } from '../../../src/render/pong/pongView';

const field = { width: 16, height: 9 };
/** Screen y of the field's bottom wall and top wall (flat view). */
const walls = (v: ReturnType<typeof pongView>) => ({
  top: v.worldToScreen({ x: 0, y: field.height / 2 }).y,
  bottom: v.worldToScreen({ x: 0, y: -field.height / 2 }).y,
});

describe('pongView reserveBottom', () => {
  it('moves a width-limited field up by what the reserve needs, same scale', () => {
    // 400 × 400, margin 12: scale = 376 / 16.7; drawn height 9.7 s; spare = 376 − 9.7 s.
    const size = { width: 400, height: 400 };
    const s = 376 / 16.7;
    const spare = 376 - 9.7 * s;
    const plain = pongView(field, size, 12, false);
    const kept = pongView(field, size, 12, false, 112);
    expect(kept.scale).toBeCloseTo(s, 12);
    expect(plain.scale).toBeCloseTo(s, 12);
    const up = Math.min(spare / 2, 112 - spare / 2 - 12);
    expect(up).toBeGreaterThan(0);
    expect(walls(plain).bottom - walls(kept).bottom).toBeCloseTo(up, 9);
    // The gap under the field's margin box is now the reserve (spare allowed it).
    const gapUnder = 400 - (walls(kept).bottom + 0.35 * s);
    expect(gapUnder).toBeCloseTo(112, 9);
    // Round trip still exact.
    const p = kept.screenToWorld(kept.worldToScreen({ x: 1.25, y: -3 }));
    expect(p.x).toBeCloseTo(1.25, 12);
    expect(p.y).toBeCloseTo(-3, 12);
  });

  it('never leaves the canvas: with little spare it moves up by half the spare at most', () => {
    const size = { width: 400, height: 260 }; // spare = 236 − 9.7 × 376/16.7 ≈ 17.6 px
    const s = 376 / 16.7;
    const spare = 236 - 9.7 * s;
    const kept = pongView(field, size, 12, false, 112);
    const top = walls(kept).top - 0.35 * s;
    expect(top).toBeCloseTo(12, 9); // at the top margin, not above it
    expect(walls(pongView(field, size, 12, false)).top - walls(kept).top).toBeCloseTo(spare / 2, 9);
  });

  it('a height-limited field (no spare) does not move; a bad reserve is no reserve', () => {
    const size = { width: 1200, height: 400 };
    const a = pongView(field, size, 12, false);
    expect(walls(pongView(field, size, 12, false, 112))).toEqual(walls(a));
    const b = pongView(field, { width: 400, height: 400 }, 12, false, Number.NaN);
    expect(walls(b)).toEqual(walls(pongView(field, { width: 400, height: 400 }, 12, false)));
  });

  it('a reserve smaller than the centred gap changes nothing', () => {
    const size = { width: 400, height: 400 };
    const v = pongView(field, size, 12, false, 20);
    expect(walls(v)).toEqual(walls(pongView(field, size, 12, false)));
  });
});
