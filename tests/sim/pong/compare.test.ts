/**
 * Side by side: the miss watch by hand (a ball through a paddle's face is a missed hit; a front
 * hit or a pass outside the paddle's ends is not), and each demo serve run under both physics:
 * by hand no speed drift and no missed hit, on the engine the effect the serve is built for.
 */
import { describe, expect, it } from 'vitest';
import {
  COMPARE_SERVES,
  type Contact,
  PONG_DT,
  compareStart,
  createCompareRun,
  createPongConfig,
  paddleBox,
  stepCompareRun,
  watchPaddle,
} from '../../../src/sim/pong';
import { createEnginePong } from '../../../src/sim/pong/engine';

const config = createPongConfig();
const left = paddleBox(config, 'left', 0); // x ∈ [−7.45, −7.15], y ∈ [−0.9, 0.9]
const r = 0.18;
const front = (side: 'left' | 'right'): Contact =>
  ({ kind: 'paddle', target: side, face: 'front' }) as unknown as Contact;

describe('watchPaddle', () => {
  it('a step from in front to beyond the back, crossing between the ends, is a miss', () => {
    expect(watchPaddle(false, 'left', left, { x: -6, y: 0.2 }, { x: -8, y: 0.2 }, r, [])).toEqual({
      armed: false,
      missed: true,
    });
  });
  it('over two steps (landing inside first) is a miss too', () => {
    const a = watchPaddle(false, 'left', left, { x: -6.5, y: 0 }, { x: -7.3, y: 0 }, r, []);
    expect(a).toEqual({ armed: true, missed: false });
    expect(watchPaddle(a.armed, 'left', left, { x: -7.3, y: 0 }, { x: -8.1, y: 0 }, r, [])).toEqual(
      { armed: false, missed: true },
    );
  });
  it('a front hit, a pass beyond the paddle’s ends and a ball coming back are not', () => {
    expect(
      watchPaddle(false, 'left', left, { x: -6, y: 0 }, { x: -8, y: 0 }, r, [front('left')]).missed,
    ).toBe(false);
    expect(
      watchPaddle(false, 'left', left, { x: -6, y: 1.2 }, { x: -8, y: 1.2 }, r, []).missed,
    ).toBe(false);
    expect(watchPaddle(true, 'left', left, { x: -7.3, y: 0 }, { x: -6.5, y: 0 }, r, [])).toEqual({
      armed: false,
      missed: false,
    });
  });
  it('mirrors for the right paddle', () => {
    const right = paddleBox(config, 'right', 0);
    expect(watchPaddle(false, 'right', right, { x: 6, y: 0 }, { x: 8, y: 0 }, r, []).missed).toBe(
      true,
    );
  });
});

function runBoth(id: (typeof COMPARE_SERVES)[number]['id'], steps: number) {
  const st = compareStart(id, config);
  const mover = createEnginePong(st.engine).move;
  let hand = createCompareRun(st.state);
  let engine = createCompareRun(st.state);
  let apart = 0;
  for (let k = 0; k < steps; k++) {
    hand = stepCompareRun(hand, PONG_DT);
    engine = stepCompareRun(engine, PONG_DT, { mover });
    if (!hand.done && !engine.done) {
      const a = hand.state.ball.position;
      const b = engine.state.ball.position;
      apart = Math.max(apart, Math.hypot(a.x - b.x, a.y - b.y));
    }
  }
  return { hand, engine, apart };
}

describe('the demo serves under both physics', () => {
  it('shallow: the engine loses 0.8 units/s of vertical speed (drift √(7²+0.8²) − 7); by hand none', () => {
    const { hand, engine, apart } = runBoth('shallow', 600);
    expect(Math.abs(hand.speedDrift)).toBeLessThan(1e-9);
    expect(engine.speedDrift).toBeCloseTo(7 - Math.hypot(7, 0.8), 6);
    expect(apart).toBeGreaterThan(1); // they part visibly
    expect(hand.missedHits + engine.missedHits).toBe(0);
  });
  it('tunnel: one missed hit on the engine (dynamic paddles, no bullet), none by hand', () => {
    const { hand, engine } = runBoth('tunnel', 200);
    expect(engine.missedHits).toBe(1);
    expect(engine.state.score).toEqual([0, 1]);
    expect(hand.missedHits).toBe(0);
    expect(hand.paddleHits).toBeGreaterThanOrEqual(1);
  });
  it('fast: the engine cuts 300.67 units/s to 240 on the first step; by hand it keeps it', () => {
    const { hand, engine } = runBoth('fast', 1);
    expect(engine.speedDrift).toBeCloseTo(240 - Math.hypot(300, 20), 6);
    expect(hand.speedDrift).toBe(0);
  });
  it('the hand-written run is the same every time (same serve, same players)', () => {
    const a = runBoth('seeded', 300).hand;
    const b = runBoth('seeded', 300).hand;
    expect(b.state).toEqual(a.state);
  });
});
