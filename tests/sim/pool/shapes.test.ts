/**
 * Every table state and every ball src/sim/pool makes has one shape (V8's map; records.ts says
 * why): a spread ({ ...state, phase }, { ...ball, pocketed: true }) builds a second one, and the
 * functions that read states and balls every step (stepTable, isSettled) were thrown away and
 * compiled again each time a settled state or a potted ball reached them. Measured in a fresh
 * process (shapesProbe.ts), since V8 is asked through a natives call.
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { rackBreak } from '../../../src/sim/pool';

describe('the shapes of the table', () => {
  it('one shape for every state and one for every ball, potted and settled included', () => {
    const file = fileURLToPath(new URL('./shapesProbe.ts', import.meta.url));
    const out = execFileSync(
      process.execPath,
      ['--allow-natives-syntax', '--import', 'tsx', file],
      {
        encoding: 'utf8',
      },
    );
    const r = JSON.parse(out) as { states: number; balls: number; pocketed: number; count: number };
    // The probe did meet what used to make the second shapes: potted balls, settled states.
    expect(r.pocketed).toBeGreaterThan(0);
    expect(r.count).toBeGreaterThan(1000);
    expect(r).toMatchObject({ states: 1, balls: 1 });
  });

  it('every rack is laid on the same table, so its walls and sensors are prepared once', () => {
    expect(rackBreak({ seed: 2 }).table).toBe(rackBreak({ seed: 3 }).table);
  });
});
