/**
 * Soak: the pool table for 100,000 fixed steps of repeated breaks under 'swept' (re-rack when the
 * table settles), each break with its own seed, speed, angle and cue offset. After every step:
 * no ball escaped, no NaN or Infinity, no overlap deeper than 1e-9 m, every ball on the table
 * inside the playing area, kinetic energy never up across a step, and no contact that adds energy.
 * Prints the figures at the end.
 */
import { describe, expect, it } from 'vitest';
import {
  type TableState,
  isSettled,
  kineticEnergy,
  maxOverlap,
  insideArea,
  rackBreak,
  stepTable,
} from '../../src/sim/pool';
import { mulberry32 } from '../../src/sim/random';

const STEPS = 100_000;
const OVERLAP_TOLERANCE = 1e-9; // metres

describe('pool soak', () => {
  it(`${STEPS} steps of repeated breaks: zero escapes, no NaN, no overlaps`, () => {
    const random = mulberry32(20261213);
    let breaks = 0;
    const newBreak = (): TableState => {
      breaks++;
      // Mostly human breaks (6–14 m/s), one in five far harder (up to 40 m/s).
      const hard = random() < 0.2;
      return rackBreak({
        seed: breaks,
        speed: hard ? 14 + random() * 26 : 6 + random() * 8,
        angle: (random() * 2 - 1) * 3,
        offset: (random() * 2 - 1) * 0.3,
        method: 'swept',
      });
    };
    let s = newBreak();
    let contacts = 0;
    let pockets = 0;
    let escapes = 0;
    let worstOverlap = -Infinity;
    let energyUps = 0;
    let addsEnergy = 0;
    let nonFinite = 0;
    let outside = 0;
    let longestBreak = 0;
    let breakSteps = 0;
    let cappedSteps = 0;
    for (let step = 0; step < STEPS; step++) {
      const before = kineticEnergy(s);
      const r = stepTable(s);
      s = r.state;
      breakSteps++;
      for (const e of r.events) {
        if (e.type === 'contact') {
          contacts++;
          if (e.addsEnergy) addsEnergy++;
        } else if (e.type === 'pocket') pockets++;
        else if (e.type === 'escape') escapes++;
        else if (e.type === 'capped') cappedSteps++;
      }
      if (kineticEnergy(s) > before * (1 + 1e-12) + 1e-15) energyUps++;
      worstOverlap = Math.max(worstOverlap, maxOverlap(s));
      for (const b of s.balls) {
        const ok =
          Number.isFinite(b.position.x) &&
          Number.isFinite(b.position.y) &&
          Number.isFinite(b.velocity.x) &&
          Number.isFinite(b.velocity.y);
        if (!ok) nonFinite++;
        if (!b.pocketed && !insideArea(s.table, b.position)) outside++;
      }
      if (isSettled(s)) {
        longestBreak = Math.max(longestBreak, breakSteps);
        breakSteps = 0;
        s = newBreak();
      }
    }
    const figures = {
      steps: STEPS,
      breaks,
      contacts,
      pockets,
      escapes,
      nonFinite,
      outside,
      energyUps,
      addsEnergy,
      cappedSteps,
      worstOverlapMetres: worstOverlap,
      longestBreakSteps: longestBreak,
    };
    console.log('pool soak figures', JSON.stringify(figures, null, 2));
    expect(escapes).toBe(0);
    expect(nonFinite).toBe(0);
    expect(outside).toBe(0);
    expect(energyUps).toBe(0);
    expect(addsEnergy).toBe(0);
    expect(worstOverlap).toBeLessThanOrEqual(OVERLAP_TOLERANCE);
    expect(breaks).toBeGreaterThan(5);
    expect(contacts).toBeGreaterThan(1000);
  }, 600_000);
});
