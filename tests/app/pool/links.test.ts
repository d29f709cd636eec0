/**
 * The pool page's address writer: at once when asked, at most every 300 ms otherwise, and a
 * change the limit held back is written when the interval ends even if nothing asks again (a
 * paused scene's loop sleeps after its last step, and that step must reach the address).
 */
import { describe, expect, it } from 'vitest';
import { linkWriter, type LinkClock, type LinkSource } from '../../../src/app/pool/links';

function fakeClock() {
  let t = 1000;
  const timers: { at: number; fn: () => void }[] = [];
  const written: string[] = [];
  const clock: LinkClock = {
    now: () => t,
    later: (fn, ms) => void timers.push({ at: t + ms, fn }),
    replace: (s) => void written.push(s),
  };
  const advance = (ms: number): void => {
    t += ms;
    for (const timer of timers.splice(0).sort((a, b) => a.at - b.at)) {
      if (timer.at <= t) timer.fn();
      else timers.push(timer);
    }
  };
  return { clock, written, advance, pending: () => timers.length };
}

/** A source whose key is the string itself (the rate-limit tests). */
const byString = (get: () => string): LinkSource => ({ key: () => [get()], search: get });

describe('linkWriter', () => {
  it('writes a change at once, and nothing when nothing changed', () => {
    const c = fakeClock();
    let search = '?a=1';
    const links = linkWriter(
      byString(() => search),
      c.clock,
    );
    links.write(false);
    links.write(false);
    expect(c.written).toEqual(['?a=1']);
    search = '?a=2';
    links.write(true);
    expect(c.written).toEqual(['?a=1', '?a=2']);
  });

  it('holds a change back for the rest of 300 ms, then writes the latest with no further call', () => {
    const c = fakeClock();
    let search = '?clock=0';
    const links = linkWriter(
      byString(() => search),
      c.clock,
    );
    links.write(false);
    c.advance(100);
    search = '?clock=96';
    links.write(false);
    search = '?clock=97'; // the last step; the loop then sleeps and never calls again
    links.write(false);
    expect(c.written).toEqual(['?clock=0']);
    expect(c.pending()).toBe(1); // one trailing write, not one per call
    c.advance(199);
    expect(c.written).toEqual(['?clock=0']);
    c.advance(1);
    expect(c.written).toEqual(['?clock=0', '?clock=97']);
    expect(c.pending()).toBe(0);
  });

  it('a write now meanwhile makes the trailing write a no-op', () => {
    const c = fakeClock();
    let search = '?a=1';
    const links = linkWriter(
      byString(() => search),
      c.clock,
    );
    links.write(false);
    c.advance(50);
    search = '?a=2';
    links.write(false);
    links.write(true);
    c.advance(300);
    expect(c.written).toEqual(['?a=1', '?a=2']);
  });

  it('encodes nothing on a frame whose scene did not change, and once after a change', () => {
    const c = fakeClock();
    let state = { ball: 1 };
    let encoded = 0;
    const links = linkWriter(
      {
        key: () => [state],
        search: () => {
          encoded++;
          return `?ball=${state.ball}`;
        },
      },
      c.clock,
    );
    links.write(true);
    expect([encoded, c.written]).toEqual([1, ['?ball=1']]);
    for (let frame = 0; frame < 10; frame++) {
      c.advance(400); // past the rate limit: only the unchanged key holds the writer back
      links.write(false);
    }
    expect([encoded, c.written]).toEqual([1, ['?ball=1']]);
    state = { ball: 2 };
    links.write(false);
    links.write(false);
    expect([encoded, c.written]).toEqual([2, ['?ball=1', '?ball=2']]);
  });

  it('a changed scene with the same address is encoded a few times a second, written never', () => {
    const c = fakeClock();
    let step = 0;
    let encoded = 0;
    const links = linkWriter(
      {
        key: () => [step],
        search: () => {
          encoded++;
          return '?shot=1'; // a running worksheet keeps the shot's start in its address
        },
      },
      c.clock,
    );
    for (; step < 60; step++) {
      links.write(false);
      c.advance(1000 / 60);
    }
    expect(c.written).toEqual(['?shot=1']);
    expect(encoded).toBeGreaterThanOrEqual(3);
    expect(encoded).toBeLessThanOrEqual(5); // one second at most every 300 ms, not 60
  });
});
