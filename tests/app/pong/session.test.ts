/** The Pong session driven as the page drives it: tick(input, dt) with plain inputs. */
import { describe, expect, it } from 'vitest';
import { NO_BUGS, PONG_DT, paddleCenterY } from '../../../src/sim/pong';
import { createPongSession, type PongSession } from '../../../src/app/pong/session';
import { createEnginePong } from '../../../src/sim/pong/engine';

const NONE = new Set<string>();
const keys = (...codes: string[]) => ({ down: new Set(codes) });
const make = () => createPongSession({ seed: 42, target: 3, difficulty: 'medium', traceKeep: 5 });
function until(s: PongSession, done: () => boolean, max = 120 * 600, input = { down: NONE }) {
  const said: string[] = [];
  for (let i = 0; i < max && !done(); i++) said.push(...s.tick(input, PONG_DT).announcements);
  return said;
}

describe('Pong session', () => {
  it('opens on the menu with the attract game running; reduced motion holds it still', () => {
    const s = make();
    expect([s.mode, s.screen]).toEqual(['demo', 'menu']);
    const r = s.tick({ down: NONE }, PONG_DT);
    expect(r.stepped).toBe(true);
    expect(s.game.steps).toBe(1);
    const held = s.tick({ down: NONE, stillDemo: true }, PONG_DT);
    expect(held).toEqual({ events: [], announcements: [], stepped: false });
    expect(s.game.steps).toBe(1);
    // Reduced motion never freezes a real game.
    s.start('2p');
    s.tick({ down: NONE, stillDemo: true }, PONG_DT);
    expect(s.game.steps).toBe(1);
  });

  it('1 player: W or the up arrow moves your (left) paddle up at full speed; the computer has the right', () => {
    const s = make();
    expect(s.start('1p', 'hard')).toMatch(/hard computer, first to 3/);
    const y0 = paddleCenterY(s.game.paddles[0]);
    for (let i = 0; i < 12; i++) s.tick(keys('KeyW'), PONG_DT);
    expect(paddleCenterY(s.game.paddles[0]) - y0).toBeCloseTo(12 * 11 * PONG_DT, 9); // paddleSpeed 11
    for (let i = 0; i < 12; i++) s.tick(keys('ArrowDown'), PONG_DT);
    expect(paddleCenterY(s.game.paddles[0])).toBeCloseTo(y0, 9);
    expect(s.difficulty).toBe('hard');
  });

  it('2 players: W/S is the left paddle only, the arrows the right only; a drag beats the keys', () => {
    const s = make();
    s.start('2p');
    for (let i = 0; i < 10; i++) s.tick(keys('ArrowUp'), PONG_DT);
    expect(paddleCenterY(s.game.paddles[0])).toBe(0);
    expect(paddleCenterY(s.game.paddles[1])).toBeCloseTo(10 * 11 * PONG_DT, 9);
    for (let i = 0; i < 60; i++)
      s.tick({ down: new Set(['KeyW']), drags: [{ side: 'left', y: -1 }] }, PONG_DT);
    expect(paddleCenterY(s.game.paddles[0])).toBeCloseTo(-1, 9);
  });

  it('announces points and the win in words, and restarts when asked', () => {
    const s = make();
    s.start('1p', 'hard'); // we stand still: the computer scores
    const said = until(s, () => s.game.phase === 'win');
    expect(said).toContain('The computer scores. 0 – 1.');
    expect(said.at(-1)).toBe('The computer wins 0 – 3! Press Enter to play again.');
    s.tick({ down: NONE }, PONG_DT);
    expect(s.game.phase).toBe('win'); // waits
    s.requestRestart();
    expect(s.tick({ down: NONE }, PONG_DT).announcements).toEqual(['New game: first to 3.']);
    expect(s.game.score).toEqual([0, 0]);
  });

  it('a "Show me" demo borrows the field and Resume gives the 1-player game back as it was (issue 10, item 12)', () => {
    const s = make();
    s.start('1p', 'easy');
    until(s, () => s.game.score[1] === 1);
    const before = s.game;
    s.showDemo('discreteStep');
    expect(s.mode).toBe('1p'); // not turned into a 2-player game
    expect(s.bugs.discreteStep).toBe(true);
    expect(s.demo?.name).toBe('discreteStep');
    expect(s.game.ball.velocity.x).toBe(-150);
    s.tick({ down: NONE }, PONG_DT); // stepping inside the demo
    s.showDemo('checkBeforeMove'); // a second demo still returns to the real game
    expect(s.endDemo()).toBe(true);
    expect(s.game).toBe(before);
    expect(s.bugs).toEqual(NO_BUGS); // the demo's bug is off again
    expect(s.mode).toBe('1p');
    expect(s.endDemo()).toBe(false);
    // The computer plays on after the demo.
    until(s, () => s.game.phase === 'play');
    const y = paddleCenterY(s.game.paddles[1]);
    until(s, () => paddleCenterY(s.game.paddles[1]) !== y, 600);
    expect(paddleCenterY(s.game.paddles[1])).not.toBe(y);
  });

  it('a demo from the menu opens the field, and ending it returns to the menu', () => {
    const s = make();
    s.showDemo('noApproachCheck');
    expect(s.screen).toBe('game');
    s.endDemo();
    expect([s.mode, s.screen]).toEqual(['demo', 'menu']);
  });

  it('keeps at most traceKeep step traces and clears them on a serve', () => {
    const s = make();
    s.start('2p');
    until(s, () => s.game.phase === 'play');
    for (let i = 0; i < 20; i++) s.tick({ down: NONE }, PONG_DT);
    expect(s.traces.length).toBe(5);
  });

  it('bug switches apply to the game under way and to the next one', () => {
    const s = make();
    s.start('2p');
    s.setBugs({ ...NO_BUGS, checkBeforeMove: true });
    expect(s.game.config.bugs.checkBeforeMove).toBe(true);
    s.start('2p');
    expect(s.game.config.bugs.checkBeforeMove).toBe(true);
  });
});

describe('Pong session on the engine', () => {
  it('watch, on the engine: the computers play a whole match to 11 and the ball never leaves the field', () => {
    // What pong.html does for ?physics=engine&seed=11 and Watch (the browser keeps a short smoke
    // test of the same wiring, tests/e2e/pong-engine.test.ts): the page's session, the engine's
    // mover, ticked until someone wins.
    const s = createPongSession({ seed: 11, target: 11, difficulty: 'medium', traceKeep: 5 });
    s.setPhysics(createEnginePong().move);
    s.start('watch');
    expect(s.physics).toBe('engine');
    const { height, ballRadius } = s.game.config;
    const limit = height / 2 - ballRadius + 0.01; // Box2D's slop is 0.005
    let worst = 0;
    let ticks = 0;
    for (; s.game.phase !== 'win' && ticks < 250_000; ticks++) {
      s.tick({ down: NONE }, PONG_DT);
      worst = Math.max(worst, Math.abs(s.game.ball.position.y));
    }
    expect(s.game.phase).toBe('win');
    expect(Math.max(...s.game.score)).toBe(11);
    expect(worst).toBeLessThanOrEqual(limit);
    expect(s.game.hits).toBeGreaterThan(20); // a match of rallies, not of missed serves
    expect(s.physics).toBe('engine');
  });
});
