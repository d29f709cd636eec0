/**
 * Run by allocation.test.ts in a fresh node process (`node --import tsx`), printing JSON:
 * - `gas N`: a gas of N discs stepped by a BallWorld; the fewest bytes allocated per contact
 *   over a few windows of steady state, measured as the bench does (scripts/benchAlloc.ts);
 * - `pool`: twenty seeded breaks of the pool table (src/sim/pool stepTable) from the rack to
 *   rest, after forty to warm up; the fewest bytes allocated per step over three plays of them.
 * A process of its own, because the test files of the unit project share one worker: the
 * others leave their garbage and their type feedback in it, and either can swamp a window.
 */
import { createBallWorld } from '../../src/physics/index';
import { gasScene } from '../../src/lab/scaling';
import { isSettled, rackBreak, stepTable } from '../../src/sim/pool';
import { allocatedBy } from '../../scripts/benchAlloc';

function gas(n: number): number {
  const scene = gasScene(n, 1, 0.3);
  const world = createBallWorld(scene.balls, scene.walls, { hits: false });
  const STEPS = 30;
  let contacts = 0;
  const run = () => {
    contacts = 0;
    for (let k = 0; k < STEPS; k++) contacts += world.step(1 / 60).contacts;
  };
  for (let k = 0; k < 20; k++) run();
  let best = Infinity;
  for (let w = 0; w < 8; w++) best = Math.min(best, allocatedBy(run) / contacts);
  return best;
}

function pool(): number {
  let steps = 0;
  const play = () => {
    for (let seed = 1; seed <= 20; seed++) {
      let s = rackBreak({ seed, speed: 6 + (seed % 7), angle: (seed % 5) - 2 });
      for (let i = 0; i < 4000 && !isSettled(s); i++) {
        s = stepTable(s).state;
        steps++;
      }
    }
  };
  play();
  play();
  let best = Infinity;
  for (let w = 0; w < 3; w++) {
    steps = 0;
    best = Math.min(best, allocatedBy(play) / steps);
  }
  return best;
}

const [mode, arg] = process.argv.slice(2);
const value = mode === 'pool' ? pool() : gas(Number(arg ?? 1000));
process.stdout.write(`${JSON.stringify({ mode, bytes: value })}\n`);
