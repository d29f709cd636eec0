/**
 * Rapier (@dimforge/rapier2d-compat 0.21.0, Rust compiled to WebAssembly) behind the engines'
 * seam (adapter.ts). The compat build carries its wasm inlined as base64, so `loadRapier` needs
 * no fetch and runs alike in Node (the bench) and in the lab's worker, whose guard forbids the
 * network (src/lab/workerGuard.ts).
 *
 * Settings: Rapier's defaults (4 solver iterations with 1 internal PGS iteration, allowed linear
 * error 0.001 m, prediction distance 0.002 m, lengthUnit 1: its tolerances are in metres, so
 * they are 0.002 and 0.004 radii at 0.5 m per radius); the step is `world.timestep = dt`.
 * Restitution as given with the Max combine rule (Rapier's default is Average; Max is Box2D's,
 * and with equal coefficients they agree), friction 0 with the Min rule, no sleeping, rotations
 * locked. Rapier leaves continuous collision off unless a body asks: `continuous` enables its
 * CCD on the ball (against everything, moving bodies too). Walls are Rapier's segment colliders
 * on one fixed body, boxes its cuboids.
 *
 * Importing this module loads the whole engine (3.4 MB of JavaScript): import it on demand only.
 */
import RAPIER from '@dimforge/rapier2d-compat';
import type { EngineAdapter, EngineWorld } from './adapter';

let ready: Promise<void> | null = null;

/** Compiles and starts Rapier's wasm (once per thread), then returns the engine. */
export async function loadRapier(scale: number): Promise<EngineAdapter> {
  ready ??= RAPIER.init();
  await ready;
  return rapierEngine(scale);
}

function rapierEngine(scale: number): EngineAdapter {
  const { CoefficientCombineRule: Rule } = RAPIER;
  return {
    id: 'rapier',
    label: `Rapier ${RAPIER.version()} (@dimforge/rapier2d-compat)`,
    scale,
    settings: (continuous) => [
      `${scale} m per radius`,
      '4 solver iterations (1 internal PGS), its defaults',
      'restitution combine rule Max, friction 0 (Min)',
      continuous ? 'CCD on every ball' : 'no CCD (its default)',
    ],
    createWorld(): EngineWorld {
      const world = new RAPIER.World({ x: 0, y: 0 });
      const ground = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
      const surface = (desc: RAPIER.ColliderDesc, restitution: number) =>
        desc
          .setRestitution(restitution)
          .setRestitutionCombineRule(Rule.Max)
          .setFriction(0)
          .setFrictionCombineRule(Rule.Min);
      const bodies: RAPIER.RigidBody[] = [];
      return {
        addSegment(wall, e) {
          const a = { x: wall.a.x * scale, y: wall.a.y * scale };
          const b = { x: wall.b.x * scale, y: wall.b.y * scale };
          world.createCollider(surface(RAPIER.ColliderDesc.segment(a, b), e), ground);
        },
        addBox(box, e) {
          const desc = RAPIER.ColliderDesc.cuboid(
            ((box.max.x - box.min.x) / 2) * scale,
            ((box.max.y - box.min.y) / 2) * scale,
          ).setTranslation(
            ((box.min.x + box.max.x) / 2) * scale,
            ((box.min.y + box.max.y) / 2) * scale,
          );
          world.createCollider(surface(desc, e), ground);
        },
        addBall(ball, o) {
          const body = world.createRigidBody(
            RAPIER.RigidBodyDesc.dynamic()
              .setTranslation(ball.position.x * scale, ball.position.y * scale)
              .setLinvel(ball.velocity.x * scale, ball.velocity.y * scale)
              .setCanSleep(false)
              .setLinearDamping(0)
              .lockRotations()
              .setCcdEnabled(o.continuous),
          );
          world.createCollider(
            surface(RAPIER.ColliderDesc.ball(ball.radius * scale).setDensity(1), o.restitution),
            body,
          );
          bodies.push(body);
          return bodies.length - 1;
        },
        step(dt) {
          world.timestep = dt;
          world.step();
        },
        ball(i) {
          const body = bodies[i]!;
          const p = body.translation();
          const v = body.linvel();
          return {
            position: { x: p.x / scale, y: p.y / scale },
            velocity: { x: v.x / scale, y: v.y / scale },
          };
        },
        paths: () => null,
        dispose: () => world.free(),
      };
    },
  };
}
