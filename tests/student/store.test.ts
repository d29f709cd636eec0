import { describe, expect, it } from 'vitest';
import { codeKey, loadCode, readShared, saveCode, shareHash } from '../../src/app/student/store';

function memory(): Map<string, string> & {
  getItem(k: string): string | null;
  setItem(k: string, v: string): void;
  removeItem(k: string): void;
} {
  const m = new Map<string, string>() as never as ReturnType<typeof memory>;
  m.getItem = (k) => m.get(k) ?? null;
  m.setItem = (k, v) => void m.set(k, v);
  m.removeItem = (k) => void m.delete(k);
  return m;
}

describe('saved code', () => {
  it('round-trips per exercise', () => {
    const s = memory();
    saveCode(s, 'response', 'function collisionResponse() {}');
    expect(loadCode(s, 'response').source).toBe('function collisionResponse() {}');
    expect(loadCode(s, 'wallVector').source).toBeNull();
  });
  it('keeps corrupt saved text aside and says so, instead of losing it', () => {
    const s = memory();
    s.setItem(codeKey('response'), 'function mine() { /* not JSON */ }');
    const loaded = loadCode(s, 'response');
    expect(loaded.source).toBeNull();
    expect(loaded.unreadable).toBe('function mine() { /* not JSON */ }');
    expect(loaded.notice).toMatch(/could not be read.*kept/);
    expect(s.getItem(`${codeKey('response')}:unreadable`)).toBe(
      'function mine() { /* not JSON */ }',
    );
    // A later save does not touch the copy kept aside.
    saveCode(s, 'response', 'x');
    expect(s.getItem(`${codeKey('response')}:unreadable`)).toBe(
      'function mine() { /* not JSON */ }',
    );
  });
});

describe('share links', () => {
  it('round-trip the sources through the hash', () => {
    const sources = { response: 'function collisionResponse(vi, wall) { return vi; } // ü ✓' };
    expect(readShared(shareHash(sources))).toEqual({ kind: 'ok', sources });
  });
  it('a link cut short or tampered with says so', () => {
    const hash = shareHash({ boundary: 'function handleBoundaryCollision() {}' });
    expect(readShared(hash.slice(0, hash.length - 12)).kind).toBe('bad');
    expect(readShared('#code=%%%').kind).toBe('bad');
    expect(readShared('#code=')).toMatchObject({ kind: 'bad' });
    expect(readShared('#steps=3')).toEqual({ kind: 'none' });
  });
  it('drops unknown exercises and oversized sources', () => {
    const hash = shareHash({ nope: 'x', response: 'y'.repeat(200_000) } as never);
    expect(readShared(hash).kind).toBe('bad');
  });
});

describe('a link over the size limit', () => {
  it('says the limit, not "cut short"', () => {
    const big = 'x'.repeat(1_000_000);
    const r = readShared(shareHash({ response: big }));
    expect(r).toEqual({
      kind: 'bad',
      message:
        'The code in this link is 1000 KB long; the limit is 100 KB per exercise, so it was not loaded.',
    });
  });
});
