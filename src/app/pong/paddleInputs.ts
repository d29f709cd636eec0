/**
 * Who moves each Pong paddle on a step, and how: a computer player (src/sim/pong's AI) or a
 * person (keys, or a pointer dragging the paddle). Pure: the session's players and one plain
 * input in, the paddles' inputs and the players' next states out.
 */
import {
  type AiState,
  type Difficulty,
  type PaddleInput,
  type PongState,
  type Side,
  createAi,
  stepAi,
} from '../../sim/pong';

/** demo: the menu's attract mode; watch: computer vs computer on screen (for a class). */
export type Mode = 'demo' | 'watch' | '1p' | '2p';

/** A pointer dragging a paddle toward world height `y`. */
export type PaddleDrag = Readonly<{ side: Side; y: number }>;

/** The computer players (null: a person plays that side). */
export type Ai = Readonly<{ left: AiState | null; right: AiState | null }>;

/** Keyboard codes held now (KeyboardEvent.code) and pointer drags in progress. */
export type HumanInput = Readonly<{ down: ReadonlySet<string>; drags?: Iterable<PaddleDrag> }>;

function keyAxis(down: ReadonlySet<string>, up: string, dn: string): number {
  return (down.has(up) ? 1 : 0) - (down.has(dn) ? 1 : 0);
}

/** The computer players a mode starts with: both in the attract game and watch, right in 1p. */
export function aiFor(mode: Mode, level: Difficulty, seed: number): Ai {
  if (mode === 'demo' || mode === 'watch')
    return {
      left: createAi('left', 'medium', seed + 1),
      right: createAi('right', 'hard', seed + 2),
    };
  if (mode === '1p') return { left: null, right: createAi('right', level, seed + 1) };
  return { left: null, right: null };
}

/**
 * A person's paddle: a drag wins; else W/S (left) and ↑/↓ (right), either pair in 1 player.
 */
export function humanInput(side: Side, input: HumanInput, mode: Mode): PaddleInput {
  for (const d of input.drags ?? []) if (d.side === side) return { axis: 0, target: d.y };
  const down = input.down;
  const axis =
    mode === '1p'
      ? Math.max(
          -1,
          Math.min(1, keyAxis(down, 'KeyW', 'KeyS') + keyAxis(down, 'ArrowUp', 'ArrowDown')),
        )
      : side === 'left'
        ? keyAxis(down, 'KeyW', 'KeyS')
        : keyAxis(down, 'ArrowUp', 'ArrowDown');
  return { axis, target: null };
}

/**
 * Both paddles' inputs for one step. During a "Show me" demo the computer's paddle holds still
 * (the moment is staged) and a person's still moves.
 */
export function paddleInputs(
  ai: Ai,
  game: PongState,
  input: HumanInput,
  mode: Mode,
  demo: boolean,
  dt: number,
): Readonly<{ left: PaddleInput; right: PaddleInput; ai: Ai }> {
  const side = (s: Side): { input: PaddleInput; ai: AiState | null } => {
    const player = ai[s];
    if (player && !demo) {
      const a = stepAi(player, game, dt);
      return { input: a.input, ai: a.ai };
    }
    return { input: player ? { axis: 0, target: null } : humanInput(s, input, mode), ai: player };
  };
  const left = side('left');
  const right = side('right');
  const next =
    left.ai === ai.left && right.ai === ai.right ? ai : { left: left.ai, right: right.ai };
  return { left: left.input, right: right.input, ai: next };
}
