/**
 * Modelled human players, to measure the computer's ladder against (tests/sim/pong/ladder.test.ts,
 * docs/pong-ai.md). Each is an AiProfile with human numbers: a simple visual reaction takes about
 * 0.2–0.3 s (0.35 s for a new player still finding the keys), people re-aim a few times a second,
 * misjudge a far-off bounce by a unit or two, and hold a key only part of the time (speedFraction).
 * They are models, not people: the figures say how the levels rank, not what a class will score.
 */
import { type AiProfile, type AiState, createAi, stepAiWith } from './ai';
import { stepPong } from './rules';
import { type PongState, createPongState } from './state';

export type ModelPlayer = 'beginner' | 'decent' | 'strong';

export const MODEL_PLAYERS: Readonly<Record<ModelPlayer, AiProfile>> = {
  beginner: {
    label: 'a beginner',
    reactionTime: 0.35,
    rethinkInterval: 0.35,
    errorSpread: 2.4,
    speedFraction: 0.45,
    aimOffset: 0,
    returnToCentre: false,
  },
  decent: {
    label: 'a decent player',
    reactionTime: 0.25,
    rethinkInterval: 0.22,
    errorSpread: 1.5,
    speedFraction: 0.6,
    aimOffset: 0.3,
    aimAway: true,
    returnToCentre: true,
  },
  strong: {
    label: 'a strong player',
    reactionTime: 0.18,
    rethinkInterval: 0.12,
    errorSpread: 0.9,
    speedFraction: 0.75,
    aimOffset: 0.45,
    aimAway: true,
    returnToCentre: true,
  },
};

export type PointsResult = Readonly<{ won: number; lost: number; seconds: number }>;

/**
 * `left` (on the left) plays `right` for up to `points` points or `maxSeconds` of play, whichever
 * comes first, at the fixed step `dt`, with serves seeded by `seed`. Returns the points each won.
 */
export function playPoints(
  left: AiProfile,
  right: AiProfile,
  points: number,
  seed: number,
  dt: number,
  maxSeconds = 600,
): PointsResult {
  let g: PongState = createPongState({ seed, config: { targetScore: 1_000_000 } });
  let a: AiState = createAi('left', 'medium', seed * 13 + 1);
  let b: AiState = createAi('right', 'medium', seed * 7 + 5);
  const maxSteps = Math.ceil(maxSeconds / dt);
  for (let i = 0; i < maxSteps && g.score[0] + g.score[1] < points; i++) {
    const l = stepAiWith(left, a, g, dt);
    const r = stepAiWith(right, b, g, dt);
    a = l.ai;
    b = r.ai;
    g = stepPong(g, { left: l.input, right: r.input }, dt).state;
  }
  return { won: g.score[0], lost: g.score[1], seconds: g.time };
}
