/**
 * The canvas scenes in words (the live text alternative a screen reader hears): each sentence
 * says what the picture shows, with the numbers the page shows, and changes when the scene does.
 */
import { describe, expect, it } from 'vitest';
import { createPongState } from '../../src/sim/pong';
import { createWorksheet } from '../../src/sim/worksheet';
import { rackBreak } from '../../src/sim/pool';
import { describePong } from '../../src/app/pong/describe';
import { describeTable, describeWorksheet } from '../../src/app/pool/describe';
import { worksheetSnapshot } from '../../src/app/snapshots/worksheet';
import { poolSnapshot } from '../../src/app/snapshots/pool';

const names = (s: 'left' | 'right') => (s === 'left' ? 'Left' : 'Right');

describe('describePong', () => {
  it('says the menu, then the score, the ball and the paddles in play', () => {
    const g = createPongState();
    expect(describePong(g, 'menu', 'demo', false, names)).toMatch(/^Menu/);
    const playing = {
      ...g,
      phase: 'play' as const,
      score: [3, 2] as const,
      ball: { ...g.ball, position: { x: 1.25, y: -2 }, velocity: { x: -6, y: 4 } },
    };
    const text = describePong(playing, 'game', '1p', true, names);
    expect(text).toContain('Left 3, Right 2.');
    expect(text).toContain('Ball at (1.3, -2.0) moving left and up at 7.2 units per second.');
    expect(text).toMatch(/Paddles at height -?[\d.]+ \(left\) and -?[\d.]+ \(right\)\./);
    expect(text).toMatch(/Paused\.$/);
  });
});

describe('describeWorksheet and describeTable', () => {
  it('the worksheet: the ball, its motion, the wall and whether they touch', () => {
    const s = worksheetSnapshot(createWorksheet(), false);
    const text = describeWorksheet(s);
    expect(text).toMatch(/^Ball at \(-?[\d.]+, -?[\d.]+\), radius [\d.]+, /);
    expect(text).toMatch(/Wall from a \(bottom\) \(.+\) to b \(top\) \(.+\)\./);
    expect(text).toMatch(/no collision|collision detected/);
    const onWall = worksheetSnapshot(
      { ...createWorksheet(), ball: { ...createWorksheet().ball, position: s.wall.a } },
      true,
    );
    expect(describeWorksheet(onWall)).toContain('collision detected');
    expect(describeWorksheet(onWall)).toMatch(/Paused\.$/);
  });

  it('the table: balls on it, moving, potted, and the cue ball', () => {
    const text = describeTable(poolSnapshot(rackBreak(), false));
    expect(text).toMatch(/^16 balls on the table, 0 moving; 0 potted\. Cue ball at \(.+\) m\.$/);
  });
});
