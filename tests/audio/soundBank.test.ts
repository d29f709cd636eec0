import { describe, expect, it } from 'vitest';
import {
  clampFinite,
  impactToPlayOptions,
  panForPosition,
  SOUND_NAMES,
} from '../../src/audio/soundBank';

describe('impactToPlayOptions', () => {
  const inRange = (o: { volume: number; rate: number }): void => {
    expect(Number.isFinite(o.volume)).toBe(true);
    expect(Number.isFinite(o.rate)).toBe(true);
    expect(o.volume).toBeGreaterThanOrEqual(0.2);
    expect(o.volume).toBeLessThanOrEqual(1);
    expect(o.rate).toBeGreaterThanOrEqual(0.85);
    expect(o.rate).toBeLessThanOrEqual(1.3);
  };

  it('maps no impact to the quiet, low end and the reference speed to the loud, high end', () => {
    expect(impactToPlayOptions(0, 10)).toEqual({ volume: 0.2, rate: 0.85 });
    const full = impactToPlayOptions(10, 10);
    expect(full.volume).toBeCloseTo(1, 12);
    expect(full.rate).toBeCloseTo(1.3, 12);
  });

  it('rises with speed', () => {
    const slow = impactToPlayOptions(2, 10);
    const fast = impactToPlayOptions(6, 10);
    expect(fast.volume).toBeGreaterThan(slow.volume);
    expect(fast.rate).toBeGreaterThan(slow.rate);
  });

  it('clamps huge and infinite speeds to the top of the range', () => {
    for (const speed of [11, 1e6, 1e308, Number.POSITIVE_INFINITY]) {
      const o = impactToPlayOptions(speed, 10);
      inRange(o);
      expect(o.volume).toBeCloseTo(1, 12);
    }
  });

  it('uses the magnitude of a negative speed (an approach speed v·n < 0)', () => {
    expect(impactToPlayOptions(-5, 10)).toEqual(impactToPlayOptions(5, 10));
    inRange(impactToPlayOptions(Number.NEGATIVE_INFINITY, 10));
  });

  it('gives the quiet end, never NaN, for NaN speeds or a bad reference speed', () => {
    for (const [speed, ref] of [
      [Number.NaN, 10],
      [5, 0],
      [5, -3],
      [5, Number.NaN],
      [5, Number.POSITIVE_INFINITY],
      [Number.NaN, Number.NaN],
    ] as const) {
      const o = impactToPlayOptions(speed, ref);
      inRange(o);
      expect(o).toEqual({ volume: 0.2, rate: 0.85 });
    }
  });
});

describe('panForPosition', () => {
  it('maps left edge, centre and right edge to -1, 0, 1', () => {
    expect(panForPosition(0, 0, 100)).toBe(-1);
    expect(panForPosition(50, 0, 100)).toBe(0);
    expect(panForPosition(100, 0, 100)).toBe(1);
  });

  it('clamps outside positions and is 0 for NaN or an empty range', () => {
    expect(panForPosition(-50, 0, 100)).toBe(-1);
    expect(panForPosition(500, 0, 100)).toBe(1);
    expect(panForPosition(Number.NaN, 0, 100)).toBe(0);
    expect(panForPosition(5, 10, 10)).toBe(0);
    expect(panForPosition(5, 10, 0)).toBe(0);
  });
});

describe('clampFinite', () => {
  it('clamps, and replaces NaN with the fallback', () => {
    expect(clampFinite(2, 0, 1, 0.5)).toBe(1);
    expect(clampFinite(-2, 0, 1, 0.5)).toBe(0);
    expect(clampFinite(Number.NaN, 0, 1, 0.5)).toBe(0.5);
  });
});

it('lists every sound name once', () => {
  expect(new Set(SOUND_NAMES).size).toBe(SOUND_NAMES.length);
  expect([...SOUND_NAMES].sort()).toEqual(
    ['ball', 'cue', 'cushion', 'paddle', 'pocket', 'score', 'wall', 'win'].sort(),
  );
});
