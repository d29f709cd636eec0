/**
 * Pong's sound: the bank (src/audio, its SoundBank API unchanged), the header's mute, music and
 * volume controls, the status line and the one-time "sound is off" notice. A sound that fails
 * never stops the game; the page says so.
 */
import {
  PONG_SOUNDS,
  type SoundBank,
  createSoundBank,
  playCues,
  pongEventSound,
} from '../../audio';
import type { PongEvent, PongState } from '../../sim/pong';
import { byId } from '../dom';
import { showNotice } from '../notice';

export type SoundChoice = Readonly<{ muted: boolean; volume: number; music: boolean }>;

export type SoundControls = Readonly<{
  bank: SoundBank;
  toggleMute(): boolean;
  /** Plays the sounds for one step's events (never in the attract game). */
  play(events: readonly PongEvent[], game: PongState): void;
}>;

export function createSoundControls(
  initial: SoundChoice,
  onChange: (choice: Partial<SoundChoice>) => void,
  doc: Document = document,
): SoundControls {
  const statusEl = byId('sound-status', doc);
  const btnMute = byId<HTMLButtonElement>('btn-mute', doc);
  const btnMusic = byId<HTMLButtonElement>('btn-music', doc);
  const volumeEl = byId<HTMLInputElement>('volume', doc);
  const bank = createSoundBank(initial, { sounds: PONG_SOUNDS }); // only Pong's effects load

  let offShown = false;
  const showStatus = (): void => {
    const status = bank.status;
    statusEl.dataset.status = status;
    statusEl.textContent =
      status === 'off'
        ? 'Sound is off'
        : status === 'locked'
          ? 'Sound starts after a click or key'
          : status === 'loading'
            ? 'Loading sound…'
            : '';
    statusEl.title = bank.reason ?? '';
    if (status === 'off' && !offShown) {
      offShown = true;
      const reason = bank.reason ?? 'sound off';
      showNotice(
        `${reason.charAt(0).toUpperCase()}${reason.slice(1)}. The game goes on without sound.`,
        { kind: 'warning' },
        doc,
      );
    }
  };
  const syncButtons = (): void => {
    btnMute.setAttribute('aria-pressed', String(bank.muted));
    if (btnMute.firstChild) btnMute.firstChild.textContent = bank.muted ? 'Unmute ' : 'Mute ';
    btnMusic.setAttribute('aria-pressed', String(bank.musicOn));
    volumeEl.value = String(bank.volume);
  };
  bank.onStatus(showStatus);
  showStatus();
  syncButtons();

  const toggleMute = (): boolean => {
    bank.setMuted(!bank.muted);
    onChange({ muted: bank.muted });
    syncButtons();
    return bank.muted;
  };
  btnMute.addEventListener('click', () => void toggleMute());
  btnMusic.addEventListener('click', () => {
    bank.setMusic(!bank.musicOn);
    onChange({ music: bank.musicOn });
    syncButtons();
  });
  volumeEl.addEventListener('input', () => {
    bank.setVolume(Number(volumeEl.value));
    onChange({ volume: bank.volume });
  });

  return {
    bank,
    toggleMute,
    play(events, game) {
      const field = { width: game.config.width, maxSpeed: game.config.maxSpeed };
      playCues(
        bank,
        events.map((e) => pongEventSound(e, field)),
      );
    },
  };
}
