/** Bytes in the canonical 44-byte PCM WAV header (RIFF + fmt + data chunk headers). */
export const WAV_HEADER_BYTES = 44;

/**
 * Encodes mono float samples (nominally −1..1) as a 16-bit PCM RIFF/WAVE file.
 * Samples are clamped to [−1, 1]; NaN and ±Infinity become 0 and ±1, so output is always valid.
 * Layout (little-endian): "RIFF" size "WAVE", "fmt " 16 PCM=1 channels rate byteRate align bits,
 * "data" size, then the samples. RIFF size = 36 + data bytes.
 */
export function encodeWav16(samples: ArrayLike<number>, sampleRate: number): Uint8Array {
  if (!Number.isInteger(sampleRate) || sampleRate <= 0) {
    throw new RangeError(`sampleRate must be a positive integer, got ${sampleRate}`);
  }
  const channels = 1;
  const bytesPerSample = 2;
  const dataBytes = samples.length * bytesPerSample * channels;
  const bytes = new Uint8Array(WAV_HEADER_BYTES + dataBytes);
  const view = new DataView(bytes.buffer);
  const ascii = (offset: number, text: string): void => {
    for (let i = 0; i < text.length; i++) view.setUint8(offset + i, text.charCodeAt(i));
  };
  ascii(0, 'RIFF');
  view.setUint32(4, 36 + dataBytes, true);
  ascii(8, 'WAVE');
  ascii(12, 'fmt ');
  view.setUint32(16, 16, true); // fmt chunk size for PCM
  view.setUint16(20, 1, true); // format 1 = PCM
  view.setUint16(22, channels, true);
  view.setUint32(24, sampleRate, true);
  view.setUint32(28, sampleRate * channels * bytesPerSample, true); // byte rate
  view.setUint16(32, channels * bytesPerSample, true); // block align
  view.setUint16(34, bytesPerSample * 8, true); // bits per sample
  ascii(36, 'data');
  view.setUint32(40, dataBytes, true);
  for (let i = 0; i < samples.length; i++) {
    const raw = samples[i] ?? 0;
    const s = Number.isNaN(raw) ? 0 : Math.max(-1, Math.min(1, raw));
    // Symmetric scaling: −1 → −32767, 1 → 32767 (keeps 0 at 0 and avoids overflow).
    const level = Math.sign(s) * Math.round(Math.abs(s) * 32767); // round half away from 0
    view.setInt16(WAV_HEADER_BYTES + i * bytesPerSample, level, true);
  }
  return bytes;
}
