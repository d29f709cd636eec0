import { describe, expect, it } from 'vitest';
import { encodeWav16, WAV_HEADER_BYTES } from '../../src/audio/wav';

function ascii(bytes: Uint8Array, offset: number, length: number): string {
  return String.fromCharCode(...bytes.subarray(offset, offset + length));
}

describe('encodeWav16', () => {
  it('writes a canonical 16-bit mono PCM RIFF header with correct sizes', () => {
    const samples = [0, 0.5, -0.5, 1, -1];
    const bytes = encodeWav16(samples, 22050);
    const view = new DataView(bytes.buffer);
    expect(bytes.length).toBe(WAV_HEADER_BYTES + samples.length * 2);
    expect(ascii(bytes, 0, 4)).toBe('RIFF');
    expect(view.getUint32(4, true)).toBe(bytes.length - 8); // = 36 + data bytes
    expect(ascii(bytes, 8, 4)).toBe('WAVE');
    expect(ascii(bytes, 12, 4)).toBe('fmt ');
    expect(view.getUint32(16, true)).toBe(16);
    expect(view.getUint16(20, true)).toBe(1); // PCM
    expect(view.getUint16(22, true)).toBe(1); // mono
    expect(view.getUint32(24, true)).toBe(22050);
    expect(view.getUint32(28, true)).toBe(22050 * 2); // byte rate
    expect(view.getUint16(32, true)).toBe(2); // block align
    expect(view.getUint16(34, true)).toBe(16); // bits
    expect(ascii(bytes, 36, 4)).toBe('data');
    expect(view.getUint32(40, true)).toBe(samples.length * 2);
  });

  it('stores samples little-endian, scaled symmetrically to ±32767', () => {
    const bytes = encodeWav16([0, 0.5, -0.5, 1, -1], 8000);
    const view = new DataView(bytes.buffer);
    const read = (i: number): number => view.getInt16(WAV_HEADER_BYTES + 2 * i, true);
    expect([0, 1, 2, 3, 4].map(read)).toEqual([0, 16384, -16384, 32767, -32767]);
  });

  it('clamps out-of-range samples and writes NaN as silence', () => {
    const bytes = encodeWav16([2, -9, Number.NaN, Number.POSITIVE_INFINITY], 8000);
    const view = new DataView(bytes.buffer);
    const read = (i: number): number => view.getInt16(WAV_HEADER_BYTES + 2 * i, true);
    expect([0, 1, 2, 3].map(read)).toEqual([32767, -32767, 0, 32767]);
  });

  it('writes a valid empty file for no samples', () => {
    const bytes = encodeWav16([], 22050);
    expect(bytes.length).toBe(WAV_HEADER_BYTES);
    expect(new DataView(bytes.buffer).getUint32(40, true)).toBe(0);
  });

  it('rejects a bad sample rate with a RangeError naming it', () => {
    for (const rate of [0, -1, 22050.5, Number.NaN]) {
      expect(() => encodeWav16([0], rate)).toThrow(/sampleRate/);
    }
  });
});
