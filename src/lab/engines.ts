/**
 * The real engines on the lab's scenes, configured to match: the same sizes and speeds (scaled to
 * each engine's preferred units), restitution 1 (or the scene's), no friction, no air drag, no
 * gravity, no sleeping, no rotation.
 *
 * - matter-js 0.20: 1 radius = 20 px (its tolerances, such as slop 0.05, are tuned for pixels);
 *   velocities are in px per 1000/60 ms, so v_matter = v·20/60. Walls are rectangles: a table
 *   wall extends outward by its thickness; a zero-thickness ("paper") wall becomes a 0.02-radius
 *   slab, since matter has no segments. Circles are its default polygons (20 sides at 20 px).
 *   Its warning about steps over 16.667 ms is silenced (logLevel 0) and stated here instead.
 * - planck.js 1.4 (Box2D 2.4): 1 radius = 0.5 m. Walls are Edge shapes (true segments), boxes
 *   Box shapes. Settings.maxTranslation (default 2 m per step, a speed clamp of 4 radii per step)
 *   is raised to 1e6 m for the run so the ball keeps the scene's speed; it is restored on dispose.
 *   Everything else is the default: velocityThreshold 1 m/s (2 radii/s, below every lab speed),
 *   8 velocity and 3 position iterations, continuous collision against static bodies.
 */
import Matter from 'matter-js';
import { Box, Circle, Edge, Settings, World, type Body as PlanckBody, type Contact } from 'planck';
import type { Ball, Vec2 } from '../physics/index';
import type { Simulation, SimulationOptions } from './simulation';
import type { LabScene, Solid } from './scenes';

const MATTER_SCALE = 20;
const MATTER_BASE_MS = 1000 / 60;
const MATTER_PAPER = 0.02;

/** A rectangle body for a solid: the wall's slab on its right (outside a CCW table), or the box. */
function matterSolid(solid: Solid): Matter.Body {
  const opts = {
    isStatic: true,
    restitution: 1,
    friction: 0,
    frictionStatic: 0,
    frictionAir: 0,
  };
  const s = MATTER_SCALE;
  if (solid.kind === 'box') {
    const { min, max } = solid.box;
    return Matter.Bodies.rectangle(
      ((min.x + max.x) / 2) * s,
      ((min.y + max.y) / 2) * s,
      (max.x - min.x) * s,
      (max.y - min.y) * s,
      opts,
    );
  }
  const { a, b } = solid.wall;
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const len = Math.hypot(dx, dy);
  // Right-hand normal of a→b: (dy, −dx)/len. A thick wall's slab lies on that side and is
  // lengthened by the thickness at both ends so table corners close; a paper wall is centred.
  const th = solid.thickness > 0 ? solid.thickness : MATTER_PAPER;
  const off = solid.thickness > 0 ? th / 2 : 0;
  const cx = (a.x + b.x) / 2 + (dy / len) * off;
  const cy = (a.y + b.y) / 2 - (dx / len) * off;
  const extra = solid.thickness > 0 ? 2 * th : 0;
  return Matter.Bodies.rectangle(cx * s, cy * s, (len + extra) * s, th * s, {
    ...opts,
    angle: Math.atan2(dy, dx),
  });
}

/** matter-js on the scene, with `updates` engine updates of dt / updates per step. */
export function createMatterSimulation(scene: LabScene, updates: number): Simulation {
  (Matter.Common as unknown as { logLevel: number }).logLevel = 0;
  const engine = Matter.Engine.create({
    gravity: { x: 0, y: 0, scale: 0 },
    enableSleeping: false,
  });
  const s = MATTER_SCALE;
  const bodies = scene.balls.map((b) => {
    const body = Matter.Bodies.circle(b.position.x * s, b.position.y * s, b.radius * s, {
      restitution: scene.ballRestitution,
      friction: 0,
      frictionStatic: 0,
      frictionAir: 0,
      inertia: Infinity,
    });
    return body;
  });
  const statics = scene.solids.map(matterSolid);
  for (const st of statics) st.restitution = scene.wallRestitution;
  Matter.Composite.add(engine.world, [...statics, ...bodies]);
  scene.balls.forEach((b, i) => {
    const body = bodies[i]!;
    Matter.Body.setVelocity(body, {
      x: (b.velocity.x * s * MATTER_BASE_MS) / 1000,
      y: (b.velocity.y * s * MATTER_BASE_MS) / 1000,
    });
  });
  const radii = scene.balls.map((b) => b.radius);
  return {
    step(dt) {
      const h = (dt * 1000) / updates;
      for (let k = 0; k < updates; k++) Matter.Engine.update(engine, h);
    },
    balls(): Ball[] {
      return bodies.map((body, i) => {
        const v = Matter.Body.getVelocity(body);
        return {
          position: { x: body.position.x / s, y: body.position.y / s },
          velocity: {
            x: (v.x * 1000) / (MATTER_BASE_MS * s),
            y: (v.y * 1000) / (MATTER_BASE_MS * s),
          },
          radius: radii[i]!,
        };
      });
    },
    paths: () => null,
    stats: () => ({}),
    dispose() {
      Matter.Engine.clear(engine);
    },
  };
}

const PLANCK_SCALE = 0.5;

/** planck.js on the scene; `bullet` marks every ball as a bullet. */
export function createPlanckSimulation(
  scene: LabScene,
  bullet: boolean,
  options: SimulationOptions = {},
): Simulation {
  const savedMaxTranslation = Settings.maxTranslation;
  Settings.maxTranslation = 1e6;
  const s = PLANCK_SCALE;
  const world = new World({ gravity: { x: 0, y: 0 } });
  const ground = world.createBody();
  for (const solid of scene.solids) {
    if (solid.kind === 'wall') {
      const { a, b } = solid.wall;
      ground.createFixture(new Edge({ x: a.x * s, y: a.y * s }, { x: b.x * s, y: b.y * s }), {
        friction: 0,
        restitution: scene.wallRestitution,
      });
    } else {
      const { min, max } = solid.box;
      ground.createFixture(
        new Box(((max.x - min.x) / 2) * s, ((max.y - min.y) / 2) * s, {
          x: ((min.x + max.x) / 2) * s,
          y: ((min.y + max.y) / 2) * s,
        }),
        { friction: 0, restitution: scene.wallRestitution },
      );
    }
  }
  const bodies: PlanckBody[] = scene.balls.map((b) => {
    const body = world.createBody({
      type: 'dynamic',
      position: { x: b.position.x * s, y: b.position.y * s },
      linearVelocity: { x: b.velocity.x * s, y: b.velocity.y * s },
      fixedRotation: true,
      bullet,
      allowSleep: false,
      linearDamping: 0,
      angularDamping: 0,
    });
    body.createFixture(new Circle(b.radius * s), {
      density: 1,
      friction: 0,
      restitution: scene.ballRestitution,
    });
    return body;
  });
  const radii = scene.balls.map((b) => b.radius);
  // With recordPaths, each ball's position at every contact update: Box2D calls pre-solve at the
  // start of a step and again after moving a body back to a time of impact, so a step with
  // several bounces becomes the polyline through those points. (post-solve is not used: after
  // the discrete phase it can report a position the time-of-impact phase then takes back.)
  let paths: Vec2[][] | null = null;
  if (options.recordPaths) {
    const index = new Map<PlanckBody, number>(bodies.map((b, i) => [b, i]));
    const record = (contact: Contact) => {
      for (const body of [contact.getFixtureA().getBody(), contact.getFixtureB().getBody()]) {
        const i = index.get(body);
        if (i === undefined || paths === null) continue;
        const p = body.getPosition();
        paths[i]!.push({ x: p.x / s, y: p.y / s });
      }
    };
    world.on('pre-solve', record);
  }
  return {
    step(dt) {
      if (options.recordPaths) paths = bodies.map(() => []);
      world.step(dt);
    },
    balls(): Ball[] {
      return bodies.map((body, i) => {
        const p = body.getPosition();
        const v = body.getLinearVelocity();
        return {
          position: { x: p.x / s, y: p.y / s },
          velocity: { x: v.x / s, y: v.y / s },
          radius: radii[i]!,
        };
      });
    },
    paths: () => paths,
    stats: () => ({}),
    dispose() {
      Settings.maxTranslation = savedMaxTranslation;
    },
  };
}
