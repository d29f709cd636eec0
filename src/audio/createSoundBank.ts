import { Howl, Howler } from 'howler';
import {
  HowlerSoundBank,
  type AudioContextLike,
  type HowlerBankOptions,
  type HowlerDeps,
} from './howlerSoundBank';
import { SilentSoundBank } from './silentSoundBank';
import {
  clampFinite,
  DEFAULT_SOUND_SETTINGS,
  type SoundBank,
  type SoundSettings,
} from './soundBank';

/** The real howler and page, for `HowlerSoundBank`. */
export function realHowlerDeps(): HowlerDeps {
  return {
    createHowl: (spec) => new Howl(spec),
    // Howler creates its AudioContext with the first Howl, but the bank may create none before
    // a sound is needed (nothing is downloaded early), so ask for it now: Howler.volume() sets
    // the context up. Null means HTML5 Audio.
    audioContext: (): AudioContextLike | null => {
      if (!Howler.ctx) Howler.volume();
      return Howler.usingWebAudio && Howler.ctx ? Howler.ctx : null;
    },
    onUserGesture: (listener) => {
      const events = ['pointerdown', 'keydown', 'touchend'] as const;
      const once = (): void => {
        remove();
        // Howler resumes a suspended context on a gesture only once a Howl exists; the bank may
        // have none yet, so resume it here, inside the gesture the browser requires.
        const ctx = Howler.ctx as (AudioContext & { state: string }) | null | undefined;
        if (ctx && ctx.state !== 'running') ctx.resume().catch(() => undefined);
        listener();
      };
      const remove = (): void => {
        for (const type of events) document.removeEventListener(type, once, true);
      };
      for (const type of events) document.addEventListener(type, once, true);
      return remove;
    },
  };
}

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
  if (Howler.noAudio) return 'sound off: this browser has no audio support';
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

/**
 * The page's sound: a howler bank when the browser can play audio, otherwise a silent bank that
 * is 'off' and says why. Never throws.
 */
export function createSoundBank(
  settings?: Partial<SoundSettings>,
  options: HowlerBankOptions = {},
): SoundBank {
  const clean = sanitize(settings);
  const unavailable = audioUnavailableReason();
  if (unavailable !== undefined) return new SilentSoundBank(clean, 'off', unavailable);
  try {
    return new HowlerSoundBank(clean, realHowlerDeps(), options);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    return new SilentSoundBank(clean, 'off', `sound off: could not start audio (${detail})`);
  }
}
