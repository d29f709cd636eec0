import { describe, expect, it } from 'vitest';
import { History, recordPoolEvents, recordWorksheetEvents } from '../../../src/app/pool/history';
import type { PoolEvent } from '../../../src/sim/pool';

const limits = { trailPoints: 3, logLines: 4, marks: 2 };
const names = { pocket: (i: number) => `pocket ${i}`, method: 'swept' };
const pocket = (id: number, time: number): PoolEvent => ({ type: 'pocket', id, pocket: 1, time });

describe('History', () => {
  // The bug: after a break that potted balls 13 and 15 in two different steps, the settle line
  // said "potted 0 this shot": only the settling step's pockets were counted.
  it('counts every object ball potted since the shot, across steps, on the settle line', () => {
    const h = new History(limits);
    recordPoolEvents(h, [{ type: 'shot', velocity: { x: 5, y: 0 } }], names);
    recordPoolEvents(h, [pocket(13, 0.5)], names);
    recordPoolEvents(h, [], names);
    recordPoolEvents(h, [pocket(15, 1.2), pocket(0, 1.2)], names); // the cue ball is not counted
    recordPoolEvents(h, [{ type: 'settled', scratch: true, pottedThisShot: 0 }], names);
    expect(h.log.at(-1)?.text).toBe('scratch: ball in hand · potted 2 this shot');
    // The next shot starts again from 0.
    recordPoolEvents(h, [{ type: 'shot', velocity: { x: 1, y: 0 } }], names);
    recordPoolEvents(h, [{ type: 'settled', scratch: false, pottedThisShot: 0 }], names);
    expect(h.log.at(-1)?.text).toBe('settled · potted 0 this shot');
  });

  it('keeps at most the limits of trail points, log lines and marks, newest last', () => {
    const h = new History(limits);
    for (let i = 0; i < 5; i++) h.trail(1, { x: i, y: 0 });
    h.trail(1, { x: 4, y: 0 }); // a repeat of the last point is skipped
    expect(h.trails.get(1)).toEqual([
      { x: 2, y: 0 },
      { x: 3, y: 0 },
      { x: 4, y: 0 },
    ]);
    for (let i = 0; i < 6; i++) h.write(`line ${i}`);
    expect(h.log.map((l) => l.text)).toEqual(['line 2', 'line 3', 'line 4', 'line 5']);
    for (let i = 0; i < 3; i++) h.contact({ x: i, y: 0 }, { x: 0, y: 1 }, i);
    expect(h.marks.map((m) => m.time)).toEqual([1, 2]);
    expect(h.fading(2, 2).map((m) => m.age)).toEqual([0.5, 0]);
  });

  it('logs worksheet contacts, flags energy gain, and returns refusals for a notice', () => {
    const h = new History(limits);
    const v0 = h.logVersion;
    const refused = recordWorksheetEvents(h, [
      {
        type: 'contact',
        time: 0.25,
        wallIndex: 0,
        point: { x: 1, y: 2 },
        normal: { x: 0, y: 1 },
        vi: { x: 1, y: -1 },
        vf: { x: 1, y: 2 },
        speedIn: 1.41,
        speedOut: 2.24,
        restitution: 2,
        addsEnergy: true,
      },
      { type: 'refused', reason: 'too short' },
    ]);
    expect(refused).toEqual(['too short']);
    expect(h.log).toHaveLength(1);
    expect(h.log[0]?.energy).toBe(true);
    expect(h.log[0]?.text).toMatch(/^t 0\.250 s · wall 0 .*adds energy$/);
    expect(h.marks).toEqual([{ point: { x: 1, y: 2 }, normal: { x: 0, y: 1 }, time: 0.25 }]);
    expect(h.logVersion).toBeGreaterThan(v0);
  });
});
