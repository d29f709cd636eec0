/**
 * `npm run bench`: runs the lab's grid in node, prints a readable table and the side-by-side
 * ratios, and writes JSON.
 *
 *   npm run bench                          full grid → bench-results/bench-<date>.json
 *   npm run bench -- --quick --out FILE    quick grid (a few seconds) → FILE
 *   --clock cpu                            time with this process's CPU time (process.cpuUsage)
 *                                          instead of performance.now, for a loaded machine
 *   --scenes a,b  --methods a,b            restrict the grid
 *   --pool-table                           only the src/sim/pool table section (see below)
 *
 * After the grid, a second section runs src/sim/pool's real table (pockets, rolling friction,
 * e = 0.95 / 0.8) by each of its methods: cost and escapes only (src/lab/poolTable.ts says why).
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname } from 'node:path';
import { performance } from 'node:perf_hooks';
import { METHOD_NAMES, type MethodName } from '../src/lab/methods';
import { FULL_PLAN, QUICK_PLAN, runGrid, type GridPlan, type Row } from '../src/lab/run';
import { SCENE_IDS, type SceneId } from '../src/lab/scenes';
import { runPoolTable, type PoolTableRow } from '../src/lab/poolTable';
import { summarise, type Summary } from '../src/lab/summary';

type Args = {
  poolTable: boolean;
  quick: boolean;
  out: string | null;
  clock: 'wall' | 'cpu';
  scenes: string[] | null;
  methods: string[] | null;
};

function parseArgs(argv: readonly string[]): Args {
  const args: Args = {
    poolTable: false,
    quick: false,
    out: null,
    clock: 'wall',
    scenes: null,
    methods: null,
  };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${a} needs a value`);
      return v;
    };
    if (a === '--quick') args.quick = true;
    else if (a === '--pool-table') args.poolTable = true;
    else if (a === '--out') args.out = value();
    else if (a === '--clock') {
      const v = value();
      if (v !== 'wall' && v !== 'cpu') throw new Error(`--clock must be wall or cpu (got ${v})`);
      args.clock = v;
    } else if (a === '--scenes') args.scenes = value().split(',');
    else if (a === '--methods') args.methods = value().split(',');
    else throw new Error(`unknown option ${a} (see the comment at the top of scripts/bench.ts)`);
  }
  for (const s of args.scenes ?? []) {
    if (!(SCENE_IDS as readonly string[]).includes(s))
      throw new Error(`unknown scene ${s} (${SCENE_IDS.join(', ')})`);
  }
  for (const m of args.methods ?? []) {
    if (!(METHOD_NAMES as readonly string[]).includes(m))
      throw new Error(`unknown method ${m} (${METHOD_NAMES.join(', ')})`);
  }
  return args;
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

async function main(): Promise<void> {
  const args = parseArgs(process.argv.slice(2));
  const base = args.quick ? QUICK_PLAN : FULL_PLAN;
  const plan: GridPlan = {
    ...base,
    scenes: (args.scenes as SceneId[] | null) ?? base.scenes,
    methods: (args.methods as MethodName[] | null) ?? base.methods,
  };
  const now =
    args.clock === 'cpu'
      ? () => {
          const u = process.cpuUsage();
          return (u.user + u.system) / 1000;
        }
      : () => performance.now();
  const total = args.poolTable
    ? 0
    : plan.scenes.length * plan.methods.length * plan.speeds.length * plan.dts.length;
  console.log(
    `Ricochet lab bench: ${args.quick ? 'quick' : 'full'} grid, ${total} cases, clock ${args.clock === 'cpu' ? 'process CPU time' : 'performance.now'}`,
  );
  const started = performance.now();
  let lastPrint = started;
  const result = await runGrid(args.poolTable ? { ...plan, scenes: [] } : plan, {
    now,
    onProgress: ({ done, total: all }) => {
      const t = performance.now();
      if (t - lastPrint > 2000 || done === all) {
        process.stderr.write(`  ${done}/${all} cases, ${((t - started) / 1000).toFixed(1)} s\n`);
        lastPrint = t;
      }
    },
  });
  const machine = {
    cpu: cpus()[0]?.model.trim() ?? 'unknown',
    cores: cpus().length,
    node: process.version,
    date: new Date().toISOString(),
    clock: args.clock === 'cpu' ? 'process.cpuUsage' : 'performance.now',
    grid: args.quick ? 'quick' : 'full',
    seconds: Math.round((performance.now() - started) / 100) / 10,
  };
  if (!args.poolTable) {
    printRows(result.rows);
    printSummary(summarise(result.rows));
  }
  const summary = summarise(result.rows);
  const withTable = args.poolTable || plan.scenes.includes('pool-break');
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
  const out =
    args.out ?? `bench-results/bench-${machine.date.slice(0, 19).replace(/[:T]/g, '-')}.json`;
  mkdirSync(dirname(out), { recursive: true });
  const rows = result.rows.map((r) => ({
    ...r,
    // JSON has no Infinity or NaN: write them as null.
    ...Object.fromEntries(
      Object.entries(r)
        .filter(([, v]) => typeof v === 'number' && !Number.isFinite(v))
        .map(([k]) => [k, null]),
    ),
  }));
  writeFileSync(out, `${JSON.stringify({ machine, summary, rows, poolTable }, null, 1)}\n`);
  console.log(
    `\n${machine.cpu}, ${machine.cores} cores, node ${machine.node}; ${machine.seconds} s. Wrote ${out}`,
  );
}

main().catch((err: unknown) => {
  console.error(err instanceof Error ? err.message : err);
  process.exit(1);
});
