/**
 * Engine Pong: the ball moved by Box2D (planck.js, through the shared adapter in
 * src/sim/engines/planck.ts) in place of the hand-written sweep, built the way the noobtuts Unity
 * tutorial builds it (worksheet Part 1): a dynamic ball with restitution 1 and no friction,
 * kinematic paddles, static walls, and the hit angle from the paddle offset applied on contact
 * (noobtuts's OnCollisionEnter2D sets the velocity from hitFactor; here paddleReturnVelocity,
 * the same return the hand-written game uses). Everything else — paddles, serve, scoring, AI —
 * is rules.ts, unchanged: `createEnginePong().move` is a BallMover for stepPong's `mover`.
 *
 * Units: 1 Pong unit = 1 m, so Box2D's own limits apply in Pong units: velocityThreshold 1
 * unit/s (slower bounces are inelastic) and maxTranslation 2 units per step (240 units/s at 120
 * steps a second). The world keeps its contact cache between steps; the ball is put back from the
 * state only when the state was changed from outside (a serve, a point, a demo).
 *
 * This module imports planck: the page loads it on demand (src/app/pong/physics.ts).
 */
import type { Body, Contact as PlanckContact } from 'planck';
import type { Ball, Vec2 } from '../../physics';
import {
  type PlanckSettingsPatch,
  type PlanckUnits,
  addBall,
  addBox,
  addEdge,
  createPlanckWorld,
  fromWorld,
  placeBody,
  readBody,
  recordContactPaths,
  toWorld,
  touchingContacts,
  withPlanckSettings,
} from '../engines/planck';
import { type BallStep, type PaddlesInMotion, paddleReturnVelocity } from './ball';
import type { PongConfig } from './config';
import type { BallMover } from './rules';
import {
  type Contact,
  type EngineContactView,
  type Side,
  type WallName,
  fieldWalls,
  paddleCenterY,
  sideSign,
} from './state';

export type EnginePongOptions = Readonly<{
  /** Box2D's bullet flag on the ball (swept against dynamic bodies too). Default false. */
  bullet?: boolean;
  /** 'kinematic' (default, as noobtuts's rackets should be) or 'dynamic' (heavy bodies moved by
   * velocity, as Rigidbody2D rackets moved with `velocity =` are). */
  paddleBody?: 'kinematic' | 'dynamic';
  /** Box2D Settings for this world's steps (applied per step and restored after). */
  settings?: PlanckSettingsPatch;
}>;

export type EnginePong = Readonly<{
  move: BallMover;
  options: Required<Omit<EnginePongOptions, 'settings'>> & { settings: PlanckSettingsPatch };
}>;

const UNITS: PlanckUnits = { scale: 1 };
/** A dynamic paddle's density: ~5000× the ball's mass, so a hit barely moves it. */
const DYNAMIC_PADDLE_DENSITY = 1000;

type Tag = Readonly<{ kind: 'wall'; wall: WallName } | { kind: 'paddle'; side: Side }>;

type World = ReturnType<typeof createPlanckWorld>;
type Built = {
  key: string;
  world: World;
  ball: Body;
  paddles: readonly [Body, Body];
  tags: Map<Body, Tag>;
  begun: { tag: Tag; center: Vec2; point: Vec2; normal: Vec2 }[];
  recorder: ReturnType<typeof recordContactPaths>;
  /** What the last step handed back, to tell an outside change of the ball from our own. */
  last: { position: Vec2; velocity: Vec2 } | null;
};

const geometryKey = (c: PongConfig): string =>
  [c.width, c.height, c.ballRadius, c.paddleWidth, c.paddleHeight, c.paddleInset].join(',');

/** The field as a planck world: two wall edges, the paddles' boxes, the ball, its contacts. */
function buildWorld(
  config: PongConfig,
  ball: Ball,
  paddles: PaddlesInMotion,
  opts: Readonly<{ bullet: boolean; paddleBody: 'kinematic' | 'dynamic' }>,
): Built {
  const world = createPlanckWorld();
  const ground = world.createBody();
  const walls = fieldWalls(config);
  const tags = new Map<Body, Tag>();
  // Two static edges; each on its own body so a contact says which wall it is.
  for (const name of ['top', 'bottom'] as const) {
    const body = name === 'top' ? ground : world.createBody();
    addEdge(body, UNITS, walls[name], { restitution: 1 });
    tags.set(body, { kind: 'wall', wall: name });
  }
  const pads = (['left', 'right'] as const).map((side, i) => {
    const box = paddles.start[i]!;
    const centre = { x: (box.min.x + box.max.x) / 2, y: paddleCenterY(box) };
    const body = world.createBody({
      type: opts.paddleBody,
      position: centre,
      fixedRotation: true,
      allowSleep: false,
    });
    addBox(body, UNITS, box, {
      restitution: 1,
      origin: centre,
      density: DYNAMIC_PADDLE_DENSITY,
    });
    tags.set(body, { kind: 'paddle', side });
    return body;
  }) as unknown as readonly [Body, Body];
  const ballBody = addBall(world, UNITS, ball, { bullet: opts.bullet, restitution: 1 });
  const b: Built = {
    key: geometryKey(config),
    world,
    ball: ballBody,
    paddles: pads,
    tags,
    begun: [],
    recorder: recordContactPaths(world, UNITS, [ballBody]),
    last: null,
  };
  // OnCollisionEnter2D: each new touch, with Box2D's manifold at that moment.
  world.on('begin-contact', (c: PlanckContact) => {
    const a = c.getFixtureA().getBody();
    const o = a === ballBody ? c.getFixtureB().getBody() : a;
    const tag = tags.get(o);
    if (!tag || (a !== ballBody && c.getFixtureB().getBody() !== ballBody)) return;
    const wm = c.getWorldManifold(null);
    if (!wm) return;
    const sign = a === ballBody ? -1 : 1;
    b.begun.push({
      tag,
      center: fromWorld(UNITS, ballBody.getPosition()),
      point: fromWorld(UNITS, wm.points[0] ?? ballBody.getPosition()),
      normal: { x: sign * wm.normal.x, y: sign * wm.normal.y },
    });
  });
  return b;
}

/** Engine Pong's ball physics; one world, built on the first step and rebuilt if the field changes. */
export function createEnginePong(options: EnginePongOptions = {}): EnginePong {
  const opts = {
    bullet: options.bullet ?? false,
    paddleBody: options.paddleBody ?? 'kinematic',
    settings: options.settings ?? {},
  } as const;
  let built: Built | null = null;

  const move: BallMover = (config, ball, paddles, dt): BallStep => {
    if (built === null || built.key !== geometryKey(config))
      built = buildWorld(config, ball, paddles, opts);
    const w = built;
    const same =
      w.last !== null &&
      w.last.position.x === ball.position.x &&
      w.last.position.y === ball.position.y &&
      w.last.velocity.x === ball.velocity.x &&
      w.last.velocity.y === ball.velocity.y;
    if (!same) placeBody(UNITS, w.ball, ball.position, ball.velocity);
    // The paddles where the rules have them at the start of the step, moving as the rules move
    // them: the body's own integration (x += v·dt) then ends where the rules' paddle ends.
    paddles.start.forEach((box, i) => {
      const centre = { x: (box.min.x + box.max.x) / 2, y: paddleCenterY(box) };
      placeBody(UNITS, w.paddles[i]!, centre, { x: 0, y: paddles.velocity[i]! });
    });
    w.begun = [];
    w.recorder.begin();
    withPlanckSettings(opts.settings, () => w.world.step(dt));
    let { position, velocity } = readBody(UNITS, w.ball);
    const before = ball.velocity;
    const contacts: Contact[] = [];
    for (const hit of w.begun) {
      const n = hit.normal;
      if (hit.tag.kind === 'wall') {
        contacts.push({
          kind: 'wall',
          target: hit.tag.wall,
          center: hit.center,
          point: hit.point,
          normal: n,
          speed: Math.max(0, -(before.x * n.x + before.y * n.y)),
          t: 1,
          velocityBefore: before,
          velocityAfter: velocity,
        });
        continue;
      }
      const side = hit.tag.side;
      const i = side === 'left' ? 0 : 1;
      const vp = paddles.velocity[i]!;
      const sign = sideSign(side);
      let face: 'front' | 'edge' = 'edge';
      // noobtuts's hit angle: on a front hit by a ball heading for the goal, the return is set
      // by where the ball meets the paddle (the paddle's centre after the step, as Unity's
      // OnCollisionEnter2D sees the transforms after the physics step).
      if (n.x * sign > 0 && before.x * sign < 0) {
        const paddleY = paddleCenterY(paddles.start[i]!) + vp * dt;
        velocity = paddleReturnVelocity(config, side, position.y, paddleY, velocity);
        w.ball.setLinearVelocity(toWorld(UNITS, velocity));
        face = 'front';
      }
      contacts.push({
        kind: 'paddle',
        target: side,
        center: hit.center,
        point: hit.point,
        normal: n,
        speed: Math.max(0, -(before.x * n.x + (before.y - vp) * n.y)),
        t: 1,
        face,
        velocityBefore: before,
        velocityAfter: velocity,
      });
    }
    // Stored as the state will hold them (the hit angle replaced the engine's velocity).
    ({ position, velocity } = readBody(UNITS, w.ball));
    w.last = { position, velocity };
    const engineContacts: EngineContactView[] = touchingContacts(UNITS, w.ball).flatMap((c) =>
      c.points.map((point) => ({ point, normal: c.normal })),
    );
    const mid = w.recorder.paths()[0] ?? [];
    return {
      ball: { position, velocity, radius: ball.radius },
      trace: {
        method: 'engine',
        from: ball.position,
        to: position,
        path: [ball.position, ...mid, position],
        contacts,
        engineContacts,
      },
    };
  };

  return { move, options: opts };
}
