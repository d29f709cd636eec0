import { describe, expect, it } from 'vitest';
import { encodeTableUrl, parseWorksheetUrl } from '../../../src/app/poolUrl';
import { applyPoolAction, rackBreak, stepTable } from '../../../src/sim/pool';

describe('the full table in a link', () => {
  it('round-trips a table mid-break to the bit, and stepping both gives the same table', () => {
    let s = rackBreak({ speed: 9, angle: 1.5, seed: 7 });
    for (let i = 0; i < 40; i++) s = stepTable(s).state;
    const link = encodeTableUrl(s, { paused: true });
    const parsed = parseWorksheetUrl(link);
    expect(parsed.problems).toEqual([]);
    expect(parsed.scene).toBe('pool');
    const t = parsed.table!;
    expect(t.balls).toEqual(s.balls);
    for (const k of [
      'time',
      'steps',
      'shots',
      'potted',
      'racks',
      'escapes',
      'phase',
      'dt',
      'method',
    ] as const) {
      expect(t[k]).toEqual(s[k]);
    }
    let a = s;
    let b = t;
    for (let i = 0; i < 200; i++) {
      a = stepTable(a).state;
      b = stepTable(b).state;
    }
    expect(b.balls).toEqual(a.balls);
  });

  it('keeps potted and escaped balls, and steps= and mark= beside it', () => {
    const base = rackBreak();
    const s = {
      ...base,
      balls: base.balls.map((b) =>
        b.id === 5
          ? { ...b, pocketed: true, pocket: 2 }
          : b.id === 9
            ? { ...b, pocketed: true, escaped: true }
            : b,
      ),
      potted: 1,
      escapes: 1,
    };
    const p = parseWorksheetUrl(
      encodeTableUrl(s, { steps: 12, mark: { kind: 'escaped', at: { x: 0.5, y: -0.25 } } }),
    );
    expect(p.problems).toEqual([]);
    expect(p.table!.balls.find((b) => b.id === 5)).toMatchObject({ pocketed: true, pocket: 2 });
    expect(p.table!.balls.find((b) => b.id === 9)).toMatchObject({ pocketed: true, escaped: true });
    expect(p.steps).toBe(12);
    expect(p.mark).toEqual({ kind: 'escaped', at: { x: 0.5, y: -0.25 } });
  });

  it.each([
    ['a missing ball', (q: string) => q.replace(/;15:[^;&]*/, ''), /ball 15 is missing/],
    ['a ball twice', (q: string) => q.replace(/balls=0:/, 'balls=1:0,0;0:'), /twice|overlap/],
    [
      'a ball off the cloth',
      (q: string) => q.replace(/balls=0:[^;]*/, 'balls=0:9,9'),
      /off the cloth/,
    ],
    ['garbage', (q: string) => q.replace(/balls=[^&]*/, 'balls=%3Cb%3E'), /bad item/],
    ['two balls on one spot', (q: string) => q.replace(/;2:[^;]*/, ';2:0.635,0'), /overlap/],
  ])('refuses %s with a notice and a fresh rack', (_name, edit, why) => {
    const rack = rackBreak();
    const moved = applyPoolAction(rack, { type: 'placeBall', id: 1, to: { x: 0.635, y: 0 } }).state;
    const p = parseWorksheetUrl(edit(encodeTableUrl(moved)));
    expect(p.table).toBeNull();
    expect(p.problems.join(' ')).toMatch(why);
    expect(p.problems.join(' ')).toMatch(/fresh rack/);
  });

  it('refuses a bad mark without losing the rest of the link', () => {
    const p = parseWorksheetUrl('?scene=worksheet&ball=1,1&mark=boom,1,2');
    expect(p.mark).toBeNull();
    expect(p.fellBack).toBe(false);
    expect(p.spec.ball).toEqual({ x: 1, y: 1 });
    expect(p.problems.join(' ')).toMatch(/mark=/);
  });
});
