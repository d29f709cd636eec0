/**
 * Pong soak: computer against computer for 1,000,000 fixed steps (about 2.3 hours of play at
 * 1/120 s), across four pairings of difficulty. Every step checks the invariants; the figures are
 * printed at the end. Run with `npm run test:soak`.
 */
import { describe, expect, it } from 'vitest';
import { distanceToAabb } from '../../src/physics';
import {
  type AiMatch,
  type Difficulty,
  PONG_DT,
  createAiMatch,
  paddleTravel,
  paddleCenterY,
  stepAiMatch,
} from '../../src/sim/pong';

const STEPS = 1_000_000;
const PAIRS: readonly (readonly [Difficulty, Difficulty])[] = [
  ['hard', 'hard'],
  ['hard', 'medium'],
  ['medium', 'easy'],
  ['easy', 'hard'],
];
const EPS = 1e-9;

describe('pong soak', () => {
  it(`AI vs AI for ${STEPS.toLocaleString('en')} steps: no escapes, no NaN, invariants held`, () => {
    let points = 0;
    let paddleHits = 0;
    let wallHits = 0;
    let wins = 0;
    let maxSpeed = 0;
    let longestRally = 0;
    let escapes = 0;
    const failures: string[] = [];
    const fail = (step: number, what: string): void => {
      if (failures.length < 10) failures.push(`step ${step}: ${what}`);
    };
    const perPair = STEPS / PAIRS.length;
    for (let p = 0; p < PAIRS.length; p++) {
      let m: AiMatch = createAiMatch(1000 + p, PAIRS[p]!);
      const c = m.game.config;
      const r = c.ballRadius;
      const halfH = c.height / 2;
      const goal = c.width / 2 + r;
      const travel = paddleTravel(c);
      for (let i = 0; i < perPair; i++) {
        const step = p * perPair + i;
        const before = m.game;
        const out = stepAiMatch(m, PONG_DT);
        m = out.match;
        const g = m.game;
        const { position: pos, velocity: vel } = g.ball;
        let scored = 0;
        for (const e of out.events) {
          if (e.type === 'score') scored++;
          else if (e.type === 'paddle') paddleHits++;
          else if (e.type === 'wall') wallHits++;
          else if (e.type === 'win') wins++;
        }
        points += scored;
        if (![pos.x, pos.y, vel.x, vel.y].every(Number.isFinite)) fail(step, 'non-finite ball');
        // Inside the field: between the walls always, and between the goal lines unless scored.
        if (Math.abs(pos.y) > halfH - r + EPS) fail(step, `ball through a wall at y = ${pos.y}`);
        if (g.phase === 'play' && Math.abs(pos.x) > goal) {
          escapes++;
          fail(step, `ball past a goal line without a score at x = ${pos.x}`);
        }
        // A point is scored only by a ball that was in play and is now wholly past a line.
        if (scored > 0) {
          if (before.phase !== 'play' || scored !== 1) fail(step, 'score outside play');
          const sum = g.score[0] + g.score[1];
          const sumBefore = before.phase === 'win' ? 0 : before.score[0] + before.score[1];
          if (sum !== sumBefore + 1 && g.phase !== 'win') fail(step, 'score did not go up by one');
        }
        const speed = Math.hypot(vel.x, vel.y);
        if (speed > c.maxSpeed + EPS) fail(step, `speed ${speed} over the cap`);
        maxSpeed = Math.max(maxSpeed, speed);
        longestRally = Math.max(longestRally, g.rally);
        for (const box of g.paddles) {
          if (Math.abs(paddleCenterY(box)) > travel + EPS) fail(step, 'paddle out of its travel');
          if (g.phase === 'play' && distanceToAabb(pos, box) < r - 1e-7) {
            fail(step, `ball inside a paddle (distance ${distanceToAabb(pos, box)})`);
          }
        }
      }
    }
    console.log(
      [
        `pong soak: ${STEPS.toLocaleString('en')} steps (${((STEPS * PONG_DT) / 3600).toFixed(2)} h of play)`,
        `points played ${points}, matches won ${wins}, paddle hits ${paddleHits}, wall bounces ${wallHits}`,
        `longest rally ${longestRally} hits, max ball speed ${maxSpeed.toFixed(3)}, escapes ${escapes}`,
      ].join('\n'),
    );
    expect(failures).toEqual([]);
    expect(escapes).toBe(0);
    expect(points).toBeGreaterThan(100);
    expect(paddleHits).toBeGreaterThan(1000);
  }, 600_000);
});
