/**
 * The screens over the field (menu, win, pause bar) and the header's pressed states. `screenModel`
 * is the pure part: what each screen shows for a session and a loop; `createScreens` writes it to
 * the page, touching the DOM only where the text changed.
 */
import type { PauseReason } from '../loop';
import type { Mode, Screen } from './session';
import type { PongState, Side } from '../../sim/pong';
import { byId } from '../dom';

export type ScreenModel = Readonly<{
  menu: boolean;
  win: Readonly<{ title: string; score: string }> | null;
  /** The pause bar's sentence, or null when the bar is hidden. */
  paused: string | null;
  loopPaused: boolean;
  debug: boolean;
}>;

export type ScreenInputs = Readonly<{
  screen: Screen;
  mode: Mode;
  game: PongState;
  playerName(side: Side): string;
  paused: boolean;
  pauseReason: PauseReason | null;
  /** Why the page paused, when it was not the player (e.g. the debugger opened). */
  pauseNote: string | null;
  debug: boolean;
  touch: boolean;
}>;

export function screenModel(s: ScreenInputs): ScreenModel {
  const inGame = s.screen === 'game';
  const won = inGame && s.game.phase === 'win' && s.game.winner !== null;
  let win: ScreenModel['win'] = null;
  if (won && s.game.winner) {
    const title =
      s.mode === '1p'
        ? s.game.winner === 'left'
          ? 'You win!'
          : 'The computer wins'
        : `${s.playerName(s.game.winner)} player wins!`;
    win = { title, score: `${s.game.score[0]} – ${s.game.score[1]}` };
  }
  let paused: string | null = null;
  if (s.paused && inGame && !won) {
    const reason =
      s.pauseReason === 'hidden' || s.pauseReason === 'blur'
        ? 'Paused while the page was in the background. '
        : s.pauseReason === 'step'
          ? 'Stepping one fixed step (1/120 s) at a time. '
          : s.pauseNote
            ? `${s.pauseNote} `
            : '';
    paused = s.touch ? `${reason}Resume plays on.` : `${reason}P or Esc plays on; . steps.`;
  }
  return { menu: !inGame, win, paused, loopPaused: s.paused, debug: s.debug };
}

export type Screens = Readonly<{
  sync(model: ScreenModel): void;
  /**
   * Room to keep under the field for the pause bar (CSS px): its height and its 8 px offset as
   * last shown (it wraps to more lines in a narrow stage), or 112 before it was first shown.
   */
  barRoom(): number;
}>;

function setText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** The page's screens (ids from pong.html); throws naming a missing element. */
export function createScreens(doc: Document = document): Screens {
  const menu = byId('menu', doc);
  const win = byId('win', doc);
  const winTitle = byId('win-title', doc);
  const winScore = byId('win-score', doc);
  const paused = byId('paused', doc);
  const pausedWhy = byId('paused-why', doc);
  const btnPause = byId<HTMLButtonElement>('btn-pause', doc);
  const btnDebug = byId<HTMLButtonElement>('btn-debug', doc);
  const side = byId('side', doc);
  const layout = byId('layout', doc);
  let room = 112;
  return {
    barRoom: () => room,
    sync(m) {
      menu.hidden = !m.menu;
      win.hidden = m.win === null;
      if (m.win) {
        setText(winTitle, m.win.title);
        setText(winScore, m.win.score);
      }
      paused.hidden = m.paused === null;
      if (m.paused !== null) {
        setText(pausedWhy, m.paused);
        if (paused.offsetHeight > 0) room = paused.offsetHeight + 8;
      }
      const label = m.loopPaused ? 'Resume ' : 'Pause ';
      if (btnPause.firstChild && btnPause.firstChild.textContent !== label) {
        btnPause.firstChild.textContent = label;
      }
      btnPause.setAttribute('aria-pressed', String(m.loopPaused));
      btnDebug.setAttribute('aria-pressed', String(m.debug));
      side.hidden = !m.debug;
      layout.classList.toggle('debug-open', m.debug);
    },
  };
}
