import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  AUDIO_DIR,
  EFFECT_KBPS,
  encodeMp3,
  makeAllSounds,
  MUSIC_KBPS,
  MUSIC_SAMPLES,
  noteToMidi,
  SAMPLE_RATE,
  toPcm16,
} from '../../scripts/make-sounds';
import {
  MP3_LEAD_IN_SAMPLES,
  MUSIC_LOOP_SAMPLES,
  MUSIC_NAME,
  SOUND_NAMES,
  SOUND_SAMPLE_RATE,
} from '../../src/audio/soundBank';

const sounds = makeAllSounds();

/**
 * The MP3's frames, read from their 4-byte headers (ISO/IEC 13818-3, MPEG-2 layer III):
 * 11 sync bits, version (10 = MPEG-2), layer (01 = III), bit-rate index, sample-rate index
 * (00 = 22050 Hz for MPEG-2), padding bit, and mode (11 = mono). A frame is
 * 72 000 · kbps / rate (+1 if padded) bytes and holds 576 samples. Throws on anything else, so a
 * truncated or garbled file fails here.
 */
function mp3Frames(bytes: Uint8Array): { frames: number; kbps: Set<number> } {
  const MPEG2_L3_KBPS = [0, 8, 16, 24, 32, 40, 48, 56, 64, 80, 96, 112, 128, 144, 160];
  let at = 0;
  let frames = 0;
  const kbps = new Set<number>();
  while (at < bytes.length) {
    const [b0, b1, b2, b3] = [bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]];
    if (b0 !== 0xff || b1 === undefined || b2 === undefined || b3 === undefined)
      throw new Error(`no frame sync at byte ${at}`);
    if ((b1 & 0xfe) !== 0xf2) throw new Error(`not MPEG-2 layer III at byte ${at}`);
    const rate = MPEG2_L3_KBPS[b2 >> 4];
    if (!rate) throw new Error(`bad bit rate at byte ${at}`);
    if (((b2 >> 2) & 3) !== 0) throw new Error(`not 22050 Hz at byte ${at}`);
    if (b3 >> 6 !== 3) throw new Error(`not mono at byte ${at}`);
    kbps.add(rate);
    at += Math.floor((72_000 * rate) / 22_050) + ((b2 >> 1) & 1);
    frames++;
  }
  if (at !== bytes.length) throw new Error('the last frame is cut off');
  return { frames, kbps };
}

describe('make-sounds', () => {
  it('makes one MP3 per sound name plus the music loop', () => {
    expect(sounds.map((s) => s.file)).toEqual([
      ...SOUND_NAMES.map((n) => `${n}.mp3`),
      `${MUSIC_NAME}.mp3`,
    ]);
  });

  it('is deterministic: the same bytes on a second run', () => {
    const again = makeAllSounds();
    for (const [i, sound] of sounds.entries()) {
      expect(Buffer.from(again[i]?.bytes ?? []).equals(Buffer.from(sound.bytes)), sound.file).toBe(
        true,
      );
    }
  }, 30_000);

  it('matches the committed files in public/audio, and ships nothing else (`npm run sounds`)', () => {
    for (const { file, bytes } of sounds) {
      expect(readFileSync(join(AUDIO_DIR, file)).equals(Buffer.from(bytes)), file).toBe(true);
    }
    expect(readdirSync(AUDIO_DIR).sort()).toEqual(sounds.map((s) => s.file).sort());
  });

  it('writes constant-bit-rate mono 22050 Hz MP3s whose frames hold every sample', () => {
    expect(SAMPLE_RATE).toBe(SOUND_SAMPLE_RATE);
    for (const { file, samples, bytes } of sounds) {
      const { frames, kbps } = mp3Frames(bytes);
      expect([...kbps], file).toEqual([file === 'music.mp3' ? MUSIC_KBPS : EFFECT_KBPS]);
      // The decoder's lead-in plus the samples fit in the frames, with under two frames to spare.
      const room = frames * 576 - MP3_LEAD_IN_SAMPLES;
      expect(room, file).toBeGreaterThanOrEqual(samples.length);
      expect(room - samples.length, file).toBeLessThan(2 * 576);
    }
  });

  it('renders effects that are audible, unclipped, short and start and end at silence', () => {
    for (const { file, samples } of sounds) {
      const pcm = toPcm16(samples);
      const peak = pcm.reduce((m, s) => Math.max(m, Math.abs(s)), 0);
      expect(peak, file).toBeGreaterThan(0.3 * 32767); // audible
      expect(peak, file).toBeLessThan(32767); // not clipped
      if (file !== `${MUSIC_NAME}.mp3`) {
        expect(pcm[0], file).toBe(0);
        expect(pcm.at(-1), file).toBe(0);
        expect(samples.length / SAMPLE_RATE, file).toBeLessThan(1.5);
      }
    }
  });

  it('makes a music loop of 8–16 s that joins seamlessly, as long as the player loops', () => {
    const music = toPcm16(sounds.at(-1)?.samples ?? new Float32Array(0));
    expect(music.length).toBe(MUSIC_SAMPLES);
    expect(MUSIC_LOOP_SAMPLES).toBe(MUSIC_SAMPLES);
    const seconds = music.length / SAMPLE_RATE;
    expect(seconds).toBeGreaterThanOrEqual(8);
    expect(seconds).toBeLessThanOrEqual(16);
    // The jump from the last sample back to the first is no bigger than a typical step.
    let steps = 0;
    for (let i = 1; i < music.length; i++) steps += Math.abs((music[i] ?? 0) - (music[i - 1] ?? 0));
    const meanStep = steps / (music.length - 1);
    expect(Math.abs((music[0] ?? 0) - (music.at(-1) ?? 0))).toBeLessThanOrEqual(meanStep * 2);
  });

  it('keeps the music under 150 KB and every effect of a page under 40 KB together', () => {
    const size = (file: string): number => sounds.find((s) => s.file === file)?.bytes.length ?? 0;
    expect(size('music.mp3')).toBeLessThan(150 * 1024);
    expect(
      ['paddle', 'wall', 'score', 'win'].reduce((n, s) => n + size(`${s}.mp3`), 0),
    ).toBeLessThan(40 * 1024);
    expect(
      ['cue', 'ball', 'cushion', 'pocket'].reduce((n, s) => n + size(`${s}.mp3`), 0),
    ).toBeLessThan(40 * 1024);
  });

  it('encodes silence and NaN without error, to valid frames', () => {
    const bytes = encodeMp3(new Float32Array([0, Number.NaN, 1, -1, 2, -2]), SAMPLE_RATE, 64);
    expect(mp3Frames(bytes).frames).toBeGreaterThan(0);
    expect([...toPcm16([Number.NaN, 2, -2, 0.5])]).toEqual([0, 32767, -32767, 16384]);
  });

  it('parses note names (C4 = 60, A4 = 69) and rejects bad ones', () => {
    expect(noteToMidi('C4')).toBe(60);
    expect(noteToMidi('A4')).toBe(69);
    expect(noteToMidi('F#3')).toBe(54);
    expect(noteToMidi('Bb5')).toBe(82);
    expect(() => noteToMidi('H2')).toThrow(RangeError);
  });
});
