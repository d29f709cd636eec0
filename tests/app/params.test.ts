import { describe, expect, it } from 'vitest';
import { ParamReader, parseNumber } from '../../src/app/params';

describe('parseNumber', () => {
  it('accepts plain decimal and exponent notation', () => {
    expect(parseNumber('12')).toBe(12);
    expect(parseNumber(' -0.5 ')).toBe(-0.5);
    expect(parseNumber('.25')).toBe(0.25);
    expect(parseNumber('1e3')).toBe(1000);
  });

  it('rejects what Number() would quietly accept or turn into NaN/Infinity', () => {
    for (const t of ['', ' ', '0x10', 'abc', 'NaN', 'Infinity', '1e999', '1,5', '3px', '--1']) {
      expect(parseNumber(t), t).toEqual({ error: expect.any(String) });
    }
  });

  it('checks ranges and whole numbers', () => {
    expect(parseNumber('5', { min: 0, max: 10 })).toBe(5);
    expect(parseNumber('11', { min: 0, max: 10 })).toEqual({
      error: 'expected a number from 0 to 10',
    });
    expect(parseNumber('-1', { min: 0 })).toEqual({ error: 'expected a number ≥ 0' });
    expect(parseNumber('2.5', { integer: true })).toEqual({ error: 'expected a whole number' });
  });
});

describe('ParamReader', () => {
  it('returns defaults with no problems when parameters are absent', () => {
    const p = new ParamReader('');
    expect(p.number('speed', 300)).toBe(300);
    expect(p.oneOf('mode', ['ai', '2p'] as const, 'ai')).toBe('ai');
    expect(p.vector('v', { x: 1, y: 2 })).toEqual({ x: 1, y: 2 });
    expect(p.boolean('debug', false)).toBe(false);
    expect(p.problems).toEqual([]);
  });

  it('reads good values', () => {
    const p = new ParamReader('?speed=450&mode=2p&v=-3,4.5&debug&dts=1,2,4&mute=off');
    expect(p.number('speed', 300, { min: 1, max: 1000 })).toBe(450);
    expect(p.oneOf('mode', ['ai', '2p'] as const, 'ai')).toBe('2p');
    expect(p.vector('v', { x: 0, y: 0 })).toEqual({ x: -3, y: 4.5 });
    expect(p.boolean('debug', false)).toBe(true);
    expect(p.boolean('mute', true)).toBe(false);
    expect(p.list('dts', (t) => (/^\d+$/.test(t) ? Number(t) : undefined), [])).toEqual([1, 2, 4]);
    expect(p.problems).toEqual([]);
  });

  it('ignores bad values with a readable problem naming the parameter and the default', () => {
    const p = new ParamReader('speed=fast&mode=cheat&v=1,NaN&debug=maybe');
    expect(p.number('speed', 300, { min: 1, max: 1000 })).toBe(300);
    expect(p.oneOf('mode', ['ai', '2p'] as const, 'ai')).toBe('ai');
    expect(p.vector('v', { x: 0, y: 1 })).toEqual({ x: 0, y: 1 });
    expect(p.boolean('debug', false)).toBe(false);
    expect(p.problems).toEqual([
      'Ignored bad parameter speed="fast" (expected a number from 1 to 1000); using 300.',
      'Ignored bad parameter mode="cheat" (expected one of ai, 2p); using ai.',
      'Ignored bad parameter v="1,NaN" (expected "x,y" with each a number); using 0,1.',
      'Ignored bad parameter debug="maybe" (expected true or false); using false.',
    ]);
  });

  it('rejects a vector with the wrong number of parts or out of range', () => {
    const p = new ParamReader('a=1&b=1,2,3&c=5,-1');
    expect(p.vector('a', { x: 0, y: 0 })).toEqual({ x: 0, y: 0 });
    expect(p.vector('b', { x: 0, y: 0 })).toEqual({ x: 0, y: 0 });
    expect(p.vector('c', { x: 0, y: 0 }, { min: 0 })).toEqual({ x: 0, y: 0 });
    expect(p.problems).toHaveLength(3);
  });

  it('rejects a whole list when one item is bad or the count is wrong', () => {
    const p = new ParamReader('a=1,x,3&b=1,2,3');
    const num = (t: string) => (/^\d+$/.test(t) ? Number(t) : undefined);
    expect(p.list('a', num, [9])).toEqual([9]);
    expect(p.list('b', num, [9], { maxItems: 2 })).toEqual([9]);
    expect(p.problems[0]).toMatch(/bad item "x"/);
    expect(p.problems[1]).toMatch(/0 to 2 items/);
  });

  it('uses the last of repeated parameters and truncates very long values in messages', () => {
    const long = 'x'.repeat(100);
    const p = new ParamReader(`n=1&n=2&m=${long}`);
    expect(p.number('n', 0)).toBe(2);
    p.number('m', 0);
    expect(p.problems[0]!.length).toBeLessThan(120);
  });

  it('reports parameters nobody read', () => {
    const p = new ParamReader('speed=1&typo=2');
    p.number('speed', 0);
    p.reportUnknown();
    expect(p.problems).toEqual(['Ignored unknown parameter "typo".']);
  });

  it('survives a broken percent-encoding', () => {
    const p = new ParamReader('?speed=%E0%A4%A&mode=%');
    expect(p.number('speed', 7)).toBe(7);
    expect(p.oneOf('mode', ['a'] as const, 'a')).toBe('a');
    expect(p.problems).toHaveLength(2);
  });
});

describe('ParamReader notices stay short (issue 10, item 19)', () => {
  it('two unknown names are listed; more become "and N more"; long names are cut', () => {
    const two = new ParamReader('?a=1&b=2');
    two.reportUnknown();
    expect(two.problems).toEqual(['Ignored unknown parameters "a" and "b".']);
    const many = new ParamReader(`?${'n'.repeat(60)}=1&b&c&d&e`);
    many.reportUnknown();
    expect(many.problems).toEqual([
      `Ignored unknown parameters "${'n'.repeat(24)}…", "b", "c" and 2 more.`,
    ]);
  });

  it('summary() joins at most three problems and counts the rest', () => {
    const p = new ParamReader('?w=x&h=y&r=z&s=q');
    for (const name of ['w', 'h', 'r', 's']) p.number(name, 1);
    expect(p.problems).toHaveLength(4);
    expect(p.summary()).toMatch(
      /^Ignored bad parameter w="x".*\(and 1 more problems with this address\)$/,
    );
    expect(new ParamReader('').summary()).toBeNull();
  });

  it('a huge bad value is quoted shortened', () => {
    const p = new ParamReader(`?w=${'9'.repeat(5000)}x`);
    p.number('w', 1);
    expect(p.problems[0]!.length).toBeLessThan(160);
  });
});

describe('numbers a double cannot hold are refused, never rounded quietly (issue 10, item 24)', () => {
  // The bug: Number('1e-400') is 0, a whole number in range, so `seed=1e-400` silently became
  // seed 0 with no notice. The text names a positive number; storing it as 0 is a different value.
  it("a link's jobs=2.0000000000000001 (lab.html's rule) gives the fallback and says why", () => {
    const p = new ParamReader('?jobs=2.0000000000000001');
    expect(p.number('jobs', 0, { min: 1, max: 16, integer: true })).toBe(0);
    expect(p.summary()).toContain('jobs="2.0000000000000001"');
    expect(p.summary()).toContain('not exactly a whole number');
  });

  it('underflow to 0 is refused with a reason; a real 0 in any spelling is still 0', () => {
    for (const t of ['1e-400', '-1e-400', '0.000001e-330', '.5e-999']) {
      const r = parseNumber(t, { min: 0, max: 2 ** 31, integer: true });
      expect(r, t).toEqual({
        error: expect.stringMatching(
          /^too close to 0: it would be stored as 0; expected a whole number from 0 to 2147483648$/,
        ),
      });
      expect(parseNumber(t), t).toEqual({ error: expect.stringMatching(/too close to 0/) });
    }
    for (const t of ['0', '0.000', '0e-400', '00.0e5', '.0']) {
      expect(parseNumber(t, { integer: true }), t).toBe(0);
    }
    expect(parseNumber('-0', { integer: true })).toBe(-0); // links write -0 to keep the sign
  });

  it('overflow says so', () => {
    expect(parseNumber('1e400')).toEqual({
      error: 'too large: a number this big is stored as Infinity; expected a number',
    });
    expect(parseNumber('-2e308', { min: 0 })).toEqual({
      error: expect.stringMatching(/^too large/),
    });
  });

  it('a whole-number rule takes only text that is exactly a whole number a double holds', () => {
    // 2.0000000000000001 and 9007199254740993 (2^53 + 1) both read as whole doubles (2 and 2^53).
    expect(parseNumber('2.0000000000000001', { integer: true })).toEqual({
      error:
        'not exactly a whole number a double can hold: it would be stored as 2; expected a whole number',
    });
    expect(parseNumber('9007199254740993', { integer: true })).toEqual({
      error: expect.stringMatching(/stored as 9007199254740992/),
    });
    expect(parseNumber('1.5', { integer: true })).toEqual({ error: 'expected a whole number' });
    expect(parseNumber('0.5e1', { integer: true })).toBe(5);
    expect(parseNumber('12.000', { integer: true })).toBe(12);
    expect(parseNumber('1e3', { integer: true })).toBe(1000);
    expect(parseNumber('-4.20e1', { integer: true })).toBe(-42);
    expect(parseNumber('9007199254740992', { integer: true })).toBe(2 ** 53);
    expect(parseNumber('2147483648', { min: 0, max: 2 ** 31, integer: true })).toBe(2 ** 31);
    expect(parseNumber('1e20', { integer: true })).toBe(1e20); // 1e20 is a double exactly
  });

  it('non-integer rules keep the nearest double, subnormals included (links write them)', () => {
    expect(parseNumber('0.1')).toBe(0.1);
    expect(parseNumber('5e-324')).toBe(5e-324);
    expect(parseNumber(String(-2.5e-310))).toBe(-2.5e-310);
  });

  it("pong's seed reader: seed=1e-400 gives the fallback and a notice naming why", () => {
    const p = new ParamReader('?seed=1e-400');
    expect(p.number('seed', 1, { min: 0, max: 2 ** 31, integer: true })).toBe(1);
    expect(p.problems).toEqual([
      'Ignored bad parameter seed="1e-400" (too close to 0: it would be stored as 0; expected a whole number from 0 to 2147483648); using 1.',
    ]);
  });
});
