/**
 * The computer's ladder measured against modelled players (src/sim/pong/players.ts): each model
 * plays each level for 30 points or 5 simulated minutes, whichever comes first, seeded, at the
 * page's fixed step. The table it prints is the one in docs/pong-ai.md. Issue 10, item 13: a
 * "decent" player used to win every point against Medium and lose every one against Hard.
 */
import { describe, expect, it } from 'vitest';
import {
  AI_PROFILES,
  DIFFICULTIES,
  MODEL_PLAYERS,
  type ModelPlayer,
  PONG_DT,
  playPoints,
} from '../../../src/sim/pong';

const POINTS = 30;
const MODELS: readonly ModelPlayer[] = ['beginner', 'decent', 'strong'];

describe('the AI ladder', () => {
  it('gets harder at every step for every modelled player, with no cliff; every level is a game for someone', () => {
    const rate: Record<string, number[]> = {};
    const lines: string[] = [];
    for (const m of MODELS) {
      const cells: string[] = [];
      rate[m] = DIFFICULTIES.map((d, i) => {
        const r = playPoints(MODEL_PLAYERS[m], AI_PROFILES[d], POINTS, 500 + i, PONG_DT, 300);
        cells.push(`${r.won}–${r.lost}`);
        // A level where no point is scored in 5 minutes would say nothing (the strong model and
        // Hard come closest: their rallies last minutes).
        expect(r.won + r.lost, `${m} vs ${d}`).toBeGreaterThan(0);
        // Laplace's rule of succession, so 2–0 (the strong model's few points against Hard)
        // counts as 75 %, not a certain 100 %.
        return (r.won + 1) / (r.won + r.lost + 2);
      });
      lines.push(`${m.padEnd(9)} ${cells.join(' | ')}`);
    }
    console.log(`points won–lost against ${DIFFICULTIES.join(', ')}\n${lines.join('\n')}`);
    for (const m of MODELS) {
      const r = rate[m]!;
      for (let i = 1; i < r.length; i++) {
        // Harder at each step (a little noise allowed: few points at the top), and never from
        // "wins nearly every point" to "loses nearly every point" in one step (the old cliff).
        expect(r[i]!, `${m}: ${DIFFICULTIES[i]} vs ${DIFFICULTIES[i - 1]}`).toBeLessThanOrEqual(
          r[i - 1]! + 0.1,
        );
        expect(r[i - 1]! - r[i]!, `${m}: step to ${DIFFICULTIES[i]}`).toBeLessThan(0.75);
      }
    }
    // Every level is a close game (20–80 % of points) for some modelled player, or sits between
    // two of them (one wins most of its points, another loses most).
    DIFFICULTIES.forEach((d, i) => {
      const at = MODELS.map((m) => rate[m]![i]!);
      const close = at.some((x) => x >= 0.2 && x <= 0.8);
      const between = at.some((x) => x > 0.5) && at.some((x) => x < 0.5);
      expect(close || between, `${d}: ${at.join(', ')}`).toBe(true);
    });
    // The ends: a beginner wins most points at Beginner; Hard beats a decent player.
    expect(rate.beginner![0]!).toBeGreaterThan(0.5);
    expect(rate.decent![DIFFICULTIES.indexOf('hard')]!).toBeLessThan(0.3);
  }, 120_000);
});
