import { describe, expect, it } from 'vitest';
import { encodeTableUrl, parseWorksheetUrl } from '../../../src/app/poolUrl';
import { parseRules, rulesText } from '../../../src/app/pool/tableLink';
import {
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  applyPoolAction,
  rackBreak,
  stepTable,
} from '../../../src/sim/pool';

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

describe('table rules in the link (rules=)', () => {
  it('the default table writes no rules; the lab rules write rules=lab and read back', () => {
    expect(encodeTableUrl(rackBreak())).not.toMatch(/rules=/);
    const lab = rackBreak({ rules: LAB_TABLE_RULES, speed: 3 });
    let s = lab;
    for (let i = 0; i < 30; i++) s = stepTable(s).state;
    const url = encodeTableUrl(s, { paused: true });
    expect(new URLSearchParams(url).get('rules')).toBe('lab');
    const parsed = parseWorksheetUrl(url);
    expect(parsed.problems).toEqual([]);
    expect(parsed.rules).toEqual(LAB_TABLE_RULES);
    expect(parsed.table!.rules).toEqual(LAB_TABLE_RULES);
    expect(parsed.table!.balls).toEqual(s.balls);
    // The link's table runs the lab's rules: both step the same (no rolling, pockets closed).
    let a = s;
    let b = parsed.table!;
    for (let i = 0; i < 120; i++) {
      a = stepTable(a).state;
      b = stepTable(b).state;
    }
    expect(b.balls).toEqual(a.balls);
    expect(b.potted).toBe(0);
  });

  it('other rules are written field by field, and a fresh rack takes them too', () => {
    const rules = { rolling: false, pockets: true, ballRestitution: 0.9, cushionRestitution: 0.25 };
    expect(rulesText(rules)).toBe('0,1,0.9,0.25');
    expect(parseRules('0,1,0.9,0.25')).toEqual(rules);
    expect(parseRules('table')).toEqual(DEFAULT_TABLE_RULES);
    const fresh = parseWorksheetUrl('?scene=pool&rules=lab');
    expect(fresh.problems).toEqual([]);
    expect(fresh.table).toBeNull(); // no balls: the page racks with `rules`
    expect(fresh.rules).toEqual(LAB_TABLE_RULES);
  });

  it.each(['', 'lab2', '1,1,1', '1,1,1.5,0', '2,0,1,1', '1,0,NaN,1', '1,0,1,1e-400'])(
    'a bad rules=%j says so and keeps the pool table',
    (text) => {
      const parsed = parseWorksheetUrl(`?scene=pool&rules=${encodeURIComponent(text)}`);
      expect(parsed.rules).toEqual(DEFAULT_TABLE_RULES);
      expect(parsed.problems).toEqual([
        expect.stringMatching(/^Ignored bad parameter rules=.*; using the pool table\.$/),
      ]);
    },
  );

  it('under the lab rules a link may hold overlaps and speeds the lab makes (up to 2000 m/s)', () => {
    const base = rackBreak({ rules: LAB_TABLE_RULES });
    const [cue, one, ...rest] = base.balls;
    const overlapping = {
      ...base,
      balls: [
        {
          ...cue!,
          position: { x: one!.position.x - 0.01, y: one!.position.y },
          velocity: { x: 1714, y: 0 },
        },
        one!,
        ...rest,
      ],
      phase: 'rolling' as const,
    };
    const parsed = parseWorksheetUrl(encodeTableUrl(overlapping));
    expect(parsed.problems).toEqual([]);
    expect(parsed.table!.balls[0]!.velocity.x).toBe(1714);
    // The same on the pool table's own rules is refused, as before: too fast, and overlapping.
    const own = { ...overlapping, rules: DEFAULT_TABLE_RULES };
    expect(parseWorksheetUrl(encodeTableUrl(own)).problems[0]).toMatch(/faster than 1000 m\/s/);
    const slow = {
      ...own,
      balls: [{ ...own.balls[0]!, velocity: { x: 1, y: 0 } }, ...own.balls.slice(1)],
    };
    expect(parseWorksheetUrl(encodeTableUrl(slow)).problems[0]).toMatch(/overlap/);
    const tooFast = {
      ...overlapping,
      balls: [
        { ...overlapping.balls[0]!, velocity: { x: 2001, y: 0 } },
        ...overlapping.balls.slice(1),
      ],
    };
    expect(parseWorksheetUrl(encodeTableUrl(tooFast)).problems[0]).toMatch(/faster than 2000 m\/s/);
  });

  it('a mark with a focus point reads back, and an odd number of coordinates is refused', () => {
    const mark = { kind: 'tunnel' as const, at: { x: 1.27, y: 0.5 }, focus: { x: -0.1, y: 3e-17 } };
    const parsed = parseWorksheetUrl(encodeTableUrl(rackBreak(), { mark }));
    expect(parsed.mark).toEqual(mark);
    const bad = parseWorksheetUrl('?scene=pool&mark=tunnel,1,2,3');
    expect(bad.mark).toBeNull();
    expect(bad.problems[0]).toMatch(/mark=/);
  });
});
