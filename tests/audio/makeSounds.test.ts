import { readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  AUDIO_DIR,
  makeAllSounds,
  MUSIC_SAMPLES,
  noteToMidi,
  SAMPLE_RATE,
} from '../../scripts/make-sounds';
import { MUSIC_NAME, SOUND_NAMES } from '../../src/audio/soundBank';

const files = makeAllSounds();

function samplesOf(bytes: Uint8Array): Int16Array {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = new Int16Array((bytes.length - 44) / 2);
  for (let i = 0; i < out.length; i++) out[i] = view.getInt16(44 + 2 * i, true);
  return out;
}

describe('make-sounds', () => {
  it('makes one file per sound name plus the music loop', () => {
    expect([...files.keys()]).toEqual([...SOUND_NAMES.map((n) => `${n}.wav`), `${MUSIC_NAME}.wav`]);
  });

  it('is deterministic: the same bytes on a second run', () => {
    const again = makeAllSounds();
    for (const [name, bytes] of files) {
      expect(Buffer.from(again.get(name) ?? []).equals(Buffer.from(bytes)), name).toBe(true);
    }
  });

  it('leaves Math.random as it was', () => {
    const before = Math.random;
    makeAllSounds();
    expect(Math.random).toBe(before);
  });

  it('matches the committed files in public/audio (run `npx tsx scripts/make-sounds.ts` after a change)', () => {
    for (const [name, bytes] of files) {
      const committed = readFileSync(join(AUDIO_DIR, name));
      expect(committed.equals(Buffer.from(bytes)), name).toBe(true);
    }
  });

  it('writes 16-bit mono 22050 Hz WAVs with sound in them', () => {
    for (const [name, bytes] of files) {
      const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
      expect(view.getUint16(22, true), name).toBe(1);
      expect(view.getUint32(24, true), name).toBe(SAMPLE_RATE);
      expect(view.getUint16(34, true), name).toBe(16);
      const samples = samplesOf(bytes);
      const peak = samples.reduce((m, s) => Math.max(m, Math.abs(s)), 0);
      expect(peak, name).toBeGreaterThan(0.3 * 32767); // audible
      expect(peak, name).toBeLessThan(32767); // not clipped
      // Effects start and end at silence (no click); they are short.
      if (name !== `${MUSIC_NAME}.wav`) {
        expect(samples[0], name).toBe(0);
        expect(samples.at(-1), name).toBe(0);
        expect(samples.length / SAMPLE_RATE, name).toBeLessThan(1.5);
      }
    }
  });

  it('makes a music loop of 8–16 s that joins seamlessly', () => {
    const music = samplesOf(files.get(`${MUSIC_NAME}.wav`) ?? new Uint8Array(44));
    expect(music.length).toBe(MUSIC_SAMPLES);
    const seconds = music.length / SAMPLE_RATE;
    expect(seconds).toBeGreaterThanOrEqual(8);
    expect(seconds).toBeLessThanOrEqual(16);
    // The jump from the last sample back to the first is no bigger than a typical step.
    let steps = 0;
    for (let i = 1; i < music.length; i++) steps += Math.abs((music[i] ?? 0) - (music[i - 1] ?? 0));
    const meanStep = steps / (music.length - 1);
    expect(Math.abs((music[0] ?? 0) - (music.at(-1) ?? 0))).toBeLessThanOrEqual(meanStep * 2);
  });

  it('keeps the music under 800 KB and the audio folder under 2 MB', () => {
    expect(files.get(`${MUSIC_NAME}.wav`)?.length ?? Infinity).toBeLessThan(800 * 1024);
    let total = 0;
    for (const name of files.keys()) total += statSync(join(AUDIO_DIR, name)).size;
    expect(total).toBeLessThan(2 * 1024 * 1024);
  });

  it('parses note names (C4 = 60, A4 = 69) and rejects bad ones', () => {
    expect(noteToMidi('C4')).toBe(60);
    expect(noteToMidi('A4')).toBe(69);
    expect(noteToMidi('F#3')).toBe(54);
    expect(noteToMidi('Bb5')).toBe(82);
    expect(() => noteToMidi('H2')).toThrow(RangeError);
  });
});
