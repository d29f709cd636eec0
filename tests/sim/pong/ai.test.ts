import { describe, expect, it } from 'vitest';
import {
  AI_PROFILES,
  DEFAULT_PONG_CONFIG,
  DIFFICULTIES,
  IDLE_PADDLE,
  type PongState,
  PONG_DT,
  createAi,
  createAiMatch,
  createPongState,
  faceX,
  predictIntercept,
  stepAi,
  stepAiMatch,
  stepPong,
} from '../../../src/sim/pong';
import { perfectLeft, playing } from './helpers';

const C = DEFAULT_PONG_CONFIG;
const R = C.ballRadius;

describe('predictIntercept', () => {
  it('includes wall bounces (mirror images across the walls)', () => {
    // From (0, 0) at 45° up-left: the centre moves between y = ±(H/2 − r); unfold the bounces.
    const s = playing({ x: 0, y: 0 }, { x: -6, y: 6 });
    const hit = predictIntercept(s, 'left')!;
    const distance = 0 - faceX(s, 'left');
    expect(hit.time).toBeCloseTo(distance / 6, 12);
    const span = C.height - 2 * R; // room the centre has
    const unfolded = distance; // 45°: the y travel equals the x travel
    const m = unfolded % (2 * span);
    const yFromBottom = span / 2 + m; // start in the middle of the span
    const folded = yFromBottom % (2 * span);
    const expected = (folded <= span ? folded : 2 * span - folded) - span / 2;
    expect(hit.y).toBeCloseTo(expected, 9);
    expect(Math.abs(hit.y)).toBeLessThanOrEqual(span / 2 + 1e-9);
  });

  it('is null when the ball is going the other way or already past the face', () => {
    expect(predictIntercept(playing({ x: 0, y: 0 }, { x: 5, y: 1 }), 'left')).toBeNull();
    expect(predictIntercept(playing({ x: -7.8, y: 0 }, { x: -5, y: 1 }), 'left')).toBeNull();
    expect(predictIntercept(playing({ x: 0, y: 0 }, { x: 0, y: 1 }), 'left')).toBeNull();
  });
});

describe('AI', () => {
  it('moves no faster than its share of the paddle speed', () => {
    for (const d of DIFFICULTIES) {
      let m = createAiMatch(3, [d, d]);
      let fastest = 0;
      for (let i = 0; i < 3000; i++) {
        m = stepAiMatch(m, PONG_DT).match;
        fastest = Math.max(fastest, ...m.game.paddleVelocity.map(Math.abs));
      }
      expect(fastest).toBeLessThanOrEqual(AI_PROFILES[d].speedFraction * C.paddleSpeed + 1e-9);
      expect(fastest).toBeGreaterThan(0.5 * AI_PROFILES[d].speedFraction * C.paddleSpeed);
    }
  });

  it('waits its reaction time before it reacts to a ball turning toward it', () => {
    const ai0 = createAi('right', 'medium', 1);
    // The ball was going away; now it comes.
    let ai = stepAi(ai0, playing({ x: 0, y: 0 }, { x: -5, y: 0 }), PONG_DT).ai;
    const coming = playing({ x: 0, y: 0 }, { x: 5, y: 3 });
    const before = ai.targetY;
    const steps = Math.floor(AI_PROFILES.medium.reactionTime / PONG_DT) - 1;
    for (let i = 0; i < steps; i++) ai = stepAi(ai, coming, PONG_DT).ai;
    expect(ai.targetY).toBe(before);
    for (let i = 0; i < 3; i++) ai = stepAi(ai, coming, PONG_DT).ai;
    expect(ai.targetY).not.toBe(before);
  });

  it('hard returns most serves', () => {
    let returned = 0;
    const serves = 100;
    for (let seed = 1; seed <= serves; seed++) {
      let g = createPongState({ seed, firstServer: 'left' });
      let ai = createAi('right', 'hard', seed);
      for (let i = 0; i < 600; i++) {
        const a = stepAi(ai, g, PONG_DT);
        ai = a.ai;
        const out = stepPong(g, { left: IDLE_PADDLE, right: a.input }, PONG_DT);
        g = out.state;
        if (out.events.some((e) => e.type === 'paddle' && e.side === 'right')) {
          returned++;
          break;
        }
        if (out.events.some((e) => e.type === 'score')) break;
      }
    }
    expect(returned).toBeGreaterThanOrEqual(0.9 * serves);
  });

  it('easy can be beaten by a scripted perfect player', () => {
    for (const seed of [1, 2]) {
      let g = createPongState({ seed });
      let ai = createAi('right', 'easy', seed);
      for (let i = 0; i < 120 * 900 && g.phase !== 'win'; i++) {
        const a = stepAi(ai, g, PONG_DT);
        ai = a.ai;
        g = stepPong(g, { left: perfectLeft(g), right: a.input }, PONG_DT).state;
      }
      expect(g.phase).toBe('win');
      expect(g.winner).toBe('left');
      expect(g.score[0]).toBe(11);
    }
  });

  it('hard beats easy', () => {
    let m = createAiMatch(11, ['hard', 'easy']);
    for (let i = 0; i < 120 * 900 && m.game.phase !== 'win'; i++) {
      const l = stepAi(m.left, m.game, PONG_DT);
      const r = stepAi(m.right, m.game, PONG_DT);
      m = {
        game: stepPong(m.game, { left: l.input, right: r.input }, PONG_DT).state,
        left: l.ai,
        right: r.ai,
      };
    }
    expect(m.game.winner).toBe('left');
  });

  it('AI vs AI is deterministic for a seed', () => {
    const play = (seed: number): PongState => {
      let m = createAiMatch(seed, ['medium', 'hard']);
      for (let i = 0; i < 20_000; i++) m = stepAiMatch(m, PONG_DT).match;
      return m.game;
    };
    const a = play(9);
    expect(JSON.stringify(play(9))).toBe(JSON.stringify(a));
    expect(JSON.stringify(play(10))).not.toBe(JSON.stringify(a));
    expect(a.hits).toBeGreaterThan(10); // it really played
  });

  it('rejects an unknown difficulty', () => {
    expect(() => createAi('left', 'impossible' as never, 1)).toThrow(RangeError);
  });
});
