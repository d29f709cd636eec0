/**
 * `npm run bench -- --scaling`: the gas family (src/lab/scaling.ts) for every method and n, a
 * ball among 10 vs 1000 walls it never touches, and the pool break's worst and mean step on the
 * real table (src/sim/pool), with the issue 12 targets checked side by side in one run.
 */
import { loadavg } from 'node:os';
import { methodSpec } from '../src/lab/methods';
import type { MethodName } from '../src/lab/names';
import {
  type ScalingRow,
  SCALING_NS,
  measureScalingCase,
  planScaling,
  wallsScene,
} from '../src/lab/scaling';
import * as ours from '../src/sim/pool';
import type { PoolModule } from './benchPlayed';
import { type PoolBreakReport, poolBreakTable, timePoolBreak } from './benchPoolBreak';
import { type Clock, clockOf, runJobs } from './benchJobs';

export type ScalingReport = {
  load: number[];
  rows: ScalingRow[];
  walls: { method: MethodName; walls: number; nsPerStep: number }[];
  poolBreak: {
    breaks: number;
    steps: number;
    worstStepUs: number;
    meanStepUs: number;
    repeats: number;
    report: PoolBreakReport;
  };
  targets: { name: string; value: number; limit: string; holds: boolean }[];
};

function fmt(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e5 || a < 1e-2 ? x.toExponential(digits - 1) : x.toPrecision(digits);
}

/** ns per step of `steps` steps of a one-ball scene, the minimum of `repeats` runs. */
function timeWalls(method: MethodName, count: number, now: () => number, repeats: number): number {
  const scene = wallsScene(count);
  const steps = Math.round(scene.duration * 60);
  let best = Infinity;
  for (let r = 0; r < repeats; r++) {
    const sim = methodSpec(method).create(scene);
    const t0 = now();
    for (let k = 0; k < steps; k++) sim.step(1 / 60);
    best = Math.min(best, now() - t0);
    sim.dispose();
  }
  return (best * 1e6) / steps;
}

/** The pool break (scripts/benchPoolBreak.ts: interleaved repeats, minimum per step). */
function poolBreak(repeats: number): ScalingReport['poolBreak'] {
  const r = timePoolBreak([{ label: 'this branch', pool: ours as unknown as PoolModule }], repeats);
  const row = r.rows[0]!;
  return {
    breaks: row.breaks,
    steps: row.steps,
    worstStepUs: row.worstStepUs,
    meanStepUs: row.meanStepUs,
    repeats,
    report: r,
  };
}

export async function runScaling(options: {
  clock: Clock;
  jobs: number;
  methods: readonly MethodName[] | null;
  ns: readonly number[] | null;
  quick: boolean;
}): Promise<ScalingReport> {
  const load = loadavg();
  const now = clockOf(options.clock);
  const cases = planScaling({
    ns: options.ns ?? (options.quick ? [16, 100, 1000] : SCALING_NS),
    methods: options.methods ?? undefined,
  });
  // Warm every method's code on a small gas first, so the first timed case is not cold.
  const warmNs = [...new Set(cases.map((c) => c.method))];
  for (const method of warmNs) measureScalingCase({ n: 16, method, seed: 2 }, now);
  let rows: ScalingRow[];
  if (options.jobs > 1) {
    const results = await runJobs(
      cases.map((c) => ({ kind: 'scaling' as const, case: c, clock: options.clock })),
      options.jobs,
      (done, total) => process.stderr.write(`  scaling ${done}/${total}\n`),
    );
    rows = results.map((r) => (r.kind === 'scaling' ? r.row : (undefined as never)));
  } else {
    rows = [];
    for (const c of cases) {
      rows.push(measureScalingCase(c, now));
      process.stderr.write(`  scaling ${rows.length}/${cases.length}\n`);
    }
  }
  const walls: ScalingReport['walls'] = [];
  for (const method of ['swept', 'auto'] as const) {
    timeWalls(method, 10, now, 1);
    for (const count of [10, 1000]) {
      walls.push({ method, walls: count, nsPerStep: timeWalls(method, count, now, 5) });
    }
  }
  const pool = poolBreak(options.quick ? 3 : 9);
  const cost = (n: number, m: MethodName) =>
    rows.find((r) => r.n === n && r.method === m)?.nsPerSimSecond ?? NaN;
  const targets: ScalingReport['targets'] = [];
  const t = (name: string, value: number, limit: number, how = '≤') =>
    targets.push({
      name,
      value,
      limit: `${how} ${limit}`,
      holds: how === '≤' ? value <= limit : value < limit,
    });
  t('gas swept cost(1000)/cost(100)', cost(1000, 'swept') / cost(100, 'swept'), 15);
  t('gas swept cost(5000)/cost(1000)', cost(5000, 'swept') / cost(1000, 'swept'), 7);
  t('gas n=1000 swept/discrete', cost(1000, 'swept') / cost(1000, 'discrete'), 2);
  t('gas n=1000 swept/planck', cost(1000, 'swept') / cost(1000, 'planck'), 1, '<');
  t('gas n=1000 swept/matter-js', cost(1000, 'swept') / cost(1000, 'matter-js'), 1, '<');
  for (const m of ['swept', 'auto'] as const) {
    const w = (count: number) => walls.find((x) => x.method === m && x.walls === count)!.nsPerStep;
    t(`${m}: one ball among 1000 walls / among 10`, w(1000) / w(10), 3);
  }
  t('pool break worst step, µs (min of repeats)', pool.worstStepUs, 83);
  t('pool break mean step, µs', pool.meanStepUs, 15);
  return { load, rows, walls, poolBreak: pool, targets };
}

export function printScaling(report: ScalingReport): void {
  console.log(
    `\nScaling: the gas family (load average ${report.load.map((l) => l.toFixed(1)).join(', ')})`,
  );
  const header = [
    'n',
    'method',
    'ns/sim-s',
    'contacts',
    'contacts/s',
    'overlap/r',
    'escapes',
    'drift',
    'drift/contact',
    'capped',
  ];
  const body = report.rows.map((r) => [
    String(r.n),
    r.method,
    fmt(r.nsPerSimSecond),
    String(r.contacts),
    fmt(r.contactsPerSecond),
    fmt(r.maxOverlap),
    String(r.escapes),
    fmt(r.energyDrift),
    fmt(r.energyDriftPerContact),
    r.error ? `error: ${r.error}` : String(r.cappedSteps),
  ]);
  const widths = header.map((h, c) => Math.max(h.length, ...body.map((row) => row[c]!.length)));
  const line = (cells: string[]) =>
    cells.map((x, c) => (c < 2 ? x.padEnd(widths[c]!) : x.padStart(widths[c]!))).join('  ');
  console.log([line(header), ...body.map(line)].join('\n'));
  console.log('\nOne ball among walls it never touches (ns per step, min of 5 runs)');
  for (const w of report.walls)
    console.log(
      `  ${w.method.padEnd(6)} ${String(w.walls).padStart(5)} walls: ${fmt(w.nsPerStep)}`,
    );
  const p = report.poolBreak;
  console.log(
    `\nPool break: ${p.breaks} breaks, ${p.steps} steps at 120 Hz; worst step ${fmt(p.worstStepUs)} µs, mean ${fmt(p.meanStepUs)} µs (each the min of ${p.repeats} repeats, performance.now)`,
  );
  console.log('\nTargets (issue 12)');
  for (const x of report.targets)
    console.log(`${x.holds ? 'HOLDS  ' : 'FAILS  '} ${x.name}: ${fmt(x.value)} (${x.limit})`);
  console.log(`\nReady to paste (docs/lab.md "Scaling"):\n\n${scalingMarkdown(report)}`);
}

/** The run as Markdown tables: cost per n and method, swept's contacts, the targets, the pool break. */
export function scalingMarkdown(report: ScalingReport): string {
  const ns = [...new Set(report.rows.map((r) => r.n))];
  const methods = [...new Set(report.rows.map((r) => r.method))];
  const cell = (n: number, m: string) => {
    const r = report.rows.find((x) => x.n === n && x.method === m);
    return r === undefined ? '' : r.error ? 'error' : fmt(r.nsPerSimSecond);
  };
  const out = [
    `Load average ${report.load.map((l) => l.toFixed(1)).join(', ')} at the start. Cost in ns per simulated second:`,
    '',
    `| n | ${methods.join(' | ')} |`,
    `| --- | ${methods.map(() => '---:').join(' | ')} |`,
    ...ns.map((n) => `| ${n} | ${methods.map((m) => cell(n, m)).join(' | ')} |`),
    '',
    '| n | method | contacts | contacts per second | overlap / r | escapes | energy drift |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: |',
    ...report.rows
      .filter(
        (r) => r.contacts > 0 || r.method.startsWith('planck') || r.method.startsWith('matter'),
      )
      .map(
        (r) =>
          `| ${r.n} | ${r.method} | ${r.contacts} | ${fmt(r.contactsPerSecond)} | ${fmt(r.maxOverlap)} | ${r.escapes} | ${fmt(r.energyDrift)} |`,
      ),
    '',
    '| target (issue 12) | measured | limit | |',
    '| --- | ---: | --- | --- |',
    ...report.targets.map(
      (x) => `| ${x.name} | ${fmt(x.value)} | ${x.limit} | ${x.holds ? 'holds' : '**fails**'} |`,
    ),
    '',
    poolBreakTable(report.poolBreak.report),
  ];
  return out.join('\n');
}
