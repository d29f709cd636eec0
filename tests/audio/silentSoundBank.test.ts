import { describe, expect, it, vi } from 'vitest';
import { SilentSoundBank } from '../../src/audio/silentSoundBank';

describe('SilentSoundBank', () => {
  it('records plays with their options, in order', () => {
    const bank = new SilentSoundBank();
    bank.play('paddle', { volume: 0.5 });
    bank.play('wall');
    expect(bank.playedNames()).toEqual(['paddle', 'wall']);
    expect(bank.plays[0]).toEqual({ name: 'paddle', options: { volume: 0.5 } });
    expect(bank.plays[1]).toEqual({ name: 'wall', options: undefined });
  });

  it('records nothing while muted, and again after unmuting', () => {
    const bank = new SilentSoundBank({ muted: true, volume: 0.5, music: false });
    expect(bank.muted).toBe(true);
    bank.play('score');
    bank.setMuted(false);
    bank.play('win');
    expect(bank.playedNames()).toEqual(['win']);
  });

  it('keeps the volume in 0..1 and ignores non-finite values', () => {
    const bank = new SilentSoundBank({ muted: false, volume: 7, music: true });
    expect(bank.volume).toBe(1);
    bank.setVolume(0.3);
    bank.setVolume(Number.NaN);
    bank.setVolume(Number.POSITIVE_INFINITY);
    expect(bank.volume).toBe(0.3);
    bank.setVolume(-1);
    expect(bank.volume).toBe(0);
  });

  it('falls back to the default volume when the saved one is NaN', () => {
    expect(new SilentSoundBank({ muted: false, volume: Number.NaN, music: true }).volume).toBe(0.8);
  });

  it('tracks music on/off', () => {
    const bank = new SilentSoundBank();
    expect(bank.musicOn).toBe(true);
    bank.setMusic(false);
    expect(bank.musicOn).toBe(false);
  });

  it("is 'off' with a reason by default and reports status changes until unsubscribed", () => {
    const bank = new SilentSoundBank(undefined, 'off', 'sound off: no browser audio here');
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: no browser audio here');
    const listener = vi.fn();
    const stop = bank.onStatus(listener);
    bank.setStatus('ready');
    expect(listener).toHaveBeenLastCalledWith('ready', undefined);
    bank.setStatus('ready'); // no change, no call
    expect(listener).toHaveBeenCalledTimes(1);
    stop();
    bank.setStatus('locked', 'waiting');
    expect(listener).toHaveBeenCalledTimes(1);
  });

  it('stops recording and turns off after dispose', () => {
    const bank = new SilentSoundBank(undefined, 'ready');
    const listener = vi.fn();
    bank.onStatus(listener);
    bank.dispose();
    expect(listener).toHaveBeenCalledWith('off', 'sound off: stopped');
    bank.play('paddle');
    expect(bank.plays).toEqual([]);
  });
});
