/**
 * Box2D 2.4.1 itself (box2d-wasm 7.0.0: the C++ compiled to WebAssembly) behind the engines'
 * seam (adapter.ts). `box2dEngine` takes the started module; loading it differs by host, so it
 * lives beside this file (box2dWasm.ts for the browser) and in scripts/ (Node: the UMD build,
 * its .wasm read from disk and passed as `wasmBinary`).
 *
 * Settings: Box2D's testbed values, 8 velocity and 3 position iterations per step; everything
 * else its compiled-in defaults, which unlike planck's cannot be changed from JavaScript:
 * b2_maxTranslation 2 m per step (a speed clamp: at 0.5 m per radius and dt 1/60, 240 radii per
 * second; a faster ball is slowed to it, which the lab reports as an energy failure),
 * b2_linearSlop 0.005 m, restitution threshold 1 m/s per fixture (a contact closing slower than
 * that is inelastic), continuous collision against static bodies always and between moving
 * ones for bullets. Walls are two-sided b2EdgeShapes, boxes b2PolygonShapes; balls are circles of
 * density 1 with fixed rotation, no sleep, no damping.
 *
 * Memory: every definition and shape made here is destroyed once copied into the world; the
 * world (and with it every body and fixture) on dispose.
 */
import type Box2DFactory from 'box2d-wasm';
import type { EngineAdapter, EngineWorld } from './adapter';

/** The started Box2D module (box2d-wasm's factory resolves to it). */
export type Box2DModule = Awaited<ReturnType<typeof Box2DFactory>>;

const VELOCITY_ITERATIONS = 8;
const POSITION_ITERATIONS = 3;

export function box2dEngine(B: Box2DModule, scale: number): EngineAdapter {
  const vec = (x: number, y: number) => new B.b2Vec2(x * scale, y * scale);
  return {
    id: 'box2d',
    label: 'Box2D 2.4.1 (box2d-wasm 7.0.0)',
    scale,
    settings: (continuous) => [
      `${scale} m per radius`,
      `${VELOCITY_ITERATIONS} velocity, ${POSITION_ITERATIONS} position iterations`,
      'restitution threshold 1 m/s, maxTranslation 2 m per step (compiled in)',
      continuous ? 'every ball a bullet' : 'continuous against static bodies only',
    ],
    createWorld(): EngineWorld {
      const gravity = new B.b2Vec2(0, 0);
      const world = new B.b2World(gravity);
      B.destroy(gravity);
      const groundDef = new B.b2BodyDef();
      const ground = world.CreateBody(groundDef);
      B.destroy(groundDef);
      /** Adds `shape` to `body` with no friction and restitution `e`, then frees the shape. */
      const fixture = (body: Box2D.b2Body, shape: Box2D.b2Shape, e: number, density = 0) => {
        const def = new B.b2FixtureDef();
        def.set_shape(shape);
        def.set_friction(0);
        def.set_restitution(e);
        def.set_density(density);
        body.CreateFixture(def);
        B.destroy(def);
        B.destroy(shape);
      };
      const bodies: Box2D.b2Body[] = [];
      return {
        addSegment(wall, e) {
          const shape = new B.b2EdgeShape();
          const a = vec(wall.a.x, wall.a.y);
          const b = vec(wall.b.x, wall.b.y);
          shape.SetTwoSided(a, b);
          B.destroy(a);
          B.destroy(b);
          fixture(ground, shape, e);
        },
        addBox(box, e) {
          const shape = new B.b2PolygonShape();
          const centre = vec((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2);
          shape.SetAsBox(
            ((box.max.x - box.min.x) / 2) * scale,
            ((box.max.y - box.min.y) / 2) * scale,
            centre,
            0,
          );
          B.destroy(centre);
          fixture(ground, shape, e);
        },
        addBall(ball, o) {
          const def = new B.b2BodyDef();
          const p = vec(ball.position.x, ball.position.y);
          const v = vec(ball.velocity.x, ball.velocity.y);
          def.set_type(B.b2_dynamicBody);
          def.set_position(p);
          def.set_linearVelocity(v);
          def.set_fixedRotation(true);
          def.set_bullet(o.continuous);
          def.set_allowSleep(false);
          def.set_linearDamping(0);
          const body = world.CreateBody(def);
          B.destroy(def);
          B.destroy(p);
          B.destroy(v);
          const shape = new B.b2CircleShape();
          shape.set_m_radius(ball.radius * scale);
          fixture(body, shape, o.restitution, 1);
          bodies.push(body);
          return bodies.length - 1;
        },
        step(dt) {
          world.Step(dt, VELOCITY_ITERATIONS, POSITION_ITERATIONS);
        },
        ball(i) {
          const body = bodies[i]!;
          const p = body.GetPosition();
          const v = body.GetLinearVelocity();
          return {
            position: { x: p.get_x() / scale, y: p.get_y() / scale },
            velocity: { x: v.get_x() / scale, y: v.get_y() / scale },
          };
        },
        paths: () => null,
        dispose: () => B.destroy(world),
      };
    },
  };
}
