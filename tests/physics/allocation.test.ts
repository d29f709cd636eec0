/**
 * The event loop allocates (almost) nothing in steady state. In V8 a double passed to, or
 * returned from, a call that is not inlined is boxed into a new heap number, and so is a double
 * merged with a call's result; these tests catch the boxing that came back on the hot paths:
 * the pair test (circlesContact's discriminant, merged with its rare double-double recompute,
 * boxed 16 bytes per candidate pair) and the wall tests (capsuleTouchNear and decideTouch, fed
 * the ball's motion and the wall's ends as double arguments).
 *
 * Bytes are measured as the bench measures them (scripts/benchAlloc.ts): the used
 * heap's growth plus what every collection in between freed. The engine optimises on a
 * background thread, so the code is warmed first and the best of several windows is judged
 * (the steady state is the cheapest window; the boxing costs every window the same).
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { circlesContact, newCircleContact } from '../../src/physics/circleContact';
import { earliestAmong, newWallTouch } from '../../src/physics/wallContacts';
import { newTouch } from '../../src/physics/capsule';
import { boxEdges } from '../../src/lab/scenes';
import { allocatedBy } from '../../scripts/benchAlloc';

/** allocationProbe.ts run in a fresh node process: its figure. */
function probe(...args: string[]): number {
  const file = fileURLToPath(new URL('./allocationProbe.ts', import.meta.url));
  const out = execFileSync(process.execPath, ['--import', 'tsx', file, ...args], {
    encoding: 'utf8',
  });
  return (JSON.parse(out) as { bytes: number }).bytes;
}

/** The fewest bytes per unit of work over `windows` runs of `f` (which returns its units). */
function bestBytesPer(windows: number, f: () => number): number {
  let best = Infinity;
  for (let w = 0; w < windows; w++) {
    let units = 0;
    const bytes = allocatedBy(() => {
      units = f();
    });
    best = Math.min(best, bytes / units);
  }
  return best;
}

describe('allocation in steady state', () => {
  it('a pair test that reaches the discriminant boxes nothing', () => {
    // Approaching pairs, apart: every call solves the quadratic (h < 0, c > 0), hits and misses;
    // one in 1009 is an exact graze (discriminant 0), recomputed in double-double, so the engine
    // compiles that path too, as it does in a gas.
    const io = newCircleContact();
    const CALLS = 50_000;
    let hits = 0;
    const run = () => {
      for (let k = 0; k < CALLS; k++) {
        const graze = k % 1009 === 0;
        io.ax = 0;
        io.ay = 0;
        io.ra = 1;
        io.max = 3;
        io.may = graze ? 0 : (k % 97) * 0.05 - 2.4;
        io.bx = graze ? 4 : 4 + (k % 13) * 0.01;
        io.by = graze ? 2 : 0.3;
        io.rb = 1;
        io.mbx = -0.5;
        io.mby = 0;
        if (circlesContact(io)) hits++;
      }
      return CALLS;
    };
    for (let k = 0; k < 10; k++) run();
    expect(hits).toBeGreaterThan(0);
    expect(hits).toBeLessThan(10 * CALLS);
    // Boxed, it was 17 bytes a call; the grazes' double-double recompute allocates its pairs
    // (about a kilobyte each, 1.2 bytes a call over the window).
    expect(bestBytesPer(20, run)).toBeLessThan(4);
  });

  it('the wall tests of a prediction box none of their inputs', () => {
    const walls = boxEdges({ min: { x: -10, y: -10 }, max: { x: 10, y: 10 } });
    const q = newTouch();
    const out = newWallTouch();
    const CALLS = 20_000;
    let found = 0;
    const run = () => {
      for (let k = 0; k < CALLS; k++) {
        // A ball near the right wall moving toward it (face hits) or along the corner (caps).
        q.px = 7 + (k % 17) * 0.1;
        q.py = (k % 29) * 0.6 - 8.4;
        q.r = 1;
        q.mx = 3;
        q.my = (k % 7) - 3;
        if (earliestAmong(walls, null, null, 0, walls.length, q, null, out)) found++;
      }
      return CALLS;
    };
    for (let k = 0; k < 10; k++) run();
    expect(found).toBeGreaterThan(0);
    // Fed as arguments, the nine doubles were boxed on every call (144 bytes or more). Run by
    // tsx or bundled, this loop allocates nothing; under Vitest's module runner an imported
    // function is reached through a getter and the small isPoint (two doubles, on the cap
    // touches here) is not always inlined, about 2 bytes a call.
    expect(bestBytesPer(20, run)).toBeLessThan(4);
  });

  it('a gas of 1000 discs allocates under 64 bytes per contact', () => {
    // The bench's measure (docs/lab.md "The cell-crossing core") on a smaller gas, in a fresh
    // process (allocationProbe.ts says why): with the boxing above it was 80–90 bytes per
    // contact here, without it about 3.
    const bytesPerContact = probe('gas', '1000');
    expect(bytesPerContact).toBeGreaterThan(0);
    expect(bytesPerContact).toBeLessThan(64);
  });

  it('a pool break allocates under 4.5 KB a table step', () => {
    // The table's step is pure (a new state each step), so it cannot reach zero: each moving
    // ball is a new ball, position, velocity and sweep. It made about 12 KB a step when every
    // ball was copied every step (three quarters of them are at rest in a break), 4.1–5.5 KB
    // with the balls handed back as objects by advanceBalls (each one garbage at once, as the
    // table rolls them), and 3.1–3.7 KB with them as numbers (advanceBallsFlat), the scene and
    // options kept while the table's settings stay, and the sensor test boxing nothing.
    const bytesPerStep = probe('pool');
    expect(bytesPerStep).toBeGreaterThan(0);
    expect(bytesPerStep).toBeLessThan(4.5 * 1024);
  });
});
