import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { encodeWorksheetUrl, parseWorksheetUrl } from '../../../src/app/poolUrl';
import { DEFAULT_WORKSHEET_SPEC, type WorksheetSpec } from '../../../src/sim/worksheet';
import { checkProperty } from '../../matchers';

describe('pool URL state', () => {
  it('round-trips a full scene exactly', () => {
    const spec: WorksheetSpec = {
      ball: { x: -1.25, y: 0.1 + 0.2 },
      velocity: { x: 123.456, y: -1e-7 },
      radius: 0.05,
      wall: { a: { x: 1, y: -1 }, b: { x: 1.5, y: 2 } },
      walls: [
        { a: { x: -3, y: -3 }, b: { x: 3, y: -3 } },
        { a: { x: -3, y: 3 }, b: { x: 3, y: 3 } },
      ],
      method: 'substep',
      substeps: 8,
      dt: 1 / 120,
      paused: true,
      table: { min: { x: -4, y: -4 }, max: { x: 4, y: 4 } },
    };
    const url = encodeWorksheetUrl(spec);
    expect(url.startsWith('?scene=worksheet&ball=')).toBe(true);
    const parsed = parseWorksheetUrl(url);
    expect(parsed.problems).toEqual([]);
    expect(parsed.fellBack).toBe(false);
    expect(parsed.scene).toBe('worksheet');
    expect(parsed.spec).toEqual(spec);
  });

  it('round-trips random scenes (property)', () => {
    const coord = fc.double({ min: -1000, max: 1000, noNaN: true, noDefaultInfinity: true });
    const pt = fc.record({ x: coord, y: coord });
    checkProperty(
      fc.property(
        pt,
        pt,
        pt,
        pt,
        fc.double({ min: 1e-3, max: 100, noNaN: true }),
        (ball, v, a, b, r) => {
          // A wall shorter than half the radius is refused (as a handle drag refuses it).
          fc.pre(Math.hypot(b.x - a.x, b.y - a.y) >= r / 2);
          const spec: WorksheetSpec = { ball, velocity: v, radius: r, wall: { a, b } };
          const parsed = parseWorksheetUrl(encodeWorksheetUrl(spec));
          expect(parsed.problems).toEqual([]);
          // To the bit, including the sign of zero (−0 is written "-0").
          expect(parsed.spec.ball).toEqual(ball);
          expect(parsed.spec.velocity).toEqual(v);
          expect(parsed.spec.radius).toBe(r);
          expect(parsed.spec.wall).toEqual({ a, b });
        },
      ),
      200,
    );
  });

  it('an empty URL is the default scene with no problems', () => {
    const parsed = parseWorksheetUrl('');
    expect(parsed.problems).toEqual([]);
    expect(parsed.spec).toEqual(DEFAULT_WORKSHEET_SPEC);
  });

  it('method alone keeps the default table and changes only the method', () => {
    const parsed = parseWorksheetUrl('?method=discrete&paused=1');
    expect(parsed.problems).toEqual([]);
    expect(parsed.spec).toEqual({ ...DEFAULT_WORKSHEET_SPEC, method: 'discrete', paused: true });
  });

  it('scene=pool is read, with the method for the table', () => {
    const parsed = parseWorksheetUrl('?scene=pool&method=substep&substeps=16');
    expect(parsed.scene).toBe('pool');
    expect(parsed.spec.method).toBe('substep');
    expect(parsed.spec.substeps).toBe(16);
    expect(parsed.given.method).toBe(true);
  });

  it.each([
    ['NaN ball', '?ball=NaN,0', /ball/],
    ['huge ball', '?ball=1e300,0', /ball/],
    ['Infinity speed', '?ball=0,0&v=Infinity,0', /"v"|v=/],
    ['negative radius', '?ball=0,0&r=-0.5', /r=/],
    ['zero radius', '?ball=0,0&r=0', /r=/],
    ['a = b wall', '?ball=0,0&wall=1,1,1,1', /a = b/],
    ['garbage wall', '?wall=%3Cscript%3Ealert(1)%3C/script%3E', /wall=/],
    ['short wall', '?wall=1,2,3', /four numbers/],
    ['a = b extra wall', '?walls=0,0,1,1;2,2,2,2', /wall 2/],
    ['hex number', '?r=0x10', /r=/],
    ['empty number', '?dt=', /dt=/],
    ['dt too big', '?dt=100', /dt=/],
    ['inverted table', '?table=1,1,0,0', /table/],
  ])('%s falls back to the default scene and says why', (_name, search, message) => {
    const parsed = parseWorksheetUrl(search);
    expect(parsed.fellBack).toBe(true);
    expect(parsed.spec).toEqual(DEFAULT_WORKSHEET_SPEC);
    expect(parsed.problems.join(' ')).toMatch(message);
    expect(parsed.problems.join(' ')).toMatch(/default worksheet scene/);
  });

  it('a bad method or substeps also falls back, naming the parameter', () => {
    const parsed = parseWorksheetUrl('?method=teleport&substeps=-3');
    expect(parsed.spec).toEqual(DEFAULT_WORKSHEET_SPEC);
    expect(parsed.problems.join(' ')).toMatch(/method/);
    expect(parsed.problems.join(' ')).toMatch(/substeps/);
  });

  it('unknown parameters are reported but do not change the scene', () => {
    const parsed = parseWorksheetUrl('?foo=1&method=pushout');
    expect(parsed.fellBack).toBe(false);
    expect(parsed.spec.method).toBe('pushout');
    expect(parsed.problems).toEqual(['Ignored unknown parameter "foo".']);
  });

  it('never throws on random garbage', () => {
    checkProperty(
      fc.property(fc.string({ maxLength: 200 }), (s) => {
        const parsed = parseWorksheetUrl(s);
        expect(Number.isFinite(parsed.spec.radius)).toBe(true);
        expect(parsed.spec.radius).toBeGreaterThan(0);
      }),
      300,
    );
  });
});
