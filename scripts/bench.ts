/**
 * `npm run bench`: runs the lab's grid in node, prints a readable table and the side-by-side
 * ratios, and writes JSON.
 *
 *   npm run bench                          full grid → bench-results/bench-<date>.json
 *   npm run bench -- --quick --out FILE    quick grid (a few seconds) → FILE
 *   --clock cpu                            time with this process's CPU time (process.cpuUsage)
 *                                          instead of performance.now, for a loaded machine
 *   --scenes a,b  --methods a,b            restrict the grid (repeats are dropped)
 *   --pool-table                           only the src/sim/pool table section (see below)
 *   --scaling [--ns 16,100]                only the scaling section (scripts/benchScaling.ts): the
 *                                          gas family per n and method, a ball among 10 vs 1000
 *                                          walls, the pool break's worst step; targets checked
 *   --pool-break [--against PATH] [--repeats N]
 *                                          only the pool break: first 100 breaks as a game plays
 *                                          them (every step timed once, GC pauses identified),
 *                                          then the worst and mean step (min of repeats) on the real
 *                                          table (scripts/benchPoolBreak.ts), optionally side by
 *                                          side with another checkout's src/sim/pool/index.ts;
 *                                          prints a Markdown table
 *   --world [--against PATH] [--ns 100,1000,5000] [--repeats N]
 *                                          only the multi-ball swept world's contacts per
 *                                          CPU-second on the gas (scripts/benchWorld.ts),
 *                                          optionally side by side with another checkout's
 *                                          src/lab/methods.ts, final balls compared to the bit
 *   --gas [--ns 100,1000] [--fractions 0.3,0.6] [--methods swept,box2d,rapier] [--against PATH]
 *         [--repeats 3] [--warmup 0.5] [--seconds 2]
 *                                          only the gas table (scripts/benchGas.ts): Ricochet's
 *                                          world against box2d-wasm, Rapier, matter-js and planck
 *                                          in CPU time per simulated second, interleaved, min and
 *                                          median, with each one's overlap and energy drift;
 *                                          prints Markdown tables (docs/lab.md "The gas table")
 *   --jobs N                               run independent cases on N worker threads (results the
 *                                          same as one job but for the timings; wall clock only)
 * A bad --out is refused before anything runs.
 *
 * After the grid, a second section runs src/sim/pool's real table (pockets, rolling friction,
 * e = 0.95 / 0.8) by each of its methods: cost and escapes only (src/lab/poolTable.ts says why).
 */
import { writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { performance } from 'node:perf_hooks';
import type { MethodName } from '../src/lab/names';
import { FULL_PLAN, QUICK_PLAN, runGrid, type GridPlan, type Row } from '../src/lab/run';
import type { SceneId } from '../src/lab/scenes';
import { runPoolTable, type PoolTableRow } from '../src/lab/poolTable';
import { playedTable } from './benchPlayed';
import { poolBreakTable, runPoolBreak } from './benchPoolBreak';
import { summarise, type Summary } from '../src/lab/summary';
import { checkOut, parseBenchArgs } from './benchArgs';
import { clockOf, runJobs } from './benchJobs';
import { printScaling, runScaling, type ScalingReport } from './benchScaling';
import { runWorld, worldTable } from './benchWorld';
import { type AgainstModule, GAS_CASES, GAS_METHODS, gasTables, runGas } from './benchGas';
import { loadAgainst } from './benchAgainst';
import { loadEngines } from '../src/lab/engineLoad';
import { useNodeEngines } from './nodeEngines';

/** The gas cases asked for: --ns × (--fractions or 0.3), or the issue's cases at --fractions. */
function gasCases(ns: readonly number[] | null, fractions: readonly number[] | null) {
  if (ns !== null)
    return ns.flatMap((n) => (fractions ?? [0.3]).map((fraction) => ({ n, fraction })));
  return GAS_CASES.filter((c) => fractions === null || fractions.includes(c.fraction));
}

/** Loads the engines compiled to WebAssembly that `methods` need; an Error if one cannot load. */
async function loadOrFail(methods: readonly MethodName[]): Promise<void> {
  const failures = await loadEngines(methods);
  if (failures.length > 0) throw new Error(failures.map((f) => f.message).join('; '));
}

function fmt(x: number, digits = 2): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-2) return x.toExponential(digits - 1);
  // Strip trailing zeros of a fraction only (a regression: "1000" once printed as "1").
  const text = x.toPrecision(digits + 1);
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}

/** Columns padded to their widest cell; numbers right-aligned. */
function table(header: string[], rows: string[][]): string {
  const widths = header.map((h, c) => Math.max(h.length, ...rows.map((r) => (r[c] ?? '').length)));
  const line = (cells: string[]) =>
    cells
      .map((cell, c) => (c < 2 ? cell.padEnd(widths[c]!) : cell.padStart(widths[c]!)))
      .join('  ');
  return [line(header), widths.map((w) => '-'.repeat(w)).join('  '), ...rows.map(line)].join('\n');
}

function printRows(rows: readonly Row[]): void {
  const header = [
    'scene',
    'method',
    'speed r/s',
    'dt s',
    'ns/sim-s',
    'pos err/r',
    'tunnels',
    'escapes',
    'pen/r',
    'energy',
    'sticks',
    'angle°',
    'sens',
    'failure',
  ];
  const body = rows.map((r) => [
    r.scene,
    r.method,
    fmt(r.speed, 3),
    fmt(r.dt, 3),
    fmt(r.nsPerSimSecond, 3),
    fmt(r.positionError),
    String(r.tunnels),
    String(r.escapes),
    fmt(r.maxPenetration),
    fmt(r.energyDrift),
    String(r.sticks),
    fmt(r.angleError),
    fmt(r.sensitivity),
    r.error ? `error: ${r.error}` : r.failure,
  ]);
  console.log(table(header, body));
}

function printSummary(s: Summary): void {
  console.log(
    '\nCost ratios (geometric mean over the cells run side by side; worst cell in brackets)',
  );
  console.log(
    table(
      ['scene', 'ratio', 'mean', 'worst'],
      s.ratios.map((r) => [r.scene, `${r.a}/${r.b}`, `${fmt(r.mean)}×`, `${fmt(r.worst)}×`]),
    ),
  );
  console.log('\nTargets (issue 5)');
  for (const t of s.targets)
    console.log(`${t.holds ? 'HOLDS  ' : 'FAILS  '} ${t.name}: ${t.detail}`);
}

function printPoolTable(rows: readonly PoolTableRow[]): void {
  console.log(
    '\nsrc/sim/pool table (pockets, rolling friction, e = 0.95 / 0.8): a 2 s break per method',
  );
  console.log(
    table(
      ['method', 'speed m/s', 'dt s', 'ns/sim-s', 'escapes', 'potted', 'overlap/r'],
      rows.map((r) => [
        r.method,
        fmt(r.speed, 3),
        fmt(r.dt, 3),
        fmt(r.nsPerSimSecond, 3),
        String(r.escapes),
        String(r.potted),
        fmt(r.maxOverlap),
      ]),
    ),
  );
}

/** The grid, in this thread or split by scene over worker threads (rows in plan order). */
async function gridRows(plan: GridPlan, jobs: number, clock: 'wall' | 'cpu'): Promise<Row[]> {
  const started = performance.now();
  if (jobs > 1 && plan.scenes.length > 1) {
    const results = await runJobs(
      plan.scenes.map((scene) => ({
        kind: 'grid' as const,
        plan: { ...plan, scenes: [scene] },
        clock,
      })),
      jobs,
      (done, total) =>
        process.stderr.write(
          `  ${done}/${total} scenes, ${((performance.now() - started) / 1000).toFixed(1)} s\n`,
        ),
    );
    return results.flatMap((r) => (r.kind === 'grid' ? r.rows : []));
  }
  let lastPrint = started;
  const result = await runGrid(plan, {
    now: clockOf(clock),
    onProgress: ({ done, total: all }) => {
      const t = performance.now();
      if (t - lastPrint > 2000 || done === all) {
        process.stderr.write(`  ${done}/${all} cases, ${((t - started) / 1000).toFixed(1)} s\n`);
        lastPrint = t;
      }
    },
  });
  return result.rows;
}

async function main(): Promise<void> {
  const args = parseBenchArgs(process.argv.slice(2));
  if (args.jobs > 1 && args.clock === 'cpu') {
    throw new Error('--clock cpu measures the whole process (every thread): use it with --jobs 1');
  }
  const started = performance.now();
  const date = new Date().toISOString();
  const out = args.out ?? `bench-results/bench-${date.slice(0, 19).replace(/[:T]/g, '-')}.json`;
  checkOut(out); // before anything runs
  const base = args.quick ? QUICK_PLAN : FULL_PLAN;
  const plan: GridPlan = {
    ...base,
    scenes: (args.scenes as SceneId[] | null) ?? base.scenes,
    methods: (args.methods as MethodName[] | null) ?? base.methods,
  };
  if (args.poolBreak) {
    const report = await runPoolBreak({
      against: args.against,
      repeats: args.repeats ?? (args.quick ? 5 : 15),
      quick: args.quick,
    });
    console.log(playedTable(report.played, report.playedLoad, report.playedLoadAfter));
    console.log(`\n${poolBreakTable(report.repeated)}`);
    writeFileSync(out, `${JSON.stringify(nullNumbers({ date, poolBreak: report }), null, 1)}\n`);
    console.log(`\nWrote ${out}`);
    return;
  }
  useNodeEngines();
  if (args.gas) {
    const methods = (args.methods as MethodName[] | null) ?? GAS_METHODS;
    await loadOrFail(methods);
    const cases = gasCases(args.ns, args.fractions);
    if (cases.length === 0) throw new Error('--fractions left no gas case (give --ns too)');
    const against =
      args.against === null ? null : await loadAgainst<AgainstModule>(args.against, ['methodSpec']);
    const report = runGas({
      cases,
      methods,
      against,
      repeats: args.repeats ?? (args.quick ? 1 : 3),
      warmup: args.warmup ?? 0.5,
      seconds: args.seconds ?? (args.quick ? 0.5 : 2),
      seed: 1,
      onRun: (text) => process.stderr.write(`${text}\n`),
    });
    console.log(gasTables(report));
    writeFileSync(out, `${JSON.stringify(nullNumbers({ date, gas: report }), null, 1)}\n`);
    console.log(`\nWrote ${out}`);
    return;
  }
  if (args.world) {
    const report = await runWorld({
      against: args.against,
      ns: args.ns,
      repeats: args.repeats ?? (args.quick ? 1 : 3),
    });
    console.log(worldTable(report));
    writeFileSync(out, `${JSON.stringify({ date, world: report }, null, 1)}\n`);
    console.log(`\nWrote ${out}`);
    return;
  }
  const gridRun = !args.poolTable && !args.scaling;
  const total = gridRun
    ? plan.scenes.length * plan.methods.length * plan.speeds.length * plan.dts.length
    : 0;
  console.log(
    `Ricochet lab bench: ${args.scaling ? 'scaling' : args.quick ? 'quick' : 'full'}${gridRun ? ` grid, ${total} cases` : ''}, clock ${args.clock === 'cpu' ? 'process CPU time' : 'performance.now'}, ${args.jobs} job(s)`,
  );
  await loadOrFail(plan.methods);
  const rowsRun = gridRun ? await gridRows(plan, args.jobs, args.clock) : [];
  const result = { rows: rowsRun };
  let scaling: ScalingReport | null = null;
  if (args.scaling) {
    scaling = await runScaling({
      clock: args.clock,
      jobs: args.jobs,
      methods: args.methods as MethodName[] | null,
      ns: args.ns,
      quick: args.quick,
    });
    printScaling(scaling);
  }
  const now = clockOf(args.clock);
  const machine = {
    cpu: cpus()[0]?.model.trim() ?? 'unknown',
    cores: cpus().length,
    node: process.version,
    date: new Date().toISOString(),
    clock: args.clock === 'cpu' ? 'process.cpuUsage' : 'performance.now',
    grid: args.scaling ? 'scaling' : args.quick ? 'quick' : 'full',
    jobs: args.jobs,
    seconds: Math.round((performance.now() - started) / 100) / 10,
  };
  if (gridRun) {
    printRows(result.rows);
    printSummary(summarise(result.rows));
  }
  const summary = summarise(result.rows);
  const withTable = args.poolTable || (gridRun && plan.scenes.includes('pool-break'));
  const poolTable = withTable
    ? runPoolTable(
        args.quick ? [3, 12] : [3, 12, 100, 1000],
        args.quick ? [1 / 120] : [1 / 120, 1 / 30],
        now,
        args.quick ? 3 : 7,
      )
    : [];
  if (withTable) printPoolTable(poolTable);
  machine.seconds = Math.round((performance.now() - started) / 100) / 10;
  const rows = result.rows.map((r) => ({
    ...r,
    // JSON has no Infinity or NaN: write them as null.
    ...Object.fromEntries(
      Object.entries(r)
        .filter(([, v]) => typeof v === 'number' && !Number.isFinite(v))
        .map(([k]) => [k, null]),
    ),
  }));
  const json = { machine, summary, rows, poolTable, scaling: nullNumbers(scaling) };
  writeFileSync(out, `${JSON.stringify(json, null, 1)}\n`);
  console.log(
    `\n${machine.cpu}, ${machine.cores} cores, node ${machine.node}; ${machine.seconds} s. Wrote ${out}`,
  );
}

/** JSON has no Infinity or NaN: a deep copy with them written as null. */
function nullNumbers<T>(value: T): T {
  return JSON.parse(
    JSON.stringify(value, (_k, v: unknown) =>
      typeof v === 'number' && !Number.isFinite(v) ? null : v,
    ),
  ) as T;
}

main().catch((err: unknown) => {
  console.error(err instanceof Error ? err.message : err);
  process.exit(1);
});
