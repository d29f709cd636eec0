/**
 * `npx tsx scripts/truth-errors.ts`: the table of docs/lab.md's "Error against the truth". Per
 * scene and speed (dt = 1/60, the full 2 s): the case's sensitivity (a 1e-12 r nudge, solved in
 * doubles), how long the truth is trusted, how far exact event arithmetic in doubles (the fast
 * reference) drifts from the truth over that span (the round-off floor), and each listed
 * method's max position error against the truth, in radii, as the lab measures it (runGrid).
 * ‡ marks an error within 10× of the floor: there round-off, not the method, sets the error.
 */
import { performance } from 'node:perf_hooks';
import { truthReference } from '../src/lab/reference';
import { runGrid } from '../src/lab/run';
import { buildScene, SCENE_IDS } from '../src/lab/scenes';
import type { MethodName } from '../src/lab/names';

const methods: MethodName[] = [
  'swept',
  'auto',
  'substep-16',
  'discrete',
  'matter-js-substep',
  'planck-bullet',
];
const speeds = [30, 600, 3000, 60000];
const fmt = (x: number) => (!Number.isFinite(x) ? String(x) : x === 0 ? '0' : x.toExponential(0));
const out = [
  `| scene | speed r/s | sensitivity | truth trusted to s | floor (doubles) | ${methods.join(' | ')} |`,
  `|---|---:|---:|---:|---:|${methods.map(() => '---:').join('|')}|`,
];
async function main(): Promise<void> {
  const t0 = performance.now();
  for (const scene of SCENE_IDS) {
    for (const speed of speeds) {
      const s = buildScene(scene, speed);
      const truth = truthReference(s);
      const fast = truth.fast!;
      let floor = 0;
      const until = truth.validUntil ?? s.duration;
      for (let k = 0; k <= 240 * s.duration; k++) {
        const t = k / 240;
        if (t > until) break;
        const a = truth.sample(t);
        const b = fast.sample(t);
        for (let i = 0; i < a.length; i++) {
          const d = Math.hypot(
            a[i]!.position.x - b[i]!.position.x,
            a[i]!.position.y - b[i]!.position.y,
          );
          if (d > floor) floor = d;
        }
      }
      const { rows } = await runGrid(
        { scenes: [scene], methods, speeds: [speed], dts: [1 / 60], repeats: 1, minRepeatMs: 0 },
        { now: () => performance.now() },
      );
      const errs = methods.map((m) => {
        const e = rows.find((r) => r.method === m)?.positionError ?? NaN;
        return fmt(e) + (e <= 10 * floor ? ' ‡' : '');
      });
      out.push(
        `| ${scene} | ${speed} | ${fmt(rows[0]!.sensitivity)} | ${until.toFixed(3)} | ${fmt(floor)} | ${errs.join(' | ')} |`,
      );
      console.error(out[out.length - 1], `${((performance.now() - t0) / 1000).toFixed(0)} s`);
    }
  }
  console.log(out.join('\n'));
}
void main();
