/**
 * `npm run bench -- --gas`: the gas table of issue 22, every engine side by side in one run.
 *
 * Each case is a gas (src/lab/scaling.ts gasScene: discs of radius 1, e = 1, speeds 5–15 r/s,
 * in a box at the case's area fraction), stepped at dt 1/60 by each method through the lab's own
 * methods (Ricochet's world is the lab's multi-ball `swept`, createBallWorld; the engines go
 * through src/lab/engines.ts with their stated settings). One run of a method on a case: a new
 * world, `warmup` simulated seconds untimed (on this size: the JIT, the engine's caches and its
 * broad phase all warm on the scene that is timed), then `seconds` timed in this process's CPU
 * time (process.cpuUsage, garbage collection included). The methods take turns within each
 * repeat, in an order that rotates every repeat, so a burst of load falls on all of them; each
 * keeps its min and median over the repeats. Before the repeats of a case, every method runs it
 * untimed until it has had WARM_CPU_MS of CPU (a warm-up on that size: the first repeats of the
 * first case are not the ones that pay for compiling). The methods share one heap, so a span can
 * pay for garbage the previous JavaScript method left; forcing a full collection before each
 * span was tried and made the JavaScript methods slower (V8 shrinks its young generation after
 * a full GC and scavenges more often), so it is not done.
 *
 * What each gets wrong, from the same runs: the deepest overlap (ball–ball or ball–wall, in
 * radii; ≤ 0 is none), sampled every `SAMPLE_EVERY` steps and at the end outside the timed
 * span, and the energy drift |E_end − E_0| / E_0 over the whole run (exactly 0 for e = 1 hard
 * discs). Ricochet's world also counts its contacts, so the table gives collisions per
 * CPU-second, and bytes allocated per collision in the timed spans (allocatedBy: the used heap's
 * growth plus what each GC freed; for the engines only their JavaScript side).
 *
 * `--against PATH` adds another checkout's `swept` (its src/lab/methods.ts, e.g. main as a
 * `git worktree add --detach` with node_modules linked) as one more column, interleaved with
 * the rest, so a change to the core is measured side by side under the same load.
 */
import { cpus, loadavg } from 'node:os';
import { kineticEnergy } from '../src/lab/reference';
import { overlapOf, GAS_DT, gasScene } from '../src/lab/scaling';
import { methodSpec } from '../src/lab/methods';
import type { LabScene } from '../src/lab/scenes';
import type { Simulation } from '../src/lab/simulation';
import type { MethodName } from '../src/lab/names';
import { clockOf } from './benchJobs';
import { allocatedBy } from './benchAlloc';

/** The issue's cases: n at area fraction 0.3, and the dense ones at 0.6. */
export const GAS_CASES: readonly GasCase[] = [
  { n: 100, fraction: 0.3 },
  { n: 300, fraction: 0.3 },
  { n: 1000, fraction: 0.3 },
  { n: 3000, fraction: 0.3 },
  { n: 10000, fraction: 0.3 },
  { n: 1000, fraction: 0.6 },
  { n: 3000, fraction: 0.6 },
];

/** Ricochet's world first (the ratios' base), then the engines of the issue's table. */
export const GAS_METHODS: readonly MethodName[] = [
  'swept',
  'box2d',
  'rapier',
  'matter-js',
  'planck',
];

const SAMPLE_EVERY = 15;
/** CPU ms of untimed runs each method gets on a case before its repeats. */
const WARM_CPU_MS = 300;

export type GasCase = Readonly<{ n: number; fraction: number }>;

export type GasOptions = Readonly<{
  cases: readonly GasCase[];
  methods: readonly MethodName[];
  repeats: number;
  warmup: number;
  seconds: number;
  seed: number;
  /** Another checkout's src/lab/methods.ts, whose `swept` runs beside ours (`--against`). */
  against?: AgainstModule | null;
  onRun?: (text: string) => void;
}>;

/** The part of another checkout's src/lab/methods.ts the bench needs. */
export type AgainstModule = Readonly<{
  methodSpec: (name: 'swept') => { create: (scene: LabScene) => Simulation };
}>;

/** A column of the table: a method of ours, or the --against checkout's swept. */
type Entry = Readonly<{
  method: MethodName;
  label: string;
  create: (scene: LabScene) => Simulation;
}>;

export type GasRow = Readonly<{
  n: number;
  fraction: number;
  method: MethodName;
  /** The column's name: the method's, or `swept (--against)`. */
  label: string;
  /** CPU seconds per simulated second, each repeat, then their min and median. */
  costs: number[];
  min: number;
  median: number;
  /** Deepest overlap seen, radii (≤ 0: none), and the energy drift (worst repeat of each). */
  overlap: number;
  drift: number;
  /** Contacts in the timed span (Ricochet's methods; 0 for engines, which do not say). */
  contacts: number;
  contactsPerCpuSecond: number;
  /** Bytes allocated per contact in the timed spans (best repeat; NaN without contacts). */
  bytesPerContact: number;
  error?: string;
}>;

export type GasReport = Readonly<{
  machine: { cpu: string; cores: number; node: string; date: string };
  load: number[];
  loadAfter: number[];
  options: Omit<GasOptions, 'onRun'>;
  rows: GasRow[];
}>;

const cpu = clockOf('cpu');

type Run = { cost: number; overlap: number; drift: number; contacts: number; bytes: number };

/** One run of `entry` on the scene (see the module comment). */
function runOnce(entry: Entry, c: GasCase, o: GasOptions): Run {
  const scene = gasScene(c.n, o.seed, c.fraction);
  const warm = Math.round(o.warmup / GAS_DT);
  const timed = Math.round(o.seconds / GAS_DT);
  const sim = entry.create(scene);
  try {
    for (let k = 0; k < warm; k++) sim.step(GAS_DT);
    const before = sim.stats().contacts ?? 0;
    let overlap = -Infinity;
    let ms = 0;
    let bytes = 0;
    for (let k = 0; k < timed; k += SAMPLE_EVERY) {
      const end = Math.min(timed, k + SAMPLE_EVERY);
      bytes += allocatedBy(() => {
        const t0 = cpu();
        for (let j = k; j < end; j++) sim.step(GAS_DT);
        ms += cpu() - t0;
      });
      overlap = Math.max(overlap, overlapOf(sim.balls(), scene.walls));
    }
    const e0 = kineticEnergy(scene.balls);
    return {
      cost: ms / 1000 / (timed * GAS_DT),
      overlap,
      drift: Math.abs(kineticEnergy(sim.balls()) - e0) / e0,
      contacts: (sim.stats().contacts ?? 0) - before,
      bytes,
    };
  } finally {
    sim.dispose();
  }
}

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

/** Runs every case (see the module comment); engines must be loaded first (loadEngines). */
export function runGas(o: GasOptions): GasReport {
  const load = loadavg();
  const rows: GasRow[] = [];
  const entries: Entry[] = o.methods.map((method) => ({
    method,
    label: label(method),
    create: (scene) => methodSpec(method).create(scene),
  }));
  const against = o.against;
  if (against) {
    entries.push({
      method: 'swept',
      label: 'swept (--against)',
      create: (scene) => against.methodSpec('swept').create(scene),
    });
  }
  for (const c of o.cases) {
    const runs = entries.map(() => [] as Run[]);
    const errors: (string | undefined)[] = entries.map(() => undefined);
    // Untimed runs of every method on this size first, until each has had WARM_CPU_MS of CPU:
    // the JIT compiles (and re-specialises) on the scene it is timed on. One run is not enough
    // for a small gas on a loaded machine: V8 optimises on background threads, which the load
    // starves, and n = 100 runs last a few ms each.
    entries.forEach((entry, m) => {
      try {
        const t0 = cpu();
        do runOnce(entry, c, o);
        while (cpu() - t0 < WARM_CPU_MS);
      } catch (err) {
        errors[m] = err instanceof Error ? err.message : String(err);
      }
    });
    for (let r = 0; r < o.repeats; r++) {
      for (let k = 0; k < entries.length; k++) {
        const m = (k + r) % entries.length;
        if (errors[m] !== undefined) continue;
        const entry = entries[m]!;
        try {
          const run = runOnce(entry, c, o);
          runs[m]!.push(run);
          o.onRun?.(
            `  n=${c.n} @${c.fraction} ${entry.label} #${r + 1}: ${run.cost.toPrecision(3)} CPU-s/s`,
          );
        } catch (err) {
          errors[m] = err instanceof Error ? err.message : String(err);
        }
      }
    }
    entries.forEach(({ method, label }, m) => {
      const rs = runs[m]!;
      const costs = rs.map((x) => x.cost);
      const best = rs.reduce<Run | null>((a, x) => (a === null || x.cost < a.cost ? x : a), null);
      rows.push({
        n: c.n,
        fraction: c.fraction,
        method,
        label,
        costs,
        min: costs.length > 0 ? Math.min(...costs) : NaN,
        median: costs.length > 0 ? median(costs) : NaN,
        overlap: rs.length > 0 ? Math.max(...rs.map((x) => x.overlap)) : NaN,
        drift: rs.length > 0 ? Math.max(...rs.map((x) => x.drift)) : NaN,
        contacts: best?.contacts ?? 0,
        contactsPerCpuSecond: best ? best.contacts / (best.cost * o.seconds) : NaN,
        bytesPerContact: best && best.contacts > 0 ? best.bytes / best.contacts : NaN,
        ...(errors[m] !== undefined ? { error: errors[m] } : {}),
      });
    });
  }
  const options = {
    cases: o.cases,
    methods: o.methods,
    repeats: o.repeats,
    warmup: o.warmup,
    seconds: o.seconds,
    seed: o.seed,
  };
  return {
    machine: {
      cpu: cpus()[0]?.model.trim() ?? 'unknown',
      cores: cpus().length,
      node: process.version,
      date: new Date().toISOString(),
    },
    load,
    loadAfter: loadavg(),
    options,
    rows,
  };
}

const LABELS: Partial<Record<MethodName, string>> = {
  swept: 'Ricochet world',
  box2d: 'box2d-wasm',
  'box2d-bullet': 'box2d-wasm bullet',
  rapier: 'Rapier',
  'rapier-ccd': 'Rapier CCD',
};
const label = (m: MethodName) => LABELS[m] ?? m;
const g = (x: number) => (Number.isFinite(x) ? x.toPrecision(3) : String(x));
const e = (x: number) => (!Number.isFinite(x) ? String(x) : x === 0 ? '0' : x.toExponential(1));

/** The report as two Markdown tables (cost with ratios; what each gets wrong), load noted. */
export function gasTables(report: GasReport): string {
  const { options: o } = report;
  const cases = [...new Map(report.rows.map((r) => [`${r.n}@${r.fraction}`, r])).values()];
  const methods = [...new Set(report.rows.map((r) => r.label))];
  const base = methods[0]!;
  const row = (c: GasRow, m: string) =>
    report.rows.find((r) => r.n === c.n && r.fraction === c.fraction && r.label === m);
  const load = (l: number[]) => l.map((x) => x.toFixed(1)).join(', ');
  const lines = [
    `Gas, CPU seconds per simulated second (process.cpuUsage), min (median) of ${o.repeats} ` +
      `interleaved repeats after ${WARM_CPU_MS} ms of untimed runs on each size; each run ${o.warmup} s warm-up, then ${o.seconds} s ` +
      `timed; discs of radius 1, e = 1, dt 1/60, seed ${o.seed}. Ratios are min over ` +
      `${base}'s min, side by side in this run. ${report.machine.cpu}, ` +
      `${report.machine.cores} cores, node ${report.machine.node}, ${report.machine.date.slice(0, 16).replace('T', ' ')} UTC; ` +
      `load average ${load(report.load)} before, ${load(report.loadAfter)} after.`,
    '',
    `| gas | ${methods.join(' | ')} |`,
    `| --- | ${methods.map(() => '---:').join(' | ')} |`,
  ];
  for (const c of cases) {
    const b = row(c, base)!;
    const cells = methods.map((m) => {
      const r = row(c, m);
      if (!r || r.error) return r?.error ? 'error' : '';
      const abs = `${g(r.min)} (${g(r.median)})`;
      return m === base ? abs : `${g(r.min / b.min)}× · ${abs}`;
    });
    lines.push(`| n = ${c.n}, area ${c.fraction} | ${cells.join(' | ')} |`);
  }
  lines.push(
    '',
    '| gas | method | max overlap / r | energy drift | contacts timed | contacts per CPU-s | bytes per contact |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: |',
  );
  for (const r of report.rows) {
    lines.push(
      `| n = ${r.n}, area ${r.fraction} | ${r.label} | ${r.error ? `error: ${r.error}` : g(r.overlap)} | ` +
        `${e(r.drift)} | ${r.contacts || ''} | ${r.contacts ? e(r.contactsPerCpuSecond) : ''} | ` +
        `${r.contacts ? g(r.bytesPerContact) : ''} |`,
    );
  }
  return lines.join('\n');
}
