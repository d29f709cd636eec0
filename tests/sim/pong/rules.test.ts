import fc from 'fast-check';
import { distanceToAabb } from '../../../src/physics';
import { describe, expect, it } from 'vitest';
import '../../matchers';
import { SEED } from '../../matchers';
import {
  DEFAULT_PONG_CONFIG,
  IDLE_INPUT,
  type PongEvent,
  type PongInput,
  type PongState,
  PONG_DT,
  createPongConfig,
  createPongState,
  describePongModel,
  paddleCenterY,
  paddleReturnVelocity,
  paddleTravel,
  paddleX,
  servePosition,
  stepPong,
} from '../../../src/sim/pong';
import { deepFreeze, playing } from './helpers';

const C = DEFAULT_PONG_CONFIG;
const R = C.ballRadius;
/** x of the left paddle's front face plus a radius: where the ball's centre touches it. */
const LEFT_FACE = paddleX(C, 'left') + C.paddleWidth / 2 + R;

function run(
  state: PongState,
  steps: number,
  input: PongInput = IDLE_INPUT,
  until?: (e: PongEvent) => boolean,
): { state: PongState; events: PongEvent[] } {
  const events: PongEvent[] = [];
  let s = state;
  for (let i = 0; i < steps; i++) {
    const out = stepPong(s, input, PONG_DT);
    s = out.state;
    events.push(...out.events);
    if (until && out.events.some(until)) break;
  }
  return { state: s, events };
}

describe('countdown and serve', () => {
  it('waits for the countdown, then serves from the server toward the receiver', () => {
    const s0 = createPongState({ seed: 3, firstServer: 'left' });
    expect(s0.phase).toBe('countdown');
    expect(s0.ball.position).toBeVec(servePosition(C, 'left').x, 0);
    expect(s0.ball.position.x).toBeLessThan(0); // on the left server's half
    const almost = run(s0, Math.floor(C.countdown / PONG_DT) - 2);
    expect(almost.state.phase).toBe('countdown');
    expect(almost.events).toEqual([]);
    const served = run(almost.state, 4);
    expect(served.state.phase).toBe('play');
    const serve = served.events.find((e) => e.type === 'serve');
    expect(serve).toMatchObject({ type: 'serve', side: 'left' });
    const v = served.state.ball.velocity;
    expect(v.x).toBeGreaterThan(0); // toward the right player
    expect(Math.hypot(v.x, v.y)).toBeCloseTo(C.serveSpeed, 9);
    expect(Math.abs(Math.atan2(v.y, v.x))).toBeLessThanOrEqual(C.serveAngle + 1e-12);
  });

  it('seeds the serve angle: same seed, same serve; another seed, another angle', () => {
    const serveOf = (seed: number) =>
      run(
        createPongState({ seed, firstServer: 'right' }),
        400,
        IDLE_INPUT,
        (e) => e.type === 'serve',
      ).state.ball.velocity;
    expect(serveOf(5)).toEqual(serveOf(5));
    expect(serveOf(5)).not.toEqual(serveOf(6));
    expect(serveOf(5).x).toBeLessThan(0);
  });
});

describe('scoring and the serve side', () => {
  it('scores only once the whole ball is past the goal line, for the other side', () => {
    const edge = -C.width / 2 - R;
    const s = playing({ x: edge + 0.05, y: 3.9 }, { x: -3, y: 0 });
    const first = stepPong(s, IDLE_INPUT, PONG_DT); // moves 0.025: still touching the line
    expect(first.events.filter((e) => e.type === 'score')).toEqual([]);
    const after = run(first.state, 10);
    expect(after.events).toContainEqual({ type: 'score', side: 'right', score: [0, 1] });
    expect(after.state.score).toEqual([0, 1]);
  });

  it('the side that lost the point serves next, from its own half, toward the winner', () => {
    const s = playing({ x: -C.width / 2 - R + 0.01, y: 4 }, { x: -5, y: 0 });
    const scored = run(s, 2, IDLE_INPUT, (e) => e.type === 'score').state;
    expect(scored.phase).toBe('countdown');
    expect(scored.server).toBe('left');
    expect(scored.ball.position).toBeVec(servePosition(C, 'left').x, 0);
    expect(scored.countdown).toBeCloseTo(C.countdown, 12);
    const served = run(scored, 400, IDLE_INPUT, (e) => e.type === 'serve');
    expect(served.events.at(-1)).toMatchObject({ type: 'serve', side: 'left' });
    expect(served.state.ball.velocity.x).toBeGreaterThan(0);

    const s2 = playing({ x: C.width / 2 + R - 0.01, y: -4 }, { x: 5, y: 0 });
    const scored2 = run(s2, 2).state;
    expect(scored2.score).toEqual([1, 0]);
    expect(scored2.server).toBe('right');
    expect(scored2.ball.position.x).toBeGreaterThan(0);
  });

  it('a whole point: the ball crosses, misses an idle paddle, and the score and rally update', () => {
    // Aimed well above the right paddle (which stays at the centre).
    const s = playing({ x: 0, y: 3.5 }, { x: 8, y: 0 });
    const out = run(s, 240, IDLE_INPUT, (e) => e.type === 'score');
    expect(out.events.map((e) => e.type)).toEqual(['score']);
    expect(out.state.score).toEqual([1, 0]);
  });
});

describe('paddle hits: speed-up, cap and angle', () => {
  it('speeds the ball up by speedUpPerHit on each paddle hit', () => {
    const s = playing({ x: LEFT_FACE + 0.5, y: 0 }, { x: -7, y: 0 });
    const out = run(s, 30, IDLE_INPUT, (e) => e.type === 'paddle');
    const hit = out.events.find((e) => e.type === 'paddle');
    expect(hit).toMatchObject({ type: 'paddle', side: 'left', face: 'front' });
    const v = out.state.ball.velocity;
    expect(v.x).toBeGreaterThan(0);
    expect(Math.hypot(v.x, v.y)).toBeCloseTo(7 + C.speedUpPerHit, 9);
    expect(out.state.rally).toBe(1);
    expect(out.state.hits).toBe(1);
  });

  it('never goes past maxSpeed', () => {
    for (const speed of [C.maxSpeed - 0.1, C.maxSpeed, C.maxSpeed * 3]) {
      const s = playing({ x: LEFT_FACE + 1, y: 0 }, { x: -speed, y: 0 });
      const out = run(s, 30, IDLE_INPUT, (e) => e.type === 'paddle');
      const v = out.state.ball.velocity;
      expect(Math.hypot(v.x, v.y)).toBeCloseTo(C.maxSpeed, 9);
    }
  });

  it('sets the return angle from where the ball meets the paddle', () => {
    const reach = C.paddleHeight / 2 + R;
    const at = (offset: number) =>
      paddleReturnVelocity(C, 'left', offset * reach, 0, { x: -7, y: 0 });
    const angle = (v: { x: number; y: number }) => Math.atan2(v.y, v.x);
    expect(angle(at(0))).toBeCloseTo(0, 12);
    expect(angle(at(0.5))).toBeCloseTo(C.maxBounceAngle / 2, 12);
    expect(angle(at(-1))).toBeCloseTo(-C.maxBounceAngle, 12);
    expect(angle(at(3))).toBeCloseTo(C.maxBounceAngle, 12); // clamped
    // The right paddle sends it back toward −x, mirrored.
    const right = paddleReturnVelocity(C, 'right', 0.5 * reach, 0, { x: 7, y: 0 });
    expect(right.x).toBeLessThan(0);
    expect(Math.atan2(right.y, -right.x)).toBeCloseTo(C.maxBounceAngle / 2, 12);
  });

  it('in play, a hit above the paddle centre goes up and a hit below goes down', () => {
    for (const [y, sign] of [
      [0.6, 1],
      [-0.6, -1],
    ] as const) {
      const s = playing({ x: LEFT_FACE + 0.5, y }, { x: -7, y: 0 });
      const out = run(s, 30, IDLE_INPUT, (e) => e.type === 'paddle');
      const v = out.state.ball.velocity;
      expect(Math.sign(v.y)).toBe(sign);
      const reach = C.paddleHeight / 2 + R;
      expect(Math.atan2(Math.abs(v.y), v.x)).toBeCloseTo((0.6 / reach) * C.maxBounceAngle, 6);
    }
  });

  it('a wall bounce reflects the vertical velocity and reports the impact speed', () => {
    const s = playing({ x: 0, y: C.height / 2 - R - 0.01 }, { x: 3, y: 4 });
    const out = run(s, 5, IDLE_INPUT, (e) => e.type === 'wall');
    const wall = out.events.find((e) => e.type === 'wall');
    expect(wall).toMatchObject({ type: 'wall', wall: 'top' });
    if (wall?.type !== 'wall') throw new Error('no wall event');
    expect(wall.speed).toBeCloseTo(4, 12);
    expect(wall.normal).toBeVec(0, -1);
    expect(out.state.ball.velocity).toBeVec(3, -4);
  });
});

describe('winning and restarting', () => {
  it('wins at the target score, stays won, and restarts with the loser serving', () => {
    const base = playing({ x: C.width / 2 + R - 0.01, y: 0 }, { x: 5, y: 0 }, { targetScore: 3 });
    const s = { ...base, score: [2, 1] as const };
    const out = run(s, 2);
    expect(out.events).toEqual([
      { type: 'score', side: 'left', score: [3, 1] },
      { type: 'win', side: 'left', score: [3, 1] },
    ]);
    expect(out.state.phase).toBe('win');
    expect(out.state.winner).toBe('left');
    const idle = run(out.state, 500);
    expect(idle.state.phase).toBe('win');
    expect(idle.events).toEqual([]);
    const restarted = stepPong(idle.state, { ...IDLE_INPUT, restart: true }, PONG_DT).state;
    expect(restarted.phase).toBe('countdown');
    expect(restarted.score).toEqual([0, 0]);
    expect(restarted.winner).toBeNull();
    expect(restarted.server).toBe('right');
  });

  it('plays to 11 by default', () => {
    expect(createPongState().config.targetScore).toBe(11);
    const s = {
      ...playing({ x: -C.width / 2 - R + 0.01, y: 0 }, { x: -5, y: 0 }),
      score: [9, 10] as const,
    };
    expect(run(s, 2).state.phase).toBe('win');
    const t = {
      ...playing({ x: -C.width / 2 - R + 0.01, y: 0 }, { x: -5, y: 0 }),
      score: [9, 9] as const,
    };
    expect(run(t, 2).state.phase).toBe('countdown');
  });
});

describe('paddles', () => {
  it('move at most paddleSpeed, and reach the walls', () => {
    const s = createPongState();
    const up = { left: { axis: 1, target: null }, right: { axis: -5, target: null } };
    const one = stepPong(s, up, PONG_DT).state;
    expect(paddleCenterY(one.paddles[0])).toBeCloseTo(C.paddleSpeed * PONG_DT, 12);
    expect(paddleCenterY(one.paddles[1])).toBeCloseTo(-C.paddleSpeed * PONG_DT, 12); // clamped axis
    const far = run(s, 200, up).state;
    expect(far.paddles[0].max.y).toBeCloseTo(C.height / 2, 12);
    expect(far.paddles[1].min.y).toBeCloseTo(-C.height / 2, 12);
    expect(paddleCenterY(far.paddles[0])).toBeCloseTo(paddleTravel(C), 12);
  });

  it('follow a drag target at up to full speed', () => {
    const s = createPongState();
    const drag = { left: { axis: 0, target: 0.05 }, right: { axis: 0, target: -3 } };
    const one = stepPong(s, drag, PONG_DT).state;
    expect(paddleCenterY(one.paddles[0])).toBeCloseTo(0.05, 12);
    expect(paddleCenterY(one.paddles[1])).toBeCloseTo(-C.paddleSpeed * PONG_DT, 12);
  });

  it('never squeeze the ball against a wall (regression)', () => {
    // Bug found while building: a paddle end driven into the wall with the ball between them
    // gave the swept step a gap shrinking to nothing, so the ball ran out of bounces and was
    // left inside the paddle. Now the paddle keeps squeezeRoom free while the ball is beside it.
    const x = paddleX(C, 'left');
    let s = playing({ x, y: C.height / 2 - R - 0.05 }, { x: -0.2, y: 0.5 }, {}, [2.5, 0]);
    for (let i = 0; i < 120; i++) {
      s = stepPong(
        s,
        { left: { axis: 1, target: null }, right: { axis: 0, target: null } },
        PONG_DT,
      ).state;
      const gap = C.height / 2 - s.paddles[0].max.y;
      if (Math.abs(s.ball.position.x - x) < C.paddleWidth / 2 + R) {
        expect(gap).toBeGreaterThanOrEqual(2 * R);
      }
      expect(s.ball.position.y).toBeLessThanOrEqual(C.height / 2 - R + 1e-9);
      expect(distanceToAabb(s.ball.position, s.paddles[0])).toBeGreaterThanOrEqual(R - 1e-9);
    }
  });
  it('never close the slot on a fast ball entering it during the step (regression from the soak)', () => {
    // Found by the million-step soak (hard vs hard, step 221,049): the ball, not yet beside the
    // paddle at the start of the step, entered the slot between the paddle's end and the wall
    // during it while the paddle rose into the last 2r; it was squeezed at the corner, used up its
    // bounces and was left 0.0008 inside the paddle. The squeeze rule now uses the x range the
    // ball sweeps over the step.
    let s = playing(
      { x: -6.9641675476889615, y: 4.282643519518653 },
      { x: -21.363744125991172, y: 5.252659985110188 },
      {},
      [3.19, 0],
    );
    const input = { left: { axis: 0.58, target: null }, right: { axis: 0, target: null } };
    for (let i = 0; i < 5; i++) {
      s = stepPong(s, input, PONG_DT).state;
      expect(distanceToAabb(s.ball.position, s.paddles[0])).toBeGreaterThanOrEqual(R - 1e-9);
      if (i === 0) expect(C.height / 2 - s.paddles[0].max.y).toBeGreaterThanOrEqual(2 * R);
    }
  });
});

describe('no tunnelling at any speed', () => {
  it('a ball aimed at the paddle is returned at speeds from 1 to 1e6 units/s', () => {
    const reach = C.paddleHeight / 2 + R;
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 6, noNaN: true }),
        fc.double({ min: -0.8, max: 0.8, noNaN: true }), // clear of grazing the rounded corners
        fc.double({ min: -0.3, max: 0.3, noNaN: true }),
        (logSpeed, offset, slope) => {
          const speed = 10 ** logSpeed;
          // Start 2 units in front of the paddle, heading at paddle point y = offset·reach.
          const y = offset * reach - slope * 2;
          const s = playing(
            { x: LEFT_FACE + 2, y },
            { x: -speed / Math.hypot(1, slope), y: (speed * slope) / Math.hypot(1, slope) },
          );
          const out = run(
            s,
            Math.ceil(3 / (speed * PONG_DT)) + 2,
            IDLE_INPUT,
            (e) => e.type === 'paddle',
          );
          expect(out.events.some((e) => e.type === 'paddle' && e.side === 'left')).toBe(true);
          expect(out.state.score).toEqual([0, 0]);
          expect(out.state.ball.velocity.x).toBeGreaterThan(0);
          const r = out.state.ball.radius;
          expect(
            distanceToAabb(out.state.ball.position, out.state.paddles[0]),
          ).toBeGreaterThanOrEqual(r - 1e-9);
        },
      ),
      { seed: SEED, numRuns: 300 },
    );
  });

  it('the ball never leaves the field between the walls, even very fast and steep', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 5, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        (logSpeed, angle) => {
          const speed = 10 ** logSpeed;
          let s = playing(
            { x: 0, y: 0 },
            { x: speed * Math.cos(angle), y: speed * Math.sin(angle) },
          );
          for (let i = 0; i < 40 && s.phase === 'play'; i++) {
            s = stepPong(s, IDLE_INPUT, PONG_DT).state;
            expect(Math.abs(s.ball.position.y)).toBeLessThanOrEqual(C.height / 2 - R + 1e-9);
            expect(Number.isFinite(s.ball.position.x)).toBe(true);
          }
        },
      ),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('a paddle moving onto the ball bats it away without overlapping it', () => {
    const x = paddleX(C, 'left');
    // The ball hangs just above the paddle's top; the paddle moves up into it at full speed.
    let s = playing({ x, y: C.paddleHeight / 2 + R + 0.02 }, { x: 0.5, y: 0 });
    let batted = false;
    for (let i = 0; i < 30; i++) {
      const input = { left: { axis: 1, target: null }, right: { axis: 0, target: null } };
      const out = stepPong(s, input, PONG_DT);
      s = out.state;
      expect(distanceToAabb(s.ball.position, s.paddles[0])).toBeGreaterThanOrEqual(R - 1e-9);
      const hit = out.events.find((e) => e.type === 'paddle');
      if (hit && !batted) {
        // v' = v_p + reflect(v − v_p, n): it leaves at about twice the paddle's speed.
        expect(hit).toMatchObject({ face: 'edge', normal: { x: 0, y: 1 } });
        expect(s.ball.velocity.y).toBeGreaterThan(C.paddleSpeed);
        batted = true;
      }
    }
    expect(batted).toBe(true);
  });
});

describe('bad input', () => {
  it('a bad config value throws a RangeError that names the field', () => {
    const cases: [Record<string, unknown>, RegExp][] = [
      [{ width: NaN }, /config\.width/],
      [{ height: -9 }, /config\.height/],
      [{ ballRadius: -1 }, /config\.ballRadius/],
      [{ ballRadius: 0 }, /config\.ballRadius/],
      [{ paddleSpeed: Infinity }, /config\.paddleSpeed/],
      [{ serveSpeed: NaN }, /config\.serveSpeed/],
      [{ speedUpPerHit: -0.1 }, /config\.speedUpPerHit/],
      [{ maxSpeed: 3 }, /config\.maxSpeed/],
      [{ maxBounceAngle: 2 }, /config\.maxBounceAngle/],
      [{ targetScore: 0 }, /config\.targetScore/],
      [{ targetScore: 2.5 }, /config\.targetScore/],
      [{ countdown: -1 }, /config\.countdown/],
      [{ paddleHeight: 9 }, /config\.paddleHeight/],
      [{ bugs: { discreteStep: 'yes' } }, /config\.bugs\.discreteStep/],
    ];
    for (const [input, field] of cases) {
      expect(() => createPongConfig(input as never), JSON.stringify(input)).toThrow(RangeError);
      expect(() => createPongConfig(input as never), JSON.stringify(input)).toThrow(field);
      expect(() => createPongState({ config: input as never })).toThrow(field);
    }
  });

  it('a bad dt or input throws a RangeError naming it', () => {
    const s = createPongState();
    expect(() => stepPong(s, IDLE_INPUT, NaN)).toThrow(/dt/);
    expect(() => stepPong(s, IDLE_INPUT, -1)).toThrow(RangeError);
    expect(() =>
      stepPong(s, { ...IDLE_INPUT, left: { axis: NaN, target: null } }, PONG_DT),
    ).toThrow(/input\.left\.axis/);
    expect(() =>
      stepPong(s, { ...IDLE_INPUT, right: { axis: 0, target: Infinity } }, PONG_DT),
    ).toThrow(/input\.right\.target/);
  });

  it('dt = 0 changes nothing but the step count', () => {
    const s = playing({ x: 1, y: 1 }, { x: 3, y: 2 });
    const out = stepPong(s, { left: { axis: 1, target: null }, right: IDLE_INPUT.right }, 0);
    expect(out.state.ball).toEqual(s.ball);
    expect(out.state.paddles).toEqual(s.paddles);
    expect(out.events).toEqual([]);
  });
});

describe('purity and the model', () => {
  it('stepPong does not modify its inputs and is deterministic', () => {
    const s = deepFreeze(playing({ x: LEFT_FACE + 0.05, y: 0.3 }, { x: -9, y: 1 }));
    const input = deepFreeze({ left: { axis: 1, target: null }, right: { axis: 0, target: 2 } });
    const a = stepPong(s, input, PONG_DT);
    const b = stepPong(s, input, PONG_DT);
    expect(a).toEqual(b);
    expect(a.events.length).toBeGreaterThan(0);
  });

  it('declares its model, and the method follows the classic-bug switches', () => {
    const m = describePongModel(C);
    expect(m.scene).toBe('pong');
    expect(m.method).toMatch(/swept/);
    expect(m.notModelled).toEqual(
      expect.arrayContaining(['friction', 'mass', 'solver iterations']),
    );
    expect(m.shapes.join(' ')).toMatch(/axis-aligned boxes/);
    const bugged = describePongModel(createPongConfig({ bugs: { noApproachCheck: true } }));
    expect(bugged.method).toMatch(/discrete.*No approach check/);
  });
});
