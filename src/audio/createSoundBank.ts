import type { HowlerBankOptions } from './howlerTypes';
import { firstGestureOrAutoplay, LazySoundBank, type LazyBankDeps } from './lazySoundBank';
import { SilentSoundBank } from './silentSoundBank';
import {
  clampFinite,
  DEFAULT_SOUND_SETTINGS,
  type SoundBank,
  type SoundSettings,
} from './soundBank';

/** Why this environment cannot play sound at all, or undefined if it might. */
export function audioUnavailableReason(scope: typeof globalThis = globalThis): string | undefined {
  if (typeof scope.window === 'undefined' || typeof scope.document === 'undefined') {
    return 'sound off: no browser audio here';
  }
  const hasWebAudio =
    typeof scope.AudioContext !== 'undefined' ||
    typeof (scope as { webkitAudioContext?: unknown }).webkitAudioContext !== 'undefined';
  const hasHtml5Audio = typeof scope.Audio !== 'undefined';
  if (!hasWebAudio && !hasHtml5Audio)
    return 'sound off: this browser has no Web Audio or HTML5 audio';
  return undefined;
}

/** Settings from storage or a URL may be anything; keep only sane values. */
function sanitize(settings: Partial<SoundSettings> | undefined): SoundSettings {
  return {
    muted: typeof settings?.muted === 'boolean' ? settings.muted : DEFAULT_SOUND_SETTINGS.muted,
    music: typeof settings?.music === 'boolean' ? settings.music : DEFAULT_SOUND_SETTINGS.music,
    volume:
      typeof settings?.volume === 'number' && Number.isFinite(settings.volume)
        ? clampFinite(settings.volume, 0, 1, DEFAULT_SOUND_SETTINGS.volume)
        : DEFAULT_SOUND_SETTINGS.volume,
  };
}

/** The page's way to the howler bank: fetched on the first gesture, or at once if audio may play. */
function pageDeps(options: HowlerBankOptions): LazyBankDeps {
  return {
    load: () =>
      import('./howlerBank').then(
        ({ createHowlerBank }) =>
          (settings: SoundSettings) =>
            createHowlerBank(settings, options),
      ),
    whenWanted: (start) => firstGestureOrAutoplay(start),
  };
}

/**
 * The page's sound: a howler bank (src/audio/howlerBank.ts, fetched once sound can play) when the
 * browser can play audio, otherwise a silent bank that is 'off' and says why. Never throws.
 */
export function createSoundBank(
  settings?: Partial<SoundSettings>,
  options: HowlerBankOptions = {},
  deps: LazyBankDeps = pageDeps(options),
): SoundBank {
  const clean = sanitize(settings);
  const unavailable = audioUnavailableReason();
  if (unavailable !== undefined) return new SilentSoundBank(clean, 'off', unavailable);
  return new LazySoundBank(clean, deps);
}
