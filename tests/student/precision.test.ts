/**
 * Float answers (a C# program, `precision: 'single'`) are judged with float's round-off allowed
 * for, and nothing more: an answer a few float roundings from the reference passes, a real
 * mistake still fails with its hint, a boolean is never changed, and a double program keeps the
 * judge's own tolerance.
 */
import { describe, expect, it } from 'vitest';
import { casesFor } from '../../src/student/cases';
import { type CaseReply, expectedFor, judgeReplies } from '../../src/student/judge';
import { SINGLE_TOL, forgiveRounding } from '../../src/student/precision';
import type { Copied } from '../../src/student/sandboxProtocol';
import type { Vec2 } from '../../src/physics';

const f = Math.fround;
const vec = (v: Vec2): Copied => ({
  $type: 'object',
  keys: ['x', 'y'],
  fields: { x: v.x, y: v.y, position: undefined, velocity: undefined },
});
const returned = (v: Vec2): CaseReply => ({ kind: 'returned', value: vec(v), calls: null });

describe('forgiveRounding', () => {
  it('takes an answer within float round-off as the reference', () => {
    const expected = { x: 0.9486832980505138, y: -0.31622776601683794 };
    const got = { x: expected.x * (1 + 4e-6), y: expected.y };
    expect(forgiveRounding(got, expected)).toBe(expected);
    expect(forgiveRounding({ x: f(expected.x), y: f(expected.y) }, expected)).toBe(expected);
  });
  it('leaves a wrong answer its own numbers', () => {
    const expected = { x: 1, y: 0 };
    const got = { x: 1 + 20 * SINGLE_TOL, y: 0 };
    expect(forgiveRounding(got, expected)).toBe(got);
    expect(forgiveRounding({ x: -1, y: 0 }, expected)).toEqual({ x: -1, y: 0 });
  });
  it('scales with the vector: a long answer may be off by more in absolute terms', () => {
    const expected = { x: 1000, y: 0 };
    expect(forgiveRounding({ x: 1000.004, y: 0 }, expected)).toBe(expected);
    expect(forgiveRounding({ x: 1000.02, y: 0 }, expected)).toEqual({ x: 1000.02, y: 0 });
  });
  it('a ball motion: position and velocity each within round-off', () => {
    const expected = { position: { x: 1, y: 4.25 }, velocity: { x: 2, y: -3 } };
    const near = { position: { x: 1, y: f(4.25 + 1e-6) }, velocity: { x: 2, y: -3 } };
    expect(forgiveRounding(near, expected)).toBe(expected);
    const moved = { position: { x: 1, y: 4.25 }, velocity: { x: 2, y: 3 } };
    expect(forgiveRounding(moved, expected)).toBe(moved);
  });
  it('never changes a boolean', () => {
    expect(forgiveRounding(false, true)).toBe(false);
    expect(forgiveRounding(true, false)).toBe(true);
  });
});

describe("the judge with a program's precision", () => {
  const cases = casesFor('normalVector');
  /** Every case answered with the reference off by `rel` of its length in x. */
  const off = (rel: number) =>
    cases.map((c) => {
      const e = expectedFor(c) as Vec2;
      return returned({ x: e.x + rel * Math.max(1, Math.hypot(e.x, e.y)), y: e.y });
    });
  it('5e-6 off (float round-off): a pass in single precision, a fail in double', () => {
    const replies = off(5e-6);
    const single = judgeReplies('normalVector', cases, replies, replies, { precision: 'single' });
    expect(single.outcome.kind).toBe('pass');
    const double = judgeReplies('normalVector', cases, replies, replies);
    expect(double.outcome.kind).toBe('fail');
  });
  it('1e-3 off: a fail in single precision too', () => {
    const replies = off(1e-3);
    const r = judgeReplies('normalVector', cases, replies, replies, { precision: 'single' });
    expect(r.outcome.kind).toBe('fail');
    expect(r.failed).toBeGreaterThan(0);
  });
});
