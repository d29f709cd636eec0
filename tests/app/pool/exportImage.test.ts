/**
 * The saved PNG writes the address that reopens its scene whole, wrapped to the image's width:
 * drawn on one line it was cut at the image's edge ("…ball=3.62131"), so the image could not
 * reopen the scene.
 */
import { describe, expect, it } from 'vitest';
import { wrapText } from '../../../src/app/pool/exportImage';

/** 10 px per character, like a monospace font. */
const mono = { measureText: (t: string) => ({ width: 10 * [...t].length }) };

describe('wrapText', () => {
  const url =
    'http://127.0.0.1:5173/pool.html?scene=worksheet&ball=3.621318,-1.25&v=6,0.5&r=0.5&wall=3,-3,5,3&method=discrete&dt=0.01&paused=1&guide=q5-4';

  it('keeps every character, in order, in lines no wider than the width', () => {
    for (const width of [80, 200, 333, 1000]) {
      const lines = wrapText(mono, url, width);
      expect(lines.join('')).toBe(url);
      for (const l of lines) expect(mono.measureText(l).width).toBeLessThanOrEqual(width);
    }
  });

  it("breaks an address after its '&' where it can, not inside a number", () => {
    const lines = wrapText(mono, url, 300);
    expect(lines.length).toBeGreaterThan(1);
    for (const l of lines.slice(0, -1)) expect(l.endsWith('&') || l.length === 30).toBe(true);
    expect(lines.some((l) => l.includes('ball=3.621318,'))).toBe(true);
  });

  it('gives one line for a short text and none for an empty one', () => {
    expect(wrapText(mono, 'pool.html', 500)).toEqual(['pool.html']);
    expect(wrapText(mono, '', 500)).toEqual([]);
  });
});
