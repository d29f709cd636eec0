/**
 * Determinism in node: the same seed and inputs give the same final-state hash (the Chromium side
 * is tests/e2e/determinism.test.ts, which compares against these same functions run in node).
 */
import { describe, expect, it } from 'vitest';
import { hashState, poolDeterminism, pongDeterminism } from '../../src/sim/determinism';

describe('determinism', () => {
  it('hashState tells states apart down to the last bit of a number', () => {
    expect(hashState({ x: 0.1 + 0.2 })).not.toBe(hashState({ x: 0.3 }));
    expect(hashState({ x: 1, y: [2, 3] })).toBe(hashState({ x: 1, y: [2, 3] }));
  });

  it('Pong AI vs AI: same seed, same hash; another seed, another hash', () => {
    const a = pongDeterminism(7, 6000);
    expect(pongDeterminism(7, 6000)).toBe(a);
    expect(pongDeterminism(8, 6000)).not.toBe(a);
    expect(pongDeterminism(7, 5999)).not.toBe(a);
  });

  it('pool breaks: same seed, same hash; another seed, another hash', () => {
    const a = poolDeterminism(3, 2);
    expect(poolDeterminism(3, 2)).toBe(a);
    expect(poolDeterminism(4, 2)).not.toBe(a);
  });
});
