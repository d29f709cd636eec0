/**
 * `npx tsx scripts/truth-report.ts [--quick]`: the truth (src/lab/truth) for every lab scene and
 * speed of the full grid: its contacts, how long it is trusted (validUntil, from the 40- vs
 * 24-digit check), its cost, and how far the fast double-precision reference (solveReference)
 * drifts from it: the round-off floor of an exact-event method in doubles. docs/lab.md's "Error
 * against the truth" quotes this table.
 */
import { performance } from 'node:perf_hooks';
import { FULL_PLAN, QUICK_PLAN } from '../src/lab/plans';
import { solveReference, truthReference } from '../src/lab/reference';
import { buildScene } from '../src/lab/scenes';

const quick = process.argv.includes('--quick');
const plan = quick ? QUICK_PLAN : FULL_PLAN;
const rows: string[] = [
  'scene         speed  contacts  trusted-until/s  truth-ms  double-ref-error/r  sensitivity',
];
let total = 0;
for (const id of plan.scenes) {
  for (const speed of plan.speeds) {
    const built = buildScene(id, speed);
    const scene = { ...built, duration: built.duration * (plan.durationScale ?? 1) };
    const t0 = performance.now();
    const truth = truthReference(scene);
    const ms = performance.now() - t0;
    total += ms;
    const fast = truth.fast ?? solveReference(scene);
    const nudged = solveReference({
      ...scene,
      balls: scene.balls.map((b, i) =>
        i === 0 ? { ...b, position: { x: b.position.x + 1e-12, y: b.position.y } } : b,
      ),
    });
    let err = 0;
    let sens = 0;
    const steps = Math.round(scene.duration * 240);
    for (let k = 0; k <= steps; k++) {
      const t = k / 240;
      const a = truth.sample(t);
      const b = fast.sample(t);
      const c = nudged.sample(t);
      for (let i = 0; i < a.length; i++) {
        const d = Math.hypot(
          a[i]!.position.x - b[i]!.position.x,
          a[i]!.position.y - b[i]!.position.y,
        );
        if (d > err) err = d;
        const s = Math.hypot(
          c[i]!.position.x - b[i]!.position.x,
          c[i]!.position.y - b[i]!.position.y,
        );
        if (s > sens) sens = s;
      }
    }
    rows.push(
      `${id.padEnd(13)} ${String(speed).padStart(5)}  ${String(fast.bounces).padStart(8)}  ${(truth.validUntil ?? NaN).toFixed(3).padStart(15)}  ${ms.toFixed(0).padStart(8)}  ${err.toExponential(1).padStart(18)}  ${(sens / 1e-12).toExponential(1).padStart(11)}`,
    );
    console.log(rows[rows.length - 1]);
  }
}
console.log(`truth total ${(total / 1000).toFixed(1)} s`);
