/**
 * Question 1's practice quiz: at least ten questions covering the worksheet's topics, each with
 * one right answer among distinct choices and a why; a "Show me" names a real Pong set-up.
 */
import { describe, expect, it } from 'vitest';
import { BUG_NAMES } from '../../../src/sim/pong';
import { QUIZ, checkAnswer } from '../../../src/app/guide/quizQuestions';

describe('the practice quiz', () => {
  it('has at least ten questions, ids unique, on every topic the worksheet lists', () => {
    expect(QUIZ.length).toBeGreaterThanOrEqual(10);
    expect(new Set(QUIZ.map((q) => q.id)).size).toBe(QUIZ.length);
    const topics = new Set(QUIZ.map((q) => q.topic));
    for (const t of [
      'Rigidbody2D body types',
      'Colliders',
      'A bouncy Physics Material 2D',
      'Gravity scale',
      'Update and FixedUpdate',
      'Moving a kinematic paddle',
      'Velocity and AddForce',
      'Continuous collision detection',
      'The dot product',
      'A normal',
      'A reflection',
    ]) {
      expect(topics, t).toContain(t);
    }
  });

  it('each question: distinct choices, one answer among them, a why', () => {
    for (const q of QUIZ) {
      expect(q.choices.length, q.id).toBeGreaterThanOrEqual(3);
      expect(new Set(q.choices).size, q.id).toBe(q.choices.length);
      expect(q.answer, q.id).toBeGreaterThanOrEqual(0);
      expect(q.answer, q.id).toBeLessThan(q.choices.length);
      expect(q.why.length, q.id).toBeGreaterThan(60);
    }
  });

  it('checks an answer at once: right says so, wrong names the answer; both give the why', () => {
    for (const q of QUIZ) {
      const right = checkAnswer(q, q.answer);
      expect(right.ok).toBe(true);
      expect(right.text).toContain(q.why);
      const wrong = checkAnswer(q, (q.answer + 1) % q.choices.length);
      expect(wrong.ok).toBe(false);
      expect(wrong.text).toContain(q.choices[q.answer]!);
      expect(wrong.text).toContain(q.why);
    }
  });

  it('the maths answers are the maths', () => {
    const dot = QUIZ.find((q) => q.id === 'dot')!;
    expect(dot.choices[dot.answer]).toMatch(/^0:/); // (3, 4)·(−4, 3) = −12 + 12
    const refl = QUIZ.find((q) => q.id === 'reflection')!;
    expect(refl.choices[refl.answer]).toBe('(4, −3)'); // vi − 2(vi·n)n, n = (0, −1)
  });

  it('"Show me" asks for a demo Pong has', () => {
    const shown = QUIZ.filter((q) => q.showMe);
    expect(shown.length).toBeGreaterThan(2);
    for (const q of shown) if (q.showMe!.demo) expect(BUG_NAMES).toContain(q.showMe!.demo);
  });
});
