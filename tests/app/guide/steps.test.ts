/**
 * The Worksheet guide's steps (issue 14, item 3): the worksheet's order, one link each, the
 * matching exercise, Q5's vectors appearing one at a time, and `?guide=` parsing.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { EXERCISE_INFO } from '../../../src/student/exercises';
import { GUIDE_STEPS, stepById, stepHref } from '../../../src/app/guide/steps';
import { readGuideLink } from '../../../src/app/guide/url';
import { GUIDE_STEP_IDS, readGuideParam } from '../../../src/app/guide/ids';
import { parseWorksheetUrl } from '../../../src/app/poolUrl';

describe('guide steps', () => {
  it('follow the worksheet: Part 1, Q3 a–c, Q4, Q5 steps 1–4, then the prediction', () => {
    expect(GUIDE_STEPS.map((s) => s.id)).toEqual([
      'part1',
      'q1',
      'q3a',
      'q3b',
      'q3c',
      'q4a',
      'q4b',
      'q4c',
      'q4d',
      'q5-1',
      'q5-2',
      'q5-3',
      'q5-4',
      'predict',
      'reflection',
    ]);
  });

  it('each has something to do, a why, and an exercise of its own page where one exists', () => {
    for (const s of GUIDE_STEPS) {
      expect(s.todo.length, s.id).toBeGreaterThan(0);
      expect(s.why.length, s.id).toBeGreaterThan(80);
      if (s.exercise) {
        const scene = EXERCISE_INFO[s.exercise].scene;
        expect(scene, s.id).toBe(s.setup.page === 'pool' ? 'worksheet' : 'pong');
      }
    }
  });

  it('links: Part 1 opens Pong on the engine, the rest their own page', () => {
    expect(stepHref(stepById('part1')!)).toBe('pong.html?physics=engine&guide=part1');
    expect(stepHref(stepById('q3c')!)).toBe('pong.html?guide=q3c');
    expect(stepHref(stepById('q4d')!)).toBe('pool.html?guide=q4d');
  });

  it('Q5: perp, n, P and vf appear one at a time', () => {
    const layers = (id: string) => {
      const s = stepById(id)!.setup;
      if (s.page !== 'pool') throw new Error(id);
      expect(s.toBounce).toBe(true);
      return s.layers;
    };
    expect(layers('q5-1')).toContain('perp');
    expect(layers('q5-1')).not.toContain('normal');
    expect(layers('q5-2')).toContain('normal');
    expect(layers('q5-2')).not.toContain('projection');
    expect(layers('q5-3')).toContain('projection');
    expect(layers('q5-3')).not.toContain('vf');
    expect(layers('q5-4')).toContain('vf');
  });

  it('Q4d stops the ball; the prediction hides the answers', () => {
    const q4d = stepById('q4d')!.setup;
    expect(q4d.page === 'pool' && q4d.spec.velocity === undefined && q4d.spec.paused).toBe(true);
    const p = stepById('predict')!.setup;
    expect(p.page === 'pool' && p.predict).toBe(true);
    if (p.page === 'pool') {
      for (const hidden of ['normal', 'projection', 'twoP', 'vf'] as const)
        expect(p.layers).not.toContain(hidden);
    }
  });

  it('every id is listed in docs/guide.md', () => {
    const doc = readFileSync(new URL('../../../docs/guide.md', import.meta.url), 'utf8');
    for (const s of GUIDE_STEPS) expect(doc, s.id).toContain(`\`${s.id}\``);
  });
});

describe('readGuideLink', () => {
  it('no parameter: no step, no notice', () => {
    expect(readGuideLink('?scene=worksheet')).toEqual({ step: null, notice: null });
  });
  it('a known id opens it (the last one wins)', () => {
    expect(readGuideLink('?guide=q3a&guide=q4b').step?.id).toBe('q4b');
  });
  it.each(['?guide=nope', '?guide=', `?guide=${'x'.repeat(5000)}`])(
    'an unknown id %#: a short notice and the first step',
    (search) => {
      const r = readGuideLink(search);
      expect(r.step?.id).toBe('part1');
      expect(r.notice).toMatch(/There is no guide step/);
      expect(r.notice!.length).toBeLessThan(400);
    },
  );
});

describe('readGuideParam (the step a page keeps in its address before the guide loads)', () => {
  it('names the same steps, in the same order, as GUIDE_STEPS', () => {
    expect([...GUIDE_STEP_IDS]).toEqual(GUIDE_STEPS.map((s) => s.id));
  });
  it('agrees with readGuideLink on every step, on repeats and on bad values', () => {
    for (const search of [
      '',
      '?scene=pool',
      ...GUIDE_STEPS.map((s) => `?guide=${s.id}`),
      '?guide=q3a&guide=q4b',
      '?guide=%20q5-2%20',
      '?guide=Q4A',
      '?guide=nope',
      '?guide=',
    ]) {
      expect(readGuideParam(search)?.id ?? null, search).toBe(
        readGuideLink(search).step?.id ?? null,
      );
    }
  });
  it('keeps a bad value only to report it; the id to open is the first step', () => {
    expect(readGuideParam('?guide=q99')).toEqual({ id: 'part1', bad: 'q99' });
    expect(readGuideParam('?guide=')).toEqual({ id: 'part1', bad: '' });
    expect(readGuideParam('?guide=q4c')).toEqual({ id: 'q4c', bad: null });
    expect(readGuideParam('?paused=1')).toBeNull();
  });
  it('the pool page reads it with its own parameters, without a notice of its own', () => {
    expect(parseWorksheetUrl('?guide=q5-3&paused=1').guide).toBe('q5-3');
    const bad = parseWorksheetUrl('?guide=%3Cscript%3E');
    expect(bad.guide).toBe('part1');
    expect(bad.problems).toEqual([]); // the guide's own notice says it (mount.ts)
    expect(parseWorksheetUrl('?paused=1').guide).toBeNull();
  });
});
