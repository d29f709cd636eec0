/**
 * Generates every sound Ricochet plays and writes them to public/audio/ as mono 22050 Hz MP3s
 * (LAME via @breezystack/lamejs, constant bit rate):  npm run sounds
 *
 * MP3, not WAV: the uncompressed music loop alone was 605 KB, more than a page's whole budget on
 * a class network (docs/testing.md, "Page weight"). Every browser Ricochet targets decodes MP3,
 * so no WAV fallback is shipped (tests/e2e/audio.test.ts decodes each file in Chromium).
 *
 * Every sound is made here from fixed numbers — the seven impact effects with jsfxr (a port of
 * DrPetter's sfxr, public domain), the win jingle and the music loop with the small synthesiser
 * below — so they are all original, free to use, and the same bytes every run (jsfxr's noise
 * uses Math.random, which is swapped for a seeded generator while it renders).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { MUSIC_NAME, SOUND_NAMES, type SoundName } from '../src/audio/soundBank';
import { Mp3Encoder } from '@breezystack/lamejs';
import { mulberry32 } from '../src/sim/random';

export const SAMPLE_RATE = 22050;

// ---------------------------------------------------------------------------------------------
// Deterministic randomness

// mulberry32: the scenes' seeded generator (src/sim/random.ts), shared so there is one copy.
export { mulberry32 };

/** Runs `render` with Math.random replaced by a seeded generator, then restores it. */
function withSeededRandom<T>(seed: number, render: () => T): T {
  const original = Math.random;
  Math.random = mulberry32(seed);
  try {
    return render();
  } finally {
    Math.random = original;
  }
}

// ---------------------------------------------------------------------------------------------
// jsfxr effects

/** sfxr parameters (see jsfxr's Params); unset ones keep jsfxr's defaults. */
type SfxrParams = Partial<{
  wave_type: 0 | 1 | 2 | 3; // square, sawtooth, sine, noise
  p_env_attack: number;
  p_env_sustain: number;
  p_env_punch: number;
  p_env_decay: number;
  p_base_freq: number;
  p_freq_limit: number;
  p_freq_ramp: number;
  p_freq_dramp: number;
  p_vib_strength: number;
  p_vib_speed: number;
  p_arp_mod: number;
  p_arp_speed: number;
  p_duty: number;
  p_duty_ramp: number;
  p_repeat_speed: number;
  p_pha_offset: number;
  p_pha_ramp: number;
  p_lpf_freq: number;
  p_lpf_ramp: number;
  p_lpf_resonance: number;
  p_hpf_freq: number;
  p_hpf_ramp: number;
}>;

type Jsfxr = {
  Params: new () => Record<string, unknown>;
  SoundEffect: new (params: Record<string, unknown>) => {
    getRawBuffer(): { normalized: number[]; clipped: number };
  };
};

const SQUARE = 0;
const SINE = 2;
const NOISE = 3;

/** Effect recipes: sfxr parameters, the peak level after normalising, and the noise seed. */
type EffectRecipe = Readonly<{ params: SfxrParams; peak: number; seed: number }>;

// Base frequency in Hz ≈ 3528 · (p_base_freq² + 0.001); envelope stages last p² · 100000
// samples at 44.1 kHz (so 0.1 ≈ 23 ms, 0.3 ≈ 0.2 s).
export const EFFECTS: Readonly<Record<Exclude<SoundName, 'win'>, EffectRecipe>> = {
  // Pong: a bright square blip (~620 Hz) that slides down a little.
  paddle: {
    params: {
      wave_type: SQUARE,
      p_base_freq: 0.42,
      p_freq_ramp: -0.15,
      p_env_sustain: 0.08,
      p_env_punch: 0.5,
      p_env_decay: 0.22,
      p_duty: 0.2,
      p_lpf_freq: 0.75,
    },
    peak: 0.7,
    seed: 1,
  },
  // Pong: a lower, shorter, thinner tock (~410 Hz, 25% duty) for the top and bottom walls.
  wall: {
    params: {
      wave_type: SQUARE,
      p_base_freq: 0.34,
      p_freq_ramp: -0.1,
      p_env_sustain: 0.05,
      p_env_punch: 0.3,
      p_env_decay: 0.16,
      p_duty: 0.5,
      p_lpf_freq: 0.7,
    },
    peak: 0.6,
    seed: 2,
  },
  // Pong: a point — a two-note coin chime jumping up a fifth.
  score: {
    params: {
      wave_type: SQUARE,
      p_base_freq: 0.5,
      p_env_sustain: 0.18,
      p_env_punch: 0.4,
      p_env_decay: 0.35,
      p_arp_mod: 0.61,
      p_arp_speed: 0.55,
      p_duty: 0.3,
      p_lpf_freq: 0.8,
    },
    peak: 0.7,
    seed: 3,
  },
  // Pool: the cue tip on the cue ball — a short, filtered noise tick.
  cue: {
    params: {
      wave_type: NOISE,
      p_base_freq: 0.62,
      p_env_sustain: 0.02,
      p_env_punch: 0.4,
      p_env_decay: 0.12,
      p_lpf_freq: 0.55,
      p_hpf_freq: 0.05,
    },
    peak: 0.7,
    seed: 4,
  },
  // Pool: ball on ball — a crisp, high click (~2.3 kHz sine, fast decay).
  ball: {
    params: {
      wave_type: SINE,
      p_base_freq: 0.8,
      p_freq_ramp: -0.2,
      p_env_sustain: 0.01,
      p_env_punch: 0.6,
      p_env_decay: 0.12,
    },
    peak: 0.75,
    seed: 5,
  },
  // Pool: ball on cushion — a dull low thud (~145 Hz sine, sliding down).
  cushion: {
    params: {
      wave_type: SINE,
      p_base_freq: 0.2,
      p_freq_ramp: -0.25,
      p_env_sustain: 0.03,
      p_env_punch: 0.3,
      p_env_decay: 0.2,
    },
    peak: 0.8,
    seed: 6,
  },
  // Pool: a ball dropping into a pocket — a low, dark rumble.
  pocket: {
    params: {
      wave_type: NOISE,
      p_base_freq: 0.2,
      p_freq_ramp: -0.1,
      p_env_sustain: 0.1,
      p_env_punch: 0.2,
      p_env_decay: 0.38,
      p_lpf_freq: 0.3,
    },
    peak: 0.75,
    seed: 7,
  },
};

function loadJsfxr(): Jsfxr {
  // jsfxr ships no types; its CommonJS build exports { Params, SoundEffect, ... }.
  const require = createRequire(import.meta.url);
  return require('jsfxr') as Jsfxr;
}

/** Renders one jsfxr effect at SAMPLE_RATE, normalised to its peak, with clean ends. */
export function renderEffect(recipe: EffectRecipe): Float32Array {
  const { Params, SoundEffect } = loadJsfxr();
  const params = Object.assign(new Params(), recipe.params, {
    sample_rate: SAMPLE_RATE,
    sample_size: 16,
    sound_vol: 0.5,
  });
  const raw = withSeededRandom(recipe.seed, () => new SoundEffect(params).getRawBuffer());
  return finishClip(Float32Array.from(raw.normalized), recipe.peak);
}

// ---------------------------------------------------------------------------------------------
// Post-processing

/** Trims trailing near-silence, removes DC, fades both ends (no clicks), scales to `peak`. */
function finishClip(samples: Float32Array, peak: number): Float32Array {
  let end = samples.length;
  while (end > 0 && Math.abs(samples[end - 1] ?? 0) < 1e-4) end--;
  const clip = samples.slice(0, Math.max(end, 1));
  removeDc(clip);
  const fadeIn = Math.min(clip.length, Math.round(SAMPLE_RATE * 0.001));
  const fadeOut = Math.min(clip.length, Math.round(SAMPLE_RATE * 0.005));
  for (let i = 0; i < fadeIn; i++) clip[i] = (clip[i] ?? 0) * (i / fadeIn);
  for (let i = 0; i < fadeOut; i++) {
    const j = clip.length - 1 - i;
    clip[j] = (clip[j] ?? 0) * (i / fadeOut);
  }
  normalize(clip, peak);
  return clip;
}

/** Subtracts the mean (pulse waves with uneven duty carry a DC offset that would click). */
function removeDc(samples: Float32Array): void {
  let sum = 0;
  for (const s of samples) sum += s;
  const mean = sum / Math.max(1, samples.length);
  for (let i = 0; i < samples.length; i++) samples[i] = (samples[i] ?? 0) - mean;
}

/** Scales `samples` in place so the largest magnitude is `peak` (silence stays silent). */
function normalize(samples: Float32Array, peak: number): void {
  let max = 0;
  for (const s of samples) max = Math.max(max, Math.abs(s));
  if (max === 0) return;
  const gain = peak / max;
  for (let i = 0; i < samples.length; i++) samples[i] = (samples[i] ?? 0) * gain;
}

/**
 * One-pole low-pass y += a·(x − y), a = 1 − e^(−2π·fc/fs), run over the buffer twice as a ring
 * so the filter state at the end flows into the start (keeps a loop seamless).
 */
function lowPassRing(samples: Float32Array, cutoffHz: number): void {
  const a = 1 - Math.exp((-2 * Math.PI * cutoffHz) / SAMPLE_RATE);
  const input = samples.slice();
  let y = 0;
  for (let pass = 0; pass < 2; pass++) {
    for (let i = 0; i < input.length; i++) {
      y += a * ((input[i] ?? 0) - y);
      if (pass === 1) samples[i] = y;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// A small synthesiser for the music loop and the win jingle

type Wave = 'square' | 'pulse25' | 'triangle';

/** Frequency of a MIDI note (A4 = 69 = 440 Hz, equal temperament). */
function midiToHz(note: number): number {
  return 440 * 2 ** ((note - 69) / 12);
}

const NOTE_INDEX: Readonly<Record<string, number>> = {
  C: 0,
  D: 2,
  E: 4,
  F: 5,
  G: 7,
  A: 9,
  B: 11,
};

/** MIDI number of a note name like 'C4', 'F#3' or 'Bb5' (C4 = 60). */
export function noteToMidi(name: string): number {
  const match = /^([A-G])([#b]?)(-?\d)$/.exec(name);
  const letter = match?.[1];
  const octave = match?.[3];
  if (!match || letter === undefined || octave === undefined) {
    throw new RangeError(`bad note name '${name}'`);
  }
  const accidental = match[2] === '#' ? 1 : match[2] === 'b' ? -1 : 0;
  return 12 * (Number(octave) + 1) + (NOTE_INDEX[letter] ?? 0) + accidental;
}

/** One cycle of `wave` at phase p ∈ [0, 1). */
function oscillator(wave: Wave, p: number): number {
  switch (wave) {
    case 'square':
      return p < 0.5 ? 1 : -1;
    case 'pulse25':
      return p < 0.25 ? 1 : -1;
    case 'triangle':
      return p < 0.5 ? 4 * p - 1 : 3 - 4 * p;
  }
}

type Tone = Readonly<{
  wave: Wave;
  hz: number;
  start: number; // sample index (may wrap)
  length: number; // samples the note is held, before release
  gain: number;
  decay?: number; // seconds for the level to fall to 1/e while held; default: no decay
  release?: number; // seconds; default 0.02
  vibrato?: number; // depth in semitones (5.5 Hz), default 0
}>;

/** Adds a tone into `out`; with `ring`, samples past the end wrap to the start. */
function addTone(out: Float32Array, tone: Tone, ring: boolean): void {
  const attack = Math.round(SAMPLE_RATE * 0.003);
  const release = Math.round(SAMPLE_RATE * (tone.release ?? 0.02));
  const total = tone.length + release;
  const decayRate = tone.decay ? 1 / (tone.decay * SAMPLE_RATE) : 0;
  let phase = 0;
  let levelAtRelease = 1;
  for (let i = 0; i < total; i++) {
    let env: number;
    if (i < tone.length) {
      env = Math.min(1, i / attack) * Math.exp(-decayRate * i);
      levelAtRelease = env;
    } else {
      env = levelAtRelease * (1 - (i - tone.length) / release);
    }
    const vib = tone.vibrato
      ? 2 ** ((tone.vibrato * Math.sin((2 * Math.PI * 5.5 * i) / SAMPLE_RATE)) / 12)
      : 1;
    phase = (phase + (tone.hz * vib) / SAMPLE_RATE) % 1;
    const index = tone.start + i;
    if (index >= out.length && !ring) break;
    const at = index % out.length;
    out[at] = (out[at] ?? 0) + oscillator(tone.wave, phase) * env * tone.gain;
  }
}

/** A kick: a sine sweeping 150 → 45 Hz with a fast decay. */
function addKick(out: Float32Array, start: number, gain: number): void {
  const length = Math.round(SAMPLE_RATE * 0.16);
  let phase = 0;
  for (let i = 0; i < length; i++) {
    const t = i / SAMPLE_RATE;
    const hz = 45 + 105 * Math.exp(-t * 30);
    phase += hz / SAMPLE_RATE;
    const env = Math.exp(-t * 22) * Math.min(1, i / 20);
    const at = (start + i) % out.length;
    out[at] = (out[at] ?? 0) + Math.sin(2 * Math.PI * phase) * env * gain;
  }
}

/** Noise hits: a snare (noise + 180 Hz body) or a hat (bright, very short noise). */
function addNoiseHit(
  out: Float32Array,
  start: number,
  gain: number,
  kind: 'snare' | 'hat',
  random: () => number,
): void {
  const seconds = kind === 'snare' ? 0.12 : 0.03;
  const length = Math.round(SAMPLE_RATE * seconds);
  let previous = 0;
  for (let i = 0; i < length; i++) {
    const t = i / SAMPLE_RATE;
    const white = random() * 2 - 1;
    // A hat is white noise minus its previous sample: a first difference, i.e. a high-pass.
    const noise = kind === 'hat' ? (white - previous) * 0.5 : white;
    previous = white;
    const body = kind === 'snare' ? 0.5 * Math.sin(2 * Math.PI * 180 * t) * Math.exp(-t * 40) : 0;
    const env = Math.exp(-t * (kind === 'snare' ? 28 : 120));
    const at = (start + i) % out.length;
    out[at] = (out[at] ?? 0) + (noise * env + body) * gain;
  }
}

/** 140 BPM: 9450 samples a beat at 22050 Hz, so the loop is a whole number of samples. */
const BPM = 140;
const BEAT = (SAMPLE_RATE * 60) / BPM;
const BARS = 8;
export const MUSIC_SAMPLES = Math.round(BARS * 4 * BEAT);

/** I–vi–IV–V in C, twice: each bar's chord as root (for the bass) and three tones (for the arp). */
const CHORDS: readonly Readonly<{ root: string; tones: readonly string[] }>[] = [
  { root: 'C2', tones: ['C4', 'E4', 'G4'] },
  { root: 'A1', tones: ['A3', 'C4', 'E4'] },
  { root: 'F1', tones: ['F3', 'A3', 'C4'] },
  { root: 'G1', tones: ['G3', 'B3', 'D4'] },
  { root: 'C2', tones: ['C4', 'E4', 'G4'] },
  { root: 'A1', tones: ['A3', 'C4', 'E4'] },
  { root: 'F1', tones: ['F3', 'A3', 'C4'] },
  { root: 'G1', tones: ['G3', 'B3', 'D4'] },
];

/** The tune: [note or '-' for a rest, length in eighths]; eight eighths per bar. */
// prettier-ignore
const MELODY: readonly (readonly [string, number])[] = [
  ['E5', 2], ['G5', 2], ['C6', 2], ['G5', 1], ['E5', 1], // C
  ['A5', 3], ['G5', 1], ['E5', 2], ['C5', 2], // Am
  ['F5', 2], ['A5', 2], ['C6', 2], ['A5', 1], ['F5', 1], // F
  ['G5', 3], ['F5', 1], ['D5', 2], ['B4', 2], // G
  ['E5', 1], ['F5', 1], ['G5', 2], ['E5', 1], ['G5', 1], ['C6', 2], // C
  ['C6', 2], ['B5', 1], ['A5', 1], ['E5', 2], ['A5', 2], // Am
  ['A5', 2], ['G5', 1], ['F5', 1], ['C5', 2], ['F5', 2], // F
  ['D5', 2], ['G5', 2], ['B4', 2], ['D5', 1], ['-', 1], // G, back to the top
];

/** Renders the seamless music loop: bass, arpeggio, lead and drums over CHORDS. */
export function renderMusic(): Float32Array {
  const out = new Float32Array(MUSIC_SAMPLES);
  const eighth = BEAT / 2;
  const sixteenth = BEAT / 4;
  const at = (beats: number): number => Math.round(beats * BEAT);

  CHORDS.forEach((chord, bar) => {
    const barStart = bar * 4;
    const root = noteToMidi(chord.root);
    // Bass: eighths on root, root, fifth, root, octave, root, fifth, root.
    const bassSteps = [0, 0, 7, 0, 12, 0, 7, 0];
    bassSteps.forEach((step, i) => {
      addTone(
        out,
        {
          wave: 'triangle',
          hz: midiToHz(root + 12 + step),
          start: at(barStart + i / 2),
          length: Math.round(eighth * 0.8),
          gain: 0.32,
          decay: 0.25,
        },
        true,
      );
    });
    // Arpeggio: sixteenths up the chord and its octave, quiet and short.
    const tones = chord.tones.map(noteToMidi);
    const arp = [...tones, (tones[0] ?? 60) + 12];
    for (let i = 0; i < 16; i++) {
      addTone(
        out,
        {
          wave: 'pulse25',
          hz: midiToHz(arp[i % arp.length] ?? 60),
          start: Math.round(barStart * BEAT + i * sixteenth),
          length: Math.round(sixteenth * 0.5),
          gain: 0.07,
          decay: 0.05,
          release: 0.015,
        },
        true,
      );
    }
    // Drums: kick on 1 and 3, snare on 2 and 4, hats on the off-beats.
    const random = mulberry32(100 + bar);
    for (let beat = 0; beat < 4; beat++) {
      if (beat % 2 === 0) addKick(out, at(barStart + beat), 0.45);
      else addNoiseHit(out, at(barStart + beat), 0.16, 'snare', random);
      addNoiseHit(out, at(barStart + beat + 0.5), 0.07, 'hat', random);
    }
  });

  // Lead: a square with a little vibrato, notes held for 85% of their length.
  let position = 0;
  for (const [note, eighths] of MELODY) {
    if (note !== '-') {
      addTone(
        out,
        {
          wave: 'square',
          hz: midiToHz(noteToMidi(note)),
          start: Math.round(position * eighth),
          length: Math.round(eighths * eighth * 0.85),
          gain: 0.11,
          decay: 0.6,
          release: 0.04,
          vibrato: 0.08,
        },
        true,
      );
    }
    position += eighths;
  }
  if (position !== BARS * 8) throw new Error(`melody is ${position} eighths, expected ${BARS * 8}`);

  lowPassRing(out, 5000);
  removeDc(out);
  normalize(out, 0.8);
  return out;
}

/** The win jingle: C–E–G–C rising quickly, then a held C major chord with vibrato. */
export function renderWin(): Float32Array {
  const step = Math.round(SAMPLE_RATE * 0.09);
  const hold = Math.round(SAMPLE_RATE * 0.6);
  const out = new Float32Array(4 * step + hold + Math.round(SAMPLE_RATE * 0.15));
  ['C5', 'E5', 'G5'].forEach((note, i) => {
    addTone(
      out,
      {
        wave: 'square',
        hz: midiToHz(noteToMidi(note)),
        start: i * step,
        length: step - 200,
        gain: 0.3,
      },
      false,
    );
  });
  const chordStart = 3 * step;
  for (const note of ['C6', 'G5', 'E5']) {
    addTone(
      out,
      {
        wave: note === 'C6' ? 'square' : 'pulse25',
        hz: midiToHz(noteToMidi(note)),
        start: chordStart,
        length: hold,
        gain: note === 'C6' ? 0.3 : 0.15,
        decay: 0.7,
        release: 0.12,
        vibrato: 0.15,
      },
      false,
    );
  }
  addTone(
    out,
    {
      wave: 'triangle',
      hz: midiToHz(noteToMidi('C3')),
      start: chordStart,
      length: hold,
      gain: 0.4,
      release: 0.12,
    },
    false,
  );
  lowPassRing(out, 6000);
  return finishClip(out, 0.8);
}

// ---------------------------------------------------------------------------------------------
// Output

/** Bit rates (kbit/s, MPEG-2 layer III at 22050 Hz): effects are short, the music is long. */
export const EFFECT_KBPS = 64;
export const MUSIC_KBPS = 64;
/** Samples per MPEG-2 layer III frame at 22050 Hz. */
export const MP3_FRAME_SAMPLES = 576;

/** Float samples (nominally −1..1) to 16-bit PCM, as encodeWav16 scales them (NaN → 0). */
export function toPcm16(samples: ArrayLike<number>): Int16Array {
  const out = new Int16Array(samples.length);
  for (let i = 0; i < samples.length; i++) {
    const raw = samples[i] ?? 0;
    const s = Number.isNaN(raw) ? 0 : Math.max(-1, Math.min(1, raw));
    out[i] = Math.sign(s) * Math.round(Math.abs(s) * 32767);
  }
  return out;
}

/** Encodes mono samples as a constant-bit-rate MP3 (deterministic: LAME uses no randomness). */
export function encodeMp3(
  samples: ArrayLike<number>,
  sampleRate: number,
  kbps: number,
): Uint8Array {
  const encoder = new Mp3Encoder(1, sampleRate, kbps);
  const pcm = toPcm16(samples);
  const parts: Uint8Array[] = [];
  const block = 1152 * 8;
  for (let i = 0; i < pcm.length; i += block) {
    parts.push(encoder.encodeBuffer(pcm.subarray(i, Math.min(pcm.length, i + block))));
  }
  parts.push(encoder.flush());
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const part of parts) {
    out.set(part, at);
    at += part.length;
  }
  return out;
}

/** One generated sound: the rendered samples and the file made from them. */
export type MadeSound = Readonly<{ file: string; samples: Float32Array; bytes: Uint8Array }>;

/** Every sound this script makes, in a fixed order: the effects, then the music loop. */
export function makeAllSounds(): MadeSound[] {
  const out: MadeSound[] = [];
  for (const name of SOUND_NAMES) {
    const samples = name === 'win' ? renderWin() : renderEffect(EFFECTS[name]);
    out.push({ file: `${name}.mp3`, samples, bytes: encodeMp3(samples, SAMPLE_RATE, EFFECT_KBPS) });
  }
  const music = renderMusic();
  out.push({
    file: `${MUSIC_NAME}.mp3`,
    samples: music,
    bytes: encodeMp3(music, SAMPLE_RATE, MUSIC_KBPS),
  });
  return out;
}

/** The folder the site serves the sounds from. */
export const AUDIO_DIR = join(dirname(fileURLToPath(import.meta.url)), '..', 'public', 'audio');

function main(): void {
  mkdirSync(AUDIO_DIR, { recursive: true });
  let total = 0;
  for (const { file, samples, bytes } of makeAllSounds()) {
    writeFileSync(join(AUDIO_DIR, file), bytes);
    total += bytes.length;
    const seconds = samples.length / SAMPLE_RATE;
    console.log(
      `${file.padEnd(12)} ${(bytes.length / 1024).toFixed(1).padStart(7)} KB  ${seconds.toFixed(2)} s`,
    );
  }
  console.log(`total        ${(total / 1024).toFixed(1).padStart(7)} KB  in ${AUDIO_DIR}`);
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main();
}
