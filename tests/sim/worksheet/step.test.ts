/**
 * The worksheet step names the wall each contact was resolved on (advanceBall's StepHit.wall).
 * It used to guess the wall from the hit point (the nearest one), which is ambiguous wherever
 * walls meet or overlap: here a wall folded back on itself (the same segment twice, opposite
 * ways) is hit on wall 0, and the nearest-point guess, deciding between two distances that
 * differ only in their rounding, named wall 1. Found by a search over random chains.
 */
import { describe, expect, it } from 'vitest';
import { type WorksheetState, createWorksheet, stepWorksheet } from '../../../src/sim/worksheet';
import { advanceBall, distanceToSegment } from '../../../src/physics';

describe('worksheet contacts name their wall', () => {
  const wall = { a: { x: -1, y: -3 }, b: { x: 1, y: 3 } };
  const back = { a: { x: 1, y: 3 }, b: { x: -1, y: -3 } };
  const ball = {
    position: { x: 4.423771263100207, y: 2.416632156819105 },
    velocity: { x: -7, y: -6 },
    radius: 0.5,
  };

  it('a folded wall hit on its first half: wallIndex 0, as advanceBall resolved it', () => {
    const base = createWorksheet({
      ball: ball.position,
      radius: ball.radius,
      wall,
      table: { min: { x: -8, y: -6 }, max: { x: 8, y: 6 } },
      method: 'swept',
    });
    const state: WorksheetState = { ...base, walls: [back], ball };
    const hit = advanceBall(ball, [wall, back], 1, { method: 'swept' }).hits[0]!;
    expect(hit.wall).toBe(0);
    // The nearest-point guess says the other wall: the distances differ only by rounding.
    expect(distanceToSegment(hit.point, back)).toBeLessThan(distanceToSegment(hit.point, wall));
    const r = stepWorksheet(state, 1);
    const contact = r.events.find((e) => e.type === 'contact');
    expect(contact?.type === 'contact' && contact.wallIndex).toBe(0);
  });
});
