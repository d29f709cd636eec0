/**
 * `npm run bench -- --world [--against PATH] [--ns 100,1000,5000] [--repeats N]`: the lab's
 * multi-ball `swept` (createBallWorld) on the gas family (src/lab/scaling.ts's gasScene, dt 1/60,
 * 5 s for n ≤ 100 and 1 s above), contacts per CPU-second (process.cpuUsage around the steps
 * only, garbage collection included).
 *
 * `--against PATH` loads another checkout's src/lab/methods.ts (e.g. a `git archive` of main in
 * /tmp/main, with node_modules linked) and runs it in the same process, alternating with ours
 * case by case (which goes first swaps every repeat), so the two share the load; each side keeps
 * its fastest repeat. Both are stepped on the same scene, and the final balls are compared to
 * the bit (`same bits`), so a speed-up that changed a result shows. Prints a Markdown table.
 */
import { loadavg } from 'node:os';
import { loadAgainst } from './benchAgainst';
import { methodSpec as ourSpec } from '../src/lab/methods';
import { GAS_DT, gasScene } from '../src/lab/scaling';
import type { LabScene } from '../src/lab/scenes';
import type { Simulation } from '../src/lab/simulation';
import { clockOf } from './benchJobs';

/** The part of src/lab/methods.ts the bench needs (so an older checkout's module fits). */
type MethodsModule = Readonly<{
  methodSpec: (name: 'swept') => { create: (scene: LabScene) => Simulation };
}>;

export type WorldRow = Readonly<{
  label: string;
  n: number;
  steps: number;
  contacts: number;
  /** Fastest repeat, CPU ms, and contacts per CPU-second from it. */
  cpuMs: number;
  eventsPerCpuSecond: number;
  /** The final balls, as text (JSON's shortest round trip names every double exactly). */
  finalState: string;
}>;

export type WorldReport = Readonly<{
  load: number[];
  loadAfter: number[];
  repeats: number;
  rows: WorldRow[];
}>;

const cpu = clockOf('cpu');

function runOnce(spec: MethodsModule, scene: LabScene, steps: number) {
  const sim = spec.methodSpec('swept').create(scene);
  try {
    const t0 = cpu();
    for (let k = 0; k < steps; k++) sim.step(GAS_DT);
    const ms = cpu() - t0;
    const contacts = sim.stats().contacts ?? 0;
    return { ms, contacts, finalState: JSON.stringify(sim.balls()) };
  } finally {
    sim.dispose();
  }
}

/** Times each module on each n, alternating (see the module comment). */
export function timeWorld(
  modules: readonly { label: string; spec: MethodsModule }[],
  ns: readonly number[],
  repeats: number,
): WorldReport {
  const load = loadavg();
  const rows: WorldRow[] = [];
  for (const n of ns) {
    const scene = gasScene(n, 1);
    const steps = Math.round(scene.duration / GAS_DT);
    const best = modules.map(() => ({ ms: Infinity, contacts: 0, finalState: '' }));
    for (let r = 0; r < repeats; r++) {
      for (let k = 0; k < modules.length; k++) {
        const m = (k + r) % modules.length;
        const run = runOnce(modules[m]!.spec, scene, steps);
        if (run.ms < best[m]!.ms) best[m] = run;
      }
    }
    modules.forEach((m, k) => {
      const b = best[k]!;
      rows.push({
        label: m.label,
        n,
        steps,
        contacts: b.contacts,
        cpuMs: b.ms,
        eventsPerCpuSecond: b.ms > 0 ? b.contacts / (b.ms / 1000) : NaN,
        finalState: b.finalState,
      });
    });
  }
  return { load, loadAfter: loadavg(), repeats, rows };
}

const g = (x: number) => (Number.isFinite(x) ? x.toPrecision(3) : String(x));

/** The report as a Markdown table, with each row's ratio to the first module's. */
export function worldTable(report: WorldReport): string {
  const load = (l: number[]) => l.map((x) => x.toFixed(1)).join(', ');
  const lines = [
    `Multi-ball swept on the gas (createBallWorld through the lab's method), contacts per CPU-second, ` +
      `fastest of ${report.repeats} alternating repeats; load average ${load(report.load)} before, ` +
      `${load(report.loadAfter)} after.`,
    '',
    '| n | solver | steps | contacts | CPU ms | contacts per CPU-s | vs first | same bits |',
    '| ---: | --- | ---: | ---: | ---: | ---: | ---: | --- |',
  ];
  for (const row of report.rows) {
    const first = report.rows.find((r) => r.n === row.n)!;
    lines.push(
      `| ${row.n} | ${row.label} | ${row.steps} | ${row.contacts} | ${g(row.cpuMs)} | ` +
        `${g(row.eventsPerCpuSecond)} | ${g(row.eventsPerCpuSecond / first.eventsPerCpuSecond)}× | ` +
        `${row === first ? '—' : row.finalState === first.finalState ? 'yes' : 'NO'} |`,
    );
  }
  return lines.join('\n');
}

export async function runWorld(options: {
  against: string | null;
  ns: readonly number[] | null;
  repeats: number;
}): Promise<WorldReport> {
  const modules: { label: string; spec: MethodsModule }[] = [
    { label: 'this branch', spec: { methodSpec: ourSpec } as MethodsModule },
  ];
  if (options.against !== null) {
    modules.push({
      label: `--against`,
      spec: await loadAgainst<MethodsModule>(options.against, ['methodSpec']),
    });
  }
  return timeWorld(modules, options.ns ?? [100, 1000, 5000], options.repeats);
}
