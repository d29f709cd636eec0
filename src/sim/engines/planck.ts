/**
 * The one planck.js (Box2D 2.4) adapter, shared by the lab (src/lab/engines.ts) and engine Pong
 * (src/sim/pong/engine.ts): a world with no gravity, the units, Settings saved and restored,
 * bodies made the way both want them (restitution as given, no friction, no damping, no sleep,
 * no rotation), and what the engine itself says about its contacts.
 *
 * Units: a scene length L is L·scale metres in the world (the lab: 1 radius = 0.5 m; Pong: 1
 * unit = 1 m, so Box2D's tolerances — linearSlop 0.005 m, velocityThreshold 1 m/s,
 * maxTranslation 2 m per step — are in Pong's own units). Velocities scale the same way (time is
 * seconds in both). Box2D mixes restitution as max(a, b) and friction as √(a·b) (planck's
 * mixRestitution / mixFriction), so friction 0 on either body is none.
 *
 * `planckEngine` puts planck behind the seam the lab's engines share (adapter.ts).
 *
 * Importing this module loads planck: pages that do not use an engine import it on demand only
 * (`await import(...)`; tests/e2e/weight.test.ts).
 */
import {
  Box,
  Circle,
  Edge,
  Settings,
  World,
  type Body,
  type Contact as PlanckContact,
} from 'planck';
import type { Aabb, Ball, Segment, Vec2 } from '../../physics';
import type { EngineAdapter, EngineWorld } from './adapter';

export type PlanckUnits = Readonly<{ scale: number }>;

export const toWorld = (u: PlanckUnits, v: Vec2): Vec2 => ({ x: v.x * u.scale, y: v.y * u.scale });
export const fromWorld = (u: PlanckUnits, v: Vec2): Vec2 => ({
  x: v.x / u.scale,
  y: v.y / u.scale,
});

/** The global Settings this adapter changes (planck keeps them module-wide, shared by worlds). */
export type PlanckSettingsPatch = Partial<
  Readonly<{ maxTranslation: number; velocityThreshold: number }>
>;

/** Applies `patch` to planck's global Settings; the returned function puts the old values back. */
export function overridePlanckSettings(patch: PlanckSettingsPatch): () => void {
  const saved = {
    maxTranslation: Settings.maxTranslation,
    velocityThreshold: Settings.velocityThreshold,
  };
  if (patch.maxTranslation !== undefined) Settings.maxTranslation = patch.maxTranslation;
  if (patch.velocityThreshold !== undefined) Settings.velocityThreshold = patch.velocityThreshold;
  return () => {
    Settings.maxTranslation = saved.maxTranslation;
    Settings.velocityThreshold = saved.velocityThreshold;
  };
}

/** Runs `fn` with `patch` applied and restores the Settings after it (even if it throws). */
export function withPlanckSettings<T>(patch: PlanckSettingsPatch, fn: () => T): T {
  const restore = overridePlanckSettings(patch);
  try {
    return fn();
  } finally {
    restore();
  }
}

/** Box2D's defaults for the values above (planck 1.4), for the page's "what the engine uses". */
export const PLANCK_DEFAULTS = { maxTranslation: 2, velocityThreshold: 1 } as const;

/** A world with no gravity. */
export function createPlanckWorld(): World {
  return new World({ gravity: { x: 0, y: 0 } });
}

export type SurfaceOptions = Readonly<{ restitution: number }>;

/** A segment on a body (static ground or a kinematic one): a true Box2D edge, no friction. */
export function addEdge(body: Body, u: PlanckUnits, wall: Segment, o: SurfaceOptions): void {
  body.createFixture(new Edge(toWorld(u, wall.a), toWorld(u, wall.b)), {
    friction: 0,
    restitution: o.restitution,
  });
}

/** An axis-aligned box on a body, given in scene coordinates relative to `origin`. */
export function addBox(
  body: Body,
  u: PlanckUnits,
  box: Aabb,
  o: SurfaceOptions & Readonly<{ origin?: Vec2; density?: number }>,
): void {
  const origin = o.origin ?? { x: 0, y: 0 };
  body.createFixture(
    new Box(
      ((box.max.x - box.min.x) / 2) * u.scale,
      ((box.max.y - box.min.y) / 2) * u.scale,
      toWorld(u, {
        x: (box.min.x + box.max.x) / 2 - origin.x,
        y: (box.min.y + box.max.y) / 2 - origin.y,
      }),
    ),
    { friction: 0, restitution: o.restitution, density: o.density ?? 1 },
  );
}

/** A dynamic ball: density 1, no friction, fixed rotation, never asleep, no damping. */
export function addBall(
  world: World,
  u: PlanckUnits,
  ball: Ball,
  o: SurfaceOptions & Readonly<{ bullet: boolean }>,
): Body {
  const body = world.createBody({
    type: 'dynamic',
    position: toWorld(u, ball.position),
    linearVelocity: toWorld(u, ball.velocity),
    fixedRotation: true,
    bullet: o.bullet,
    allowSleep: false,
    linearDamping: 0,
    angularDamping: 0,
  });
  body.createFixture(new Circle(ball.radius * u.scale), {
    density: 1,
    friction: 0,
    restitution: o.restitution,
  });
  return body;
}

/** A body's position and velocity in scene units. */
export function readBody(u: PlanckUnits, body: Body): { position: Vec2; velocity: Vec2 } {
  return {
    position: fromWorld(u, body.getPosition()),
    velocity: fromWorld(u, body.getLinearVelocity()),
  };
}

/** Puts a body at a position with a velocity (scene units), waking it. */
export function placeBody(u: PlanckUnits, body: Body, position: Vec2, velocity: Vec2): void {
  body.setTransform(toWorld(u, position), 0);
  body.setLinearVelocity(toWorld(u, velocity));
  body.setAwake(true);
}

/**
 * Records, during each step, where each of `bodies` is at every contact update: Box2D calls
 * pre-solve at the start of a step and again after moving a body back to a time of impact, so a
 * step with several bounces becomes the polyline through those points. (post-solve is not used:
 * after the discrete phase it can report a position the time-of-impact phase then takes back.)
 * `begin()` starts a new step's paths; `paths()` returns them, in scene units.
 */
export function recordContactPaths(world: World, u: PlanckUnits, bodies: readonly Body[]) {
  const index = new Map<Body, number>(bodies.map((b, i) => [b, i]));
  let paths: Vec2[][] = bodies.map(() => []);
  world.on('pre-solve', (contact: PlanckContact) => {
    for (const body of [contact.getFixtureA().getBody(), contact.getFixtureB().getBody()]) {
      const i = index.get(body);
      if (i !== undefined) paths[i]!.push(fromWorld(u, body.getPosition()));
    }
  });
  return {
    begin(): void {
      paths = bodies.map(() => []);
    },
    paths(): Vec2[][] {
      return paths;
    },
  };
}

/** One touching contact as Box2D holds it after a step, seen from `body`. */
export type EngineContact = Readonly<{
  /** The other body. */
  other: Body;
  /** Box2D's world manifold points (1 for a circle), in scene units. */
  points: readonly Vec2[];
  /** Box2D's manifold normal turned to point from the other body toward `body`. */
  normal: Vec2;
}>;

/**
 * The touching contacts of `body` after a step, with the engine's own manifold points and
 * normal (getWorldManifold: the normal runs from fixture A to B; flipped when `body` is A).
 */
export function touchingContacts(u: PlanckUnits, body: Body): EngineContact[] {
  const out: EngineContact[] = [];
  for (let ce = body.getContactList(); ce; ce = ce.next ?? null) {
    const c = ce.contact;
    if (!c || !c.isTouching()) continue;
    const wm = c.getWorldManifold(null);
    if (!wm) continue;
    const count = c.getManifold().pointCount;
    const isA = c.getFixtureA().getBody() === body;
    const sign = isA ? -1 : 1;
    out.push({
      other: ce.other!,
      points: wm.points.slice(0, count).map((p) => fromWorld(u, p)),
      normal: { x: sign * wm.normal.x, y: sign * wm.normal.y },
    });
  }
  return out;
}

/**
 * planck behind the engines' seam (adapter.ts), for the lab and the bench: Box2D's defaults
 * (8 velocity and 3 position iterations, velocityThreshold 1 m/s, linearSlop 0.005 m, continuous
 * collision against static bodies always) except maxTranslation, its speed clamp (2 m per step),
 * which a world lifts to `maxTranslation` while it lives so a ball keeps the scene's speed.
 */
export function planckEngine(scale: number, maxTranslation = 1e6): EngineAdapter {
  const u: PlanckUnits = { scale };
  return {
    id: 'planck',
    label: 'planck.js 1.4.2 (Box2D 2.4 in JavaScript)',
    scale,
    settings: (continuous) => [
      `${scale} m per radius`,
      '8 velocity, 3 position iterations',
      'velocityThreshold 1 m/s',
      `maxTranslation lifted to ${maxTranslation} m per step`,
      continuous ? 'every ball a bullet' : 'continuous against static bodies only',
    ],
    createWorld(options = {}): EngineWorld {
      const restore = overridePlanckSettings({ maxTranslation });
      const world = createPlanckWorld();
      const ground = world.createBody();
      const bodies: Body[] = [];
      let recorder: ReturnType<typeof recordContactPaths> | null = null;
      return {
        addSegment: (wall, restitution) => addEdge(ground, u, wall, { restitution }),
        addBox: (box, restitution) => addBox(ground, u, box, { restitution }),
        addBall(ball, o) {
          bodies.push(
            addBall(world, u, ball, { bullet: o.continuous, restitution: o.restitution }),
          );
          return bodies.length - 1;
        },
        step(dt) {
          // The recorder needs the final body list: it starts on the first step.
          if (options.recordPaths) recorder ??= recordContactPaths(world, u, bodies);
          recorder?.begin();
          world.step(dt);
        },
        ball: (i) => readBody(u, bodies[i]!),
        paths: () => recorder?.paths() ?? null,
        dispose: restore,
      };
    },
  };
}
