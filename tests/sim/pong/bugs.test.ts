/**
 * The classic-bugs switches are real alternative rule paths: each test shows the bug happening
 * with its switch, and not with the switch off (the correct swept path, and the worksheet's
 * discrete path with all its safeguards).
 */
import { describe, expect, it } from 'vitest';
import {
  BUG_INFO,
  BUG_NAMES,
  DEFAULT_PONG_CONFIG,
  IDLE_INPUT,
  NO_BUGS,
  type PongBugs,
  type PongInput,
  type PongState,
  PONG_DT,
  bugDemo,
  createPongConfig,
  paddleX,
  stepPong,
} from '../../../src/sim/pong';
import { playing } from './helpers';

const C = DEFAULT_PONG_CONFIG;
const R = C.ballRadius;
const TOP = C.height / 2;

/** The same state with other bug switches. */
function withBugs(state: PongState, bugs: Partial<PongBugs>): PongState {
  return { ...state, config: createPongConfig({ ...state.config, bugs: { ...NO_BUGS, ...bugs } }) };
}

function trajectory(state: PongState, steps: number, input: PongInput = IDLE_INPUT): PongState[] {
  const out: PongState[] = [];
  let s = state;
  for (let i = 0; i < steps && s.phase === 'play'; i++) {
    s = stepPong(s, input, PONG_DT).state;
    out.push(s);
  }
  return out;
}

/** How far the ball is into the top wall at the end of a step (0 when clear of it). */
function depthInTop(s: PongState): number {
  return Math.max(0, s.ball.position.y + R - TOP);
}

const SAFE_DISCRETE: Partial<PongBugs> = { discreteStep: true }; // discrete, every safeguard on

describe('classic bugs', () => {
  it('every switch has a label and a one-sentence explanation', () => {
    for (const name of BUG_NAMES) {
      expect(BUG_INFO[name].label.length).toBeGreaterThan(3);
      expect(BUG_INFO[name].why).toMatch(/so .*\.$/);
      expect(BUG_INFO[name].why.split('. ').length).toBe(1);
    }
  });

  it('check-then-move: the ball ends steps inside the wall while still heading into it', () => {
    const demo = bugDemo('checkBeforeMove', C).state;
    const heading = (s: PongState) => depthInTop(s) > 1e-9 && s.ball.velocity.y > 0;
    const bugged = trajectory(demo, 30);
    expect(bugged.some(heading)).toBe(true);
    expect(Math.max(...bugged.map(depthInTop))).toBeGreaterThan(0.05);
    expect(trajectory(withBugs(demo, {}), 30).some(heading)).toBe(false);
    expect(trajectory(withBugs(demo, SAFE_DISCRETE), 30).some(heading)).toBe(false);
    // It still turns round on the next step (the check sees it then).
    expect(bugged.at(-1)!.ball.velocity.y).toBeLessThan(0);
  });

  it('no position correction: after the bounce the ball is left sunk in the wall', () => {
    const demo = bugDemo('noPositionCorrection', C).state;
    const sunk = (s: PongState) => depthInTop(s) > 1e-9 && s.ball.velocity.y < 0;
    const bugged = trajectory(demo, 20);
    expect(bugged.some(sunk)).toBe(true);
    expect(trajectory(withBugs(demo, {}), 20).some(sunk)).toBe(false);
    expect(trajectory(withBugs(demo, SAFE_DISCRETE), 20).some(sunk)).toBe(false);
  });

  it('no approach check (with no position correction): the ball sticks in the wall and jitters', () => {
    const demo = bugDemo('noApproachCheck', C);
    expect(demo.bugs).toMatchObject({ noApproachCheck: true, noPositionCorrection: true });
    const flips = (states: PongState[]) =>
      states
        .slice(1)
        .filter((s, i) => Math.sign(s.ball.velocity.y) !== Math.sign(states[i]!.ball.velocity.y))
        .length;
    const stuck = trajectory(demo.state, 60);
    expect(stuck.every((s) => depthInTop(s) > 0.05)).toBe(true); // never gets out
    expect(flips(stuck)).toBeGreaterThan(50); // flipped nearly every step
    // The same moment with the approach check: it simply leaves.
    const fine = trajectory(withBugs(demo.state, { noPositionCorrection: true }), 60);
    expect(fine.slice(10).every((s) => depthInTop(s) === 0)).toBe(true);
    expect(flips(fine)).toBe(0);
  });

  it('no approach check (alone): a paddle moving onto the ball makes it jitter on the paddle', () => {
    // The ball sits just above the left paddle's top, rising slowly; the paddle rises faster.
    const x = paddleX(C, 'left');
    const start = playing({ x, y: C.paddleHeight / 2 + R - 0.01 }, { x: 0.3, y: 2 });
    const up: PongInput = { left: { axis: 1, target: null }, right: IDLE_INPUT.right };
    const signs = (states: PongState[]) => states.map((s) => Math.sign(s.ball.velocity.y));
    const flips = (states: PongState[]) =>
      signs(states)
        .slice(1)
        .filter((v, i) => v !== signs(states)[i]).length;
    const bugged = trajectory(withBugs(start, { noApproachCheck: true }), 15, up);
    expect(flips(bugged)).toBeGreaterThanOrEqual(10);
    // With the approach check the ball, already leaving, is only pushed out — never flipped in.
    const safe = trajectory(withBugs(start, SAFE_DISCRETE), 15, up);
    expect(flips(safe)).toBe(0);
    expect(safe.every((s) => s.ball.velocity.y > 0)).toBe(true);
    // And the correct swept path bats it away once.
    const swept = trajectory(withBugs(start, {}), 15, up);
    expect(flips(swept)).toBe(0);
    expect(swept.at(-1)!.ball.velocity.y).toBeGreaterThan(C.paddleSpeed);
  });

  it('discrete step at high speed: the ball passes through the paddle', () => {
    const demo = bugDemo('discreteStep', C).state;
    const scored = (states: PongState[]) => states.at(-1)!.score[1] === 1;
    const bugged = trajectory(demo, 10);
    expect(scored(bugged)).toBe(true);
    expect(bugged.flatMap((s) => s.trace?.contacts ?? [])).toEqual([]); // never touched it
    // The sweep returns the same ball.
    const swept = trajectory(withBugs(demo, {}), 10);
    expect(scored(swept)).toBe(false);
    expect(swept.at(-1)!.ball.velocity.x).toBeGreaterThan(0);
    // And the discrete step is fine at game speed: the bug needs a step longer than the gap.
    const slow = { ...demo, ball: { ...demo.ball, velocity: { x: -C.maxSpeed, y: 0 } } };
    const slowRun = trajectory(slow, 60);
    expect(slowRun.at(-1)!.ball.velocity.x).toBeGreaterThan(0);
    expect(slowRun.at(-1)!.score).toEqual([0, 0]);
  });

  it('the bugged paths are labelled discrete in the step trace', () => {
    for (const name of BUG_NAMES) {
      const s = stepPong(bugDemo(name, C).state, IDLE_INPUT, PONG_DT).state;
      expect(s.trace?.method).toBe('discrete');
    }
    const ok = stepPong(withBugs(bugDemo('discreteStep', C).state, {}), IDLE_INPUT, PONG_DT).state;
    expect(ok.trace?.method).toBe('swept');
  });
});
