/**
 * The one energy and restitution judgement of a contact (src/physics/energy.ts), which the pool
 * table's and the worksheet's contact events share. The bug it replaces: the pool divided
 * vn1 / −vn, which is ±∞ or NaN on a graze (vn = 0 or a rounding), and the gain test was written
 * three times with two different tolerances.
 */
import { describe, expect, it } from 'vitest';
import { gainsEnergy, measuredRestitution } from '../../src/physics';

describe('measuredRestitution', () => {
  it('is −vn1 / vn for a real approach', () => {
    expect(measuredRestitution(-2, 1.6, 3, 0.5)).toBeCloseTo(0.8, 15);
  });

  it('reports the restitution given on a graze, never ±∞ or NaN', () => {
    expect(measuredRestitution(0, 0, 3, 0.95)).toBe(0.95);
    expect(measuredRestitution(-0, 1e-300, 3, 0.95)).toBe(0.95);
    // An approach below the rounding of a unit-normal dot product with |v| = 3 is a graze.
    expect(measuredRestitution(-1e-15, 2e-16, 3, 0.8)).toBe(0.8);
    // Just above it, it is measured.
    expect(measuredRestitution(-1e-12, 8e-13, 3, 0.5)).toBeCloseTo(0.8, 12);
  });
});

describe('gainsEnergy', () => {
  it('flags a real gain, not the rounding of a correct bounce', () => {
    expect(gainsEnergy(1, 1 + 1e-6)).toBe(true);
    expect(gainsEnergy(1, 1 + 1e-12)).toBe(false);
    expect(gainsEnergy(2, 2)).toBe(false);
    expect(gainsEnergy(0, 0)).toBe(false);
    expect(gainsEnergy(0, 1e-30)).toBe(true);
  });
});
