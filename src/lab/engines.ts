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
 * - planck.js 1.4 (Box2D 2.4), Rapier 0.21 and Box2D 2.4.1 (box2d-wasm) through the engines'
 *   one seam (src/sim/engines/adapter.ts; each engine's settings are stated in its own file
 *   there): 1 radius = 0.5 m, walls as true segments, boxes as boxes. planck's speed clamp
 *   (Settings.maxTranslation, 2 m = 4 radii per step) is raised to 1e6 m for a run so the ball
 *   keeps the scene's speed and restored on dispose; box2d-wasm's is compiled in and stays.
 *   Rapier and Box2D are WebAssembly, loaded on demand (src/lab/engineLoad.ts).
 */
import Matter from 'matter-js';
import type { Ball } from '../physics/index';
import { LAB_METRES_PER_RADIUS, type EngineAdapter } from '../sim/engines/adapter';
import { planckEngine } from '../sim/engines/planck';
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

/** planck at the lab's scale (1 radius = 0.5 m), its speed clamp lifted for each run. */
export const PLANCK_LAB = planckEngine(LAB_METRES_PER_RADIUS);

/**
 * An engine behind the seam (src/sim/engines/adapter.ts) on the scene: its walls as segments,
 * its boxes as boxes, its balls with the scene's restitutions; `continuous` is the engine's
 * bullet / CCD flag on every ball. If building the world throws, the world is disposed (so a
 * global setting it changed is put back) and the error goes on.
 */
export function createEngineSimulation(
  engine: EngineAdapter,
  scene: LabScene,
  continuous: boolean,
  options: SimulationOptions = {},
): Simulation {
  const world = engine.createWorld({ recordPaths: options.recordPaths === true });
  try {
    for (const solid of scene.solids) {
      if (solid.kind === 'wall') world.addSegment(solid.wall, scene.wallRestitution);
      else world.addBox(solid.box, scene.wallRestitution);
    }
    for (const b of scene.balls) {
      world.addBall(b, { continuous, restitution: scene.ballRestitution });
    }
  } catch (err) {
    world.dispose();
    throw err;
  }
  const radii = scene.balls.map((b) => b.radius);
  return {
    step: (dt) => world.step(dt),
    balls: (): Ball[] => radii.map((radius, i) => ({ ...world.ball(i), radius })),
    paths: () => world.paths(),
    stats: () => ({}),
    dispose: () => world.dispose(),
  };
}
