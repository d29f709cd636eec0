/**
 * The real sound bank on howler.js, in a module of its own so a page fetches howler only when
 * sound can play (src/audio/lazySoundBank.ts). Never throws: a browser howler finds without audio,
 * or a bank that cannot start, gives a silent bank that is 'off' and says why.
 */
import { Howl, Howler } from 'howler';
import { HowlerSoundBank } from './howlerSoundBank';
import type { AudioContextLike, HowlerBankOptions, HowlerDeps } from './howlerTypes';
import { SilentSoundBank } from './silentSoundBank';
import type { SoundBank, SoundSettings } from './soundBank';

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

/** A howler bank with `settings` (already sanitised), or a silent one that says why not. */
export function createHowlerBank(
  settings: SoundSettings,
  options: HowlerBankOptions = {},
): SoundBank {
  if (Howler.noAudio)
    return new SilentSoundBank(settings, 'off', 'sound off: this browser has no audio support');
  try {
    return new HowlerSoundBank(settings, realHowlerDeps(), options);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    return new SilentSoundBank(settings, 'off', `sound off: could not start audio (${detail})`);
  }
}
