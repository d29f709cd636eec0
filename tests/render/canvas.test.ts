import { describe, expect, it } from 'vitest';
import { backingSize, fitView } from '../../src/render/canvas';

const world = { min: { x: 0, y: 0 }, max: { x: 200, y: 100 } };

describe('backingSize', () => {
  it('multiplies CSS size by DPR in whole device pixels', () => {
    expect(backingSize({ width: 640, height: 360 }, 2)).toEqual({ width: 1280, height: 720 });
    expect(backingSize({ width: 333, height: 100 }, 1.5)).toEqual({ width: 500, height: 150 });
  });
  it('never gives 0 or NaN', () => {
    expect(backingSize({ width: 0, height: 0 }, 2)).toEqual({ width: 1, height: 1 });
    expect(backingSize({ width: 10, height: 10 }, Number.NaN)).toEqual({ width: 10, height: 10 });
  });
});

describe('fitView', () => {
  it('fits the world with margins, keeping the aspect ratio and centring', () => {
    const v = fitView(world, { width: 420, height: 420 }, { margin: 10 });
    expect(v.scale).toBe(2); // width limits: (420 - 20) / 200
    expect(v.worldToScreen({ x: 0, y: 0 })).toEqual({ x: 10, y: 110 });
    expect(v.worldToScreen({ x: 200, y: 100 })).toEqual({ x: 410, y: 310 });
  });

  it('flips y when yUp, so world min y is at the bottom of the screen', () => {
    const v = fitView(world, { width: 420, height: 420 }, { margin: 10, yUp: true });
    expect(v.worldToScreen({ x: 0, y: 0 })).toEqual({ x: 10, y: 310 });
    expect(v.worldToScreen({ x: 0, y: 100 })).toEqual({ x: 10, y: 110 });
  });

  it('screenToWorld inverts worldToScreen in both conventions', () => {
    for (const yUp of [false, true]) {
      const v = fitView(world, { width: 1280, height: 720 }, { yUp });
      for (const p of [
        { x: 0, y: 0 },
        { x: 37.5, y: -12 },
        { x: 200, y: 100 },
      ]) {
        const q = v.screenToWorld(v.worldToScreen(p));
        expect(q.x).toBeCloseTo(p.x, 9);
        expect(q.y).toBeCloseTo(p.y, 9);
      }
    }
  });

  it('converts lengths both ways', () => {
    const v = fitView(world, { width: 420, height: 420 }, { margin: 10 });
    expect(v.toScreenLength(5)).toBe(10);
    expect(v.toWorldLength(10)).toBe(5);
  });

  it('gives a finite view for a degenerate world or a zero-size canvas', () => {
    const flat = fitView({ min: { x: 0, y: 0 }, max: { x: 0, y: 0 } }, { width: 100, height: 100 });
    expect(flat.scale).toBe(1);
    const tiny = fitView(world, { width: 0, height: 0 });
    expect(Number.isFinite(tiny.scale)).toBe(true);
    expect(Number.isFinite(tiny.worldToScreen({ x: 1, y: 1 }).x)).toBe(true);
  });
});
