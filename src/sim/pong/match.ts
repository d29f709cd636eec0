/**
 * A match between two computer players (the menu's attract mode, the determinism tests and the
 * soak): both AIs read the same state, then the rules step once.
 */
import { type AiState, type Difficulty, createAi, stepAi } from './ai';
import { type PongStepOptions, stepPong } from './rules';
import { type CreatePongOptions, type PongEvent, type PongState, createPongState } from './state';

export type AiMatch = Readonly<{ game: PongState; left: AiState; right: AiState }>;

/** A new AI-vs-AI match; the seed drives the serves and both players' errors. */
export function createAiMatch(
  seed: number,
  difficulty: readonly [Difficulty, Difficulty] = ['hard', 'hard'],
  options: Omit<CreatePongOptions, 'seed'> = {},
): AiMatch {
  return {
    game: createPongState({ ...options, seed }),
    left: createAi('left', difficulty[0], seed * 31 + 7),
    right: createAi('right', difficulty[1], seed * 17 + 3),
  };
}

/** One fixed step of an AI-vs-AI match; a won match restarts at once. */
export function stepAiMatch(
  match: AiMatch,
  dt: number,
  options: PongStepOptions = {},
): Readonly<{ match: AiMatch; events: readonly PongEvent[] }> {
  const l = stepAi(match.left, match.game, dt);
  const r = stepAi(match.right, match.game, dt);
  const out = stepPong(
    match.game,
    { left: l.input, right: r.input, restart: match.game.phase === 'win' },
    dt,
    options,
  );
  return { match: { game: out.state, left: l.ai, right: r.ai }, events: out.events };
}
