import { describe, expect, it } from 'vitest';
import { atan2Det, cosDet, sinDet } from '../../src/physics';

describe('deterministic trig agrees with Math to about an ulp', () => {
  const xs = Array.from({ length: 20001 }, (_, i) => -50 + i * 0.005);

  it('sinDet and cosDet', () => {
    for (const x of xs) {
      expect(Math.abs(sinDet(x) - Math.sin(x))).toBeLessThan(4e-16);
      expect(Math.abs(cosDet(x) - Math.cos(x))).toBeLessThan(4e-16);
    }
  });

  it('atan2Det in every quadrant and on the axes', () => {
    for (let i = 0; i < 5000; i++) {
      const a = -Math.PI + (2 * Math.PI * i) / 4999;
      const r = 0.001 + (i % 97);
      const y = r * Math.sin(a);
      const x = r * Math.cos(a);
      expect(Math.abs(atan2Det(y, x) - Math.atan2(y, x))).toBeLessThan(1e-15);
    }
    expect(atan2Det(0, 1)).toBe(0);
    expect(atan2Det(1, 0)).toBe(Math.PI / 2);
    expect(atan2Det(-1, 0)).toBe(-Math.PI / 2);
    expect(atan2Det(0, -1)).toBe(Math.PI);
    expect(atan2Det(0, 0)).toBe(0);
  });

  it('exact values and bad input', () => {
    expect(sinDet(0)).toBe(0);
    expect(cosDet(0)).toBe(1);
    expect(sinDet(Math.PI / 2)).toBe(1);
    expect(Number.isNaN(sinDet(NaN))).toBe(true);
    expect(Number.isNaN(cosDet(Infinity))).toBe(true);
    expect(Number.isNaN(atan2Det(NaN, 1))).toBe(true);
  });
});
