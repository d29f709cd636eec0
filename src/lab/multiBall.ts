/**
 * Several equal balls among walls, built from src/physics primitives: the discrete family
 * (advanceBall per ball, then ball–ball overlap tests) and the event-driven continuous step that
 * both the multi-ball `swept` method and the exact reference use.
 */
import {
  advanceBall,
  sweepCircleSegment,
  sweepCircles,
  type Ball,
  type Segment,
  type StepOptions,
  type Vec2,
} from '../physics/index';

/**
 * Equal-mass bounce of balls i and j along unit n (pointing from j to i) with restitution e:
 * with vn = (vi − vj)·n < 0 the impulse per unit mass is (1 + e)·vn / 2, taken from i and given
 * to j, which conserves momentum and scales the approach speed by e (Ericson §4 collision
 * response; the two-body form of v' = v − (1 + e)(v·n)n).
 */
function bouncePair(vi: Vec2, vj: Vec2, n: Vec2, e: number): [Vec2, Vec2] {
  const vn = (vi.x - vj.x) * n.x + (vi.y - vj.y) * n.y;
  const k = ((1 + e) * vn) / 2;
  return [
    { x: vi.x - k * n.x, y: vi.y - k * n.y },
    { x: vj.x + k * n.x, y: vj.y + k * n.y },
  ];
}

/**
 * The discrete family for several balls: each sub-step moves every ball with advanceBall
 * (walls only), then bounces each pair that overlaps and approaches; `pushOut` also separates
 * the pair along the normal, half each, until they just touch.
 */
export function stepBallsDiscrete(
  balls: readonly Ball[],
  walls: readonly Segment[],
  dt: number,
  options: StepOptions,
  ballRestitution: number,
  pushOut: boolean,
): Ball[] {
  const count = options.method === 'substep' ? (options.substeps ?? 4) : 1;
  const perBall: StepOptions = {
    method: options.method === 'pushout' ? 'pushout' : 'discrete',
    restitution: options.restitution ?? 1,
  };
  const h = dt / count;
  let out = balls.slice();
  for (let k = 0; k < count; k++) {
    out = out.map((b) => advanceBall(b, walls, h, perBall).ball);
    for (let i = 0; i < out.length; i++) {
      for (let j = i + 1; j < out.length; j++) {
        const a = out[i]!;
        const b = out[j]!;
        const dx = a.position.x - b.position.x;
        const dy = a.position.y - b.position.y;
        const d = Math.hypot(dx, dy);
        const R = a.radius + b.radius;
        if (d > R || d === 0) continue;
        const n = { x: dx / d, y: dy / d };
        const vn = (a.velocity.x - b.velocity.x) * n.x + (a.velocity.y - b.velocity.y) * n.y;
        if (vn >= 0) continue; // not approaching
        const [va, vb] = bouncePair(a.velocity, b.velocity, n, ballRestitution);
        let pa = a.position;
        let pb = b.position;
        if (pushOut) {
          const half = (R - d) / 2;
          pa = { x: pa.x + n.x * half, y: pa.y + n.y * half };
          pb = { x: pb.x - n.x * half, y: pb.y - n.y * half };
        }
        out[i] = { position: pa, velocity: va, radius: a.radius };
        out[j] = { position: pb, velocity: vb, radius: b.radius };
      }
    }
  }
  return out;
}

/** A time of impact within the span: which balls or wall, when (fraction of the span), and the normal. */
type Event = Readonly<{ t: number; i: number; j: number; wall: number; normal: Vec2 }>;

/** The earliest contact of any ball with any wall or ball while each moves by velocity·span. */
function earliestEvent(
  balls: readonly Ball[],
  walls: readonly Segment[],
  span: number,
): Event | null {
  let best: Event | null = null;
  for (let i = 0; i < balls.length; i++) {
    const a = balls[i]!;
    const ca = { center: a.position, radius: a.radius };
    const ma = { x: a.velocity.x * span, y: a.velocity.y * span };
    for (let w = 0; w < walls.length; w++) {
      const hit = sweepCircleSegment(ca, ma, walls[w]!);
      if (hit && (best === null || hit.t < best.t)) {
        best = { t: hit.t, i, j: -1, wall: w, normal: hit.normal };
      }
    }
    for (let j = i + 1; j < balls.length; j++) {
      const b = balls[j]!;
      const hit = sweepCircles(
        ca,
        ma,
        { center: b.position, radius: b.radius },
        {
          x: b.velocity.x * span,
          y: b.velocity.y * span,
        },
      );
      if (hit && (best === null || hit.t < best.t)) {
        best = { t: hit.t, i, j, wall: -1, normal: hit.normal };
      }
    }
  }
  return best;
}

/** Every ball moved in free flight by velocity·time. */
function drift(balls: readonly Ball[], time: number): Ball[] {
  return balls.map((b) => ({
    position: { x: b.position.x + b.velocity.x * time, y: b.position.y + b.velocity.y * time },
    velocity: b.velocity,
    radius: b.radius,
  }));
}

/** One resolved contact of the event-driven solver, at absolute time `time` from the start. */
export type ContactEvent = Readonly<{
  time: number;
  balls: readonly Ball[];
  /** The ball that bounced, and the other ball (−1 for a wall). */
  i: number;
  j: number;
}>;

/**
 * Event-driven motion over `duration`: find the earliest time of impact over all ball–wall and
 * ball–ball pairs in the time left, drift everything there, bounce that pair, repeat. The
 * sweeps skip contacts that are separating, so a fresh bounce is not hit again; simultaneous
 * contacts come out as successive events at t = 0. `onEvent` sees the state after each bounce.
 * RangeError after `maxEvents` (a sign of a trapped, Zeno-like state).
 */
export function advanceEvents(
  start: readonly Ball[],
  walls: readonly Segment[],
  duration: number,
  wallRestitution: number,
  ballRestitution: number,
  maxEvents: number,
  onEvent?: (e: ContactEvent) => void,
): Ball[] {
  let balls = start.slice();
  let elapsed = 0;
  let events = 0;
  for (;;) {
    const left = duration - elapsed;
    if (!(left > 0)) break;
    const ev = earliestEvent(balls, walls, left);
    if (ev === null) {
      balls = drift(balls, left);
      break;
    }
    if (++events > maxEvents) {
      throw new RangeError(`more than ${maxEvents} contacts in ${duration} s`);
    }
    const time = left * ev.t;
    balls = drift(balls, time);
    elapsed += time;
    const n = ev.normal;
    const a = balls[ev.i]!;
    if (ev.j < 0) {
      // v' = v − (1 + e)(v·n)n
      const vn = a.velocity.x * n.x + a.velocity.y * n.y;
      const k = (1 + wallRestitution) * vn;
      balls[ev.i] = {
        position: a.position,
        velocity: { x: a.velocity.x - k * n.x, y: a.velocity.y - k * n.y },
        radius: a.radius,
      };
    } else {
      const b = balls[ev.j]!;
      const [va, vb] = bouncePair(a.velocity, b.velocity, n, ballRestitution);
      balls[ev.i] = { position: a.position, velocity: va, radius: a.radius };
      balls[ev.j] = { position: b.position, velocity: vb, radius: b.radius };
    }
    onEvent?.({ time: elapsed, balls, i: ev.i, j: ev.j });
  }
  return balls;
}

/**
 * Multi-ball `swept`: the event-driven solver over one step (at most 256 contacts per ball per
 * step). When `paths` is given, paths[i] receives ball i's centre at each of its contacts.
 */
export function stepBallsSwept(
  balls: readonly Ball[],
  walls: readonly Segment[],
  dt: number,
  wallRestitution: number,
  ballRestitution: number,
  paths?: Vec2[][],
): Ball[] {
  const onEvent = paths
    ? (e: ContactEvent) => {
        paths[e.i]?.push(e.balls[e.i]!.position);
        if (e.j >= 0) paths[e.j]?.push(e.balls[e.j]!.position);
      }
    : undefined;
  return advanceEvents(
    balls,
    walls,
    dt,
    wallRestitution,
    ballRestitution,
    256 * balls.length,
    onEvent,
  );
}
