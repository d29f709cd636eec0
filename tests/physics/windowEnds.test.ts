/**
 * WindowEnds (src/physics/windowEnds.ts): a BallWorld's balls kept by window end, so a step
 * renews the windows ending within it without a look at every ball. The expectation is always
 * the scan it replaced: every ball with live[i] and until[i] < end, in ball order, once.
 */
import { describe, expect, it } from 'vitest';
import { WindowEnds } from '../../src/physics/windowEnds';
import { mulberry32 } from '../../src/sim/random';

const scan = (end: number, until: readonly number[], live: readonly number[]) =>
  until.flatMap((u, i) => (live[i] && u < end ? [i] : []));

describe('WindowEnds', () => {
  it('gives the balls whose current window ends before the step’s end, sorted, each once', () => {
    const w = new WindowEnds();
    w.reset(6);
    const until = [0, 0, 0, 0, 0, 0];
    const live = [1, 1, 1, 1, 1, 0];
    const give = (i: number, end: number) => {
      until[i] = end;
      w.add(i, end);
    };
    for (let i = 0; i < 6; i++) give(i, 1);
    give(4, 2); // a later window: its entry in the group ending at 1 is stale
    give(2, 1); // listed twice in the same group
    expect([...w.takeBefore(1.5, until, live)]).toEqual([0, 1, 2, 3]); // 5 is not live
    expect([...w.takeBefore(1.5, until, live)]).toEqual([]); // those groups are gone
    expect([...w.takeBefore(2.5, until, live)]).toEqual([4]);
    expect(w.size).toBe(0);
  });

  it('keeps a group that ends later and finds it behind one that ends sooner (shrinking steps)', () => {
    // A world whose dt shrinks hands out a window end smaller than the one before.
    const w = new WindowEnds();
    w.reset(3);
    const until = [5, 3, 4];
    const live = [1, 1, 1];
    w.add(0, 5);
    w.add(1, 3);
    w.add(2, 4);
    expect([...w.takeBefore(3.5, until, live)]).toEqual([1]);
    expect([...w.takeBefore(4.5, until, live)]).toEqual([2]);
    expect([...w.takeBefore(6, until, live)]).toEqual([0]);
  });

  it('matches the scan over every ball on random traffic, and stays bounded', () => {
    const random = mulberry32(9);
    const n = 200;
    const w = new WindowEnds();
    w.reset(n);
    const until = new Array<number>(n).fill(1);
    const live = new Array<number>(n).fill(1);
    for (let i = 0; i < n; i++) w.add(i, 1);
    let now = 0;
    for (let step = 0; step < 500; step++) {
      const dt = random() < 0.1 ? 0 : 0.25 + random();
      const end = now + dt;
      const window = now + 5 * dt;
      const due = [...w.takeBefore(end, until, live)];
      expect(due).toEqual(scan(end, until, live));
      for (const i of due) {
        until[i] = window;
        w.add(i, window);
      }
      // Events: a few balls get the step's window again (some twice); now and then one dies.
      for (let e = 0; e < 20; e++) {
        const i = Math.floor(random() * n);
        until[i] = window;
        w.add(i, window);
      }
      if (random() < 0.05) live[Math.floor(random() * n)] = 0;
      now = end;
      expect(w.size).toBeLessThan(12 * n);
    }
  });
});
