/**
 * Engine Pong (Box2D via planck.js) against the hand-written rules: each "Show me" set-up is run
 * under both physics and its effect is measured — speed drift from the velocity threshold, the
 * ball trapped flat on a wall, tunnelling through dynamic paddles without `bullet`, the per-step
 * translation cap — and the hand-written version is shown not to have it. Expected numbers come
 * from Box2D's documented defaults (velocityThreshold 1 m/s, maxTranslation 2 m; 1 unit = 1 m),
 * not from running the code. Also: a whole AI match to 11 on the engine with no escapes.
 */
import { Settings } from 'planck';
import { describe, expect, it } from 'vitest';
import {
  ENGINE_DEMO_INFO,
  ENGINE_DEMO_NAMES,
  type EngineDemoName,
  IDLE_INPUT,
  PONG_DT,
  type PongState,
  type StepOutput,
  createAiMatch,
  createPongConfig,
  engineDemo,
  stepAiMatch,
  stepPong,
} from '../../../src/sim/pong';
import { createEnginePong } from '../../../src/sim/pong/engine';

const config = createPongConfig();
const speed = (s: PongState): number => Math.hypot(s.ball.velocity.x, s.ball.velocity.y);

/** Runs a demo for `steps` idle steps under the engine (with the demo's options) or by hand. */
function run(name: EngineDemoName, physics: 'engine' | 'hand', steps: number, extra = {}) {
  const d = engineDemo(name, config);
  const engine = createEnginePong({ ...d.engine, ...extra });
  const options = physics === 'engine' ? { mover: engine.move } : {};
  let state = d.state;
  const outs: StepOutput[] = [];
  for (let k = 0; k < steps && state.phase === 'play'; k++) {
    const out = stepPong(state, IDLE_INPUT, PONG_DT, options);
    outs.push(out);
    state = out.state;
  }
  return { start: d.state, state, outs };
}

describe('engine demos: each effect measured, and absent by hand', () => {
  it('has a label, a why and a watch line for each demo', () => {
    for (const name of ENGINE_DEMO_NAMES) {
      expect(ENGINE_DEMO_INFO[name].why.length).toBeGreaterThan(60);
      expect(engineDemo(name, config).watch).toMatch(/\w/);
    }
  });

  it('threshold: a 0.9 units/s bounce (< velocityThreshold 1) loses vy; by hand it is kept', () => {
    const e = run('threshold', 'engine', 120);
    const h = run('threshold', 'hand', 120);
    const v0 = e.start.ball.velocity; // (4, 0.9): |v| = √16.81 = 4.1
    expect(e.outs.some((o) => o.events.some((ev) => ev.type === 'wall'))).toBe(true);
    expect(e.state.ball.velocity.y).toBe(0);
    expect(e.state.ball.velocity.x).toBeCloseTo(v0.x, 9);
    expect(speed(e.start) - speed(e.state)).toBeCloseTo(Math.hypot(4, 0.9) - 4, 6); // drift 0.10
    expect(h.outs.some((o) => o.events.some((ev) => ev.type === 'wall'))).toBe(true);
    expect(h.state.ball.velocity.y).toBeCloseTo(-0.9, 12);
    expect(speed(h.state)).toBeCloseTo(Math.hypot(4, 0.9), 12);
  });

  it('threshold: with the threshold lowered to 0.5 the engine keeps the bounce (it is the cause)', () => {
    const e = run('threshold', 'engine', 120, { settings: { velocityThreshold: 0.5 } });
    expect(e.state.ball.velocity.y).toBeCloseTo(-0.9, 6);
    expect(Settings.velocityThreshold).toBe(1); // restored after each step
  });

  it('trapped: the engine ball runs flat along the wall to the goal; by hand it leaves the wall', () => {
    const e = run('trapped', 'engine', 600);
    const h = run('trapped', 'hand', 600);
    const wallY = config.height / 2 - config.ballRadius;
    // From its first wall contact to the goal, every engine step keeps it on the wall, flat.
    const first = e.outs.findIndex((o) => o.events.some((ev) => ev.type === 'wall'));
    expect(first).toBeGreaterThanOrEqual(0);
    const after = e.outs.slice(first + 1).filter((o) => o.state.phase === 'play');
    expect(after.length).toBeGreaterThan(100);
    for (const o of after) {
      expect(Math.abs(o.state.ball.position.y - wallY)).toBeLessThan(0.01);
      expect(o.state.ball.velocity.y).toBe(0);
    }
    expect(e.state.score).toEqual([1, 0]); // the flat ball runs past the idle right paddle
    // By hand: off the wall at −0.6 units/s, 0.6 below it within a second.
    const hFirst = h.outs.findIndex((o) => o.events.some((ev) => ev.type === 'wall'));
    const later = h.outs[hFirst + 120]!.state.ball;
    expect(later.velocity.y).toBeCloseTo(-0.6, 12);
    expect(wallY - later.position.y).toBeGreaterThan(0.55);
  });

  it('tunnel: dynamic paddles without bullet let a 150 units/s ball through; bullet, kinematic or by hand do not', () => {
    const paddleHit = (r: ReturnType<typeof run>): boolean =>
      r.outs.some((o) => o.events.some((ev) => ev.type === 'paddle'));
    const e = run('tunnel', 'engine', 30);
    expect(paddleHit(e)).toBe(false);
    expect(e.state.score).toEqual([0, 1]); // the right side scored: it went through
    const bullet = run('tunnel', 'engine', 30, { bullet: true });
    expect(paddleHit(bullet)).toBe(true);
    expect(bullet.state.ball.velocity.x).toBeGreaterThan(0);
    const kinematic = run('tunnel', 'engine', 30, { paddleBody: 'kinematic' });
    expect(paddleHit(kinematic)).toBe(true);
    const h = run('tunnel', 'hand', 30);
    expect(paddleHit(h)).toBe(true);
    expect(h.state.ball.velocity.x).toBeGreaterThan(0);
  });

  it('speedCap: the engine moves a 400 units/s ball 2 units a step (maxTranslation); by hand 400/120', () => {
    const e = run('speedCap', 'engine', 1);
    const h = run('speedCap', 'hand', 1);
    const moved = (r: ReturnType<typeof run>): number =>
      r.state.ball.position.x - r.start.ball.position.x;
    expect(moved(e)).toBeCloseTo(Settings.maxTranslation, 9);
    expect(speed(e.state)).toBeCloseTo(Settings.maxTranslation / PONG_DT, 6); // 240
    expect(moved(h)).toBeCloseTo(400 * PONG_DT, 12);
    expect(speed(h.state)).toBe(400);
    const lifted = run('speedCap', 'engine', 1, { settings: { maxTranslation: 1e6 } });
    expect(moved(lifted)).toBeCloseTo(400 * PONG_DT, 9);
    expect(Settings.maxTranslation).toBe(2);
  });
});

describe('engine Pong plays', () => {
  it('a medium-vs-medium AI match to 11 on the engine ends with no escape from the field', () => {
    const engine = createEnginePong();
    // (hard vs hard rallies for many minutes under either physics: 100 000 steps left it 2–5)
    let match = createAiMatch(5, ['medium', 'medium']);
    const c = match.game.config;
    const limitY = c.height / 2 - c.ballRadius + 0.01; // Box2D's slop: 0.005
    let paddleHits = 0;
    let steps = 0;
    while (match.game.phase !== 'win' && steps < 200_000) {
      const out = stepAiMatch(match, PONG_DT, { mover: engine.move });
      match = out.match;
      steps++;
      paddleHits += out.events.filter((e) => e.type === 'paddle').length;
      const b = match.game.ball;
      expect(Math.abs(b.position.y)).toBeLessThanOrEqual(limitY);
      expect(Number.isFinite(b.position.x + b.velocity.x + b.velocity.y)).toBe(true);
    }
    expect(match.game.phase).toBe('win');
    expect(Math.max(...match.game.score)).toBe(11);
    expect(paddleHits).toBeGreaterThan(20);
  });

  it('leaves the hand-written path alone: no mover gives the same states as before', () => {
    const a = createAiMatch(3);
    let m1 = a;
    let m2 = a;
    for (let k = 0; k < 3000; k++) {
      m1 = stepAiMatch(m1, PONG_DT).match;
      m2 = stepAiMatch(m2, PONG_DT, {}).match;
    }
    expect(m2.game).toEqual(m1.game);
  });
});
