/**
 * What Pong says to a screen reader (the `aria-live="assertive"` line): the sentences are pure
 * functions of the mode and the rule events; `createAnnouncer` puts them on the page so the same
 * words are announced again when repeated.
 */
import { AI_PROFILES, type Difficulty, type PongEvent, type Side } from '../../sim/pong';

type PlayMode = 'demo' | 'watch' | '1p' | '2p';

/** The sentence for a game that starts (the controls it needs, in words). */
export function startSentence(
  mode: Exclude<PlayMode, 'demo'>,
  level: Difficulty,
  target: number,
  touch = false,
): string {
  if (mode === '1p') {
    const how = touch
      ? 'Drag on your half of the field to move.'
      : 'Move with W and S or the arrow keys.';
    return `Game on against the ${AI_PROFILES[level].label.toLowerCase()} computer, first to ${target}. ${how}`;
  }
  if (mode === 'watch') return `Computer against computer, first to ${target}.`;
  return touch
    ? `Two-player game, first to ${target}. Each player drags on their own half.`
    : `Two-player game, first to ${target}. Left: W and S. Right: arrow keys.`;
}

/** What the announcements call a side: "You" and "The computer" in 1 player, else Left/Right. */
export function playerName(mode: PlayMode, side: Side): string {
  if (mode === '1p') return side === 'left' ? 'You' : 'The computer';
  return side === 'left' ? 'Left' : 'Right';
}

/** Sentences for the score and win events of one step ("You score. 3 – 2."). */
export function eventSentences(
  events: readonly PongEvent[],
  mode: PlayMode,
  playerName: (side: Side) => string,
): string[] {
  if (mode === 'demo') return [];
  const out: string[] = [];
  const you = (side: Side): boolean => mode === '1p' && side === 'left';
  const won = events.some((e) => e.type === 'win');
  for (const e of events) {
    if (e.type === 'score' && !won) {
      out.push(
        `${playerName(e.side)} ${you(e.side) ? 'score' : 'scores'}. ${e.score[0]} – ${e.score[1]}.`,
      );
    } else if (e.type === 'win') {
      out.push(
        `${playerName(e.side)} ${you(e.side) ? 'win' : 'wins'} ${e.score[0]} – ${e.score[1]}! Press Enter to play again.`,
      );
    }
  }
  return out;
}

export type Announcer = Readonly<{ say(text: string): void }>;

/** Announces through `el`; the text is cleared and set on the next frame so repeats are read. */
export function createAnnouncer(
  el: HTMLElement,
  nextFrame: (f: () => void) => void = (f) => requestAnimationFrame(f),
): Announcer {
  return {
    say(text) {
      el.textContent = '';
      nextFrame(() => {
        el.textContent = text;
      });
    },
  };
}
