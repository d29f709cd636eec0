/**
 * `npm run bench -- --pool-break [--against PATH] [--repeats N]`: the pool break on the real
 * table (src/sim/pool, 120 Hz), issue 12's targets: 20 seeded breaks, each stepped to rest; every
 * step is then timed again from its saved state, `repeats` times in interleaved rounds (round k
 * times every step once, so a burst of load on this shared machine spoils one round, not every
 * repeat of a step), and a step's cost is the minimum over the rounds. Worst and mean over all
 * steps, and the mean of a whole pass in CPU time (process.cpuUsage).
 *
 * `--against PATH` loads another checkout's src/sim/pool/index.ts (e.g. a `git archive` of main
 * in /tmp/main) and times it in the same rounds, interleaved with ours, so the two are compared
 * side by side under the same load. Prints a Markdown table ready to paste into docs/lab.md.
 *
 * Before that, the breaks as a game plays them (benchPlayed.ts, each module in a fresh process):
 * 100 breaks, every step timed once, GC pauses identified; the minimum over repeats says what
 * the solver can do, the first pass what a player gets.
 */
import { execFileSync } from 'node:child_process';
import { loadavg } from 'node:os';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { loadAgainst } from './benchAgainst';
import { MAX_BREAK_STEPS, type PlayedBreaks, type PoolModule } from './benchPlayed';
import * as ours from '../src/sim/pool';

export type PoolBreakTiming = Readonly<{
  label: string;
  breaks: number;
  steps: number;
  repeats: number;
  worstStepUs: number;
  /** The step (index into the steps, and steps since its rack) that is worst. */
  worstStep: number;
  meanStepUs: number;
  medianStepUs: number;
  p99StepUs: number;
  /** CPU time of one whole pass over every step, per step (includes GC). */
  cpuMeanStepUs: number;
}>;

export type PoolBreakReport = Readonly<{
  load: number[];
  loadAfter: number[];
  rows: PoolBreakTiming[];
}>;

/** The 20 seeded breaks of the issue: seed k at 6 + (k mod 7) m/s, (k mod 5) − 2 degrees. */
export function breakStates(pool: PoolModule, breaks = 20): unknown[] {
  const states: unknown[] = [];
  for (let seed = 1; seed <= breaks; seed++) {
    let s = pool.rackBreak({ seed, speed: 6 + (seed % 7), angle: (seed % 5) - 2 });
    for (let i = 0; i < MAX_BREAK_STEPS && !pool.isSettled(s as never); i++) {
      states.push(s);
      s = pool.stepTable(s as never).state;
    }
  }
  return states;
}

/** Times `modules` side by side (see the module comment). */
export function timePoolBreak(
  modules: readonly { label: string; pool: PoolModule }[],
  repeats: number,
  breaks = 20,
): PoolBreakReport {
  const load = loadavg();
  const sets = modules.map((m) => ({ ...m, states: breakStates(m.pool, breaks) }));
  for (const m of sets)
    for (let w = 0; w < 3; w++) for (const s of m.states) m.pool.stepTable(s as never);
  const best = sets.map((m) => new Float64Array(m.states.length).fill(Infinity));
  const cpu = sets.map(() => Infinity);
  for (let round = 0; round < repeats; round++) {
    sets.forEach((m, k) => {
      const mins = best[k]!;
      const c0 = process.cpuUsage();
      for (let i = 0; i < m.states.length; i++) {
        const t0 = performance.now();
        m.pool.stepTable(m.states[i] as never);
        const t = performance.now() - t0;
        if (t < mins[i]!) mins[i] = t;
      }
      const c = process.cpuUsage(c0);
      cpu[k] = Math.min(cpu[k]!, (c.user + c.system) / m.states.length);
    });
  }
  const rows = sets.map((m, k) => {
    const us = Array.from(best[k]!, (t) => t * 1000);
    let worst = 0;
    let total = 0;
    for (let i = 0; i < us.length; i++) {
      total += us[i]!;
      if (us[i]! > us[worst]!) worst = i;
    }
    const sorted = us.slice().sort((a, b) => a - b);
    return {
      label: m.label,
      breaks,
      steps: us.length,
      repeats,
      worstStepUs: us[worst] ?? NaN,
      worstStep: worst,
      meanStepUs: total / us.length,
      medianStepUs: sorted[sorted.length >> 1] ?? NaN,
      p99StepUs: sorted[Math.floor(sorted.length * 0.99)] ?? NaN,
      cpuMeanStepUs: cpu[k]!,
    };
  });
  return { load, loadAfter: loadavg(), rows };
}

const f1 = (x: number) => (Number.isFinite(x) ? x.toFixed(1) : String(x));

/** The report as a Markdown table (load noted), ready for docs/lab.md. */
export function poolBreakTable(report: PoolBreakReport): string {
  const load = (l: number[]) => l.map((x) => x.toFixed(1)).join(', ');
  const lines = [
    `Pool break, real table (src/sim/pool, 120 Hz): ${report.rows[0]?.breaks ?? 0} seeded breaks, ` +
      `${report.rows[0]?.steps ?? 0} steps; each step's time is the minimum of ${report.rows[0]?.repeats ?? 0} ` +
      `interleaved repeats (performance.now); load average ${load(report.load)} before, ${load(report.loadAfter)} after.`,
    '',
    '| solver | worst step µs (limit 83) | mean step µs (limit 15) | median µs | 99th percentile µs | CPU per step, one pass µs |',
    '| --- | ---: | ---: | ---: | ---: | ---: |',
    ...report.rows.map(
      (r) =>
        `| ${r.label} | ${f1(r.worstStepUs)} | ${f1(r.meanStepUs)} | ${f1(r.medianStepUs)} | ${f1(r.p99StepUs)} | ${f1(r.cpuMeanStepUs)} |`,
    ),
  ];
  return lines.join('\n');
}

/** Loads `path` (another checkout's src/sim/pool/index.ts) for --against. */
export function loadPool(path: string): Promise<PoolModule> {
  return loadAgainst<PoolModule>(path, ['rackBreak', 'stepTable', 'isSettled']);
}

export type PoolBreakRun = Readonly<{
  /** First: the breaks as played (the game's view); then the min of repeats per step. */
  played: readonly PlayedBreaks[];
  playedLoad: number[];
  playedLoadAfter: number[];
  repeated: PoolBreakReport;
}>;

/** This checkout's pool module and the script that plays the breaks in a process of its own. */
const OURS = fileURLToPath(new URL('../src/sim/pool/index.ts', import.meta.url));
const CHILD = fileURLToPath(new URL('./benchPlayedChild.ts', import.meta.url));

/**
 * The breaks as played (benchPlayed.ts) in a fresh node process for each module, which loads
 * only that module, as a page loads its own: played in this process, which has loaded the whole
 * bench and the lab, V8 marked that heap (11 MB) in the first break, and the module played
 * second met a process the first had warmed.
 */
export function playInChild(label: string, modulePath: string, breaks: number): PlayedBreaks {
  const out = execFileSync(
    process.execPath,
    ['--import', 'tsx', CHILD, label, modulePath, String(breaks)],
    { encoding: 'utf8', maxBuffer: 1 << 24, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  return JSON.parse(out) as PlayedBreaks;
}

/**
 * The breaks as played first, each module in a fresh process of its own (ours first), then the
 * per-step minimum of `repeats` interleaved passes in this one.
 */
export async function runPoolBreak(options: {
  against: string | null;
  repeats: number;
  quick: boolean;
}): Promise<PoolBreakRun> {
  const modules: { label: string; pool: PoolModule }[] = [
    { label: 'this branch', pool: ours as unknown as PoolModule },
  ];
  if (options.against !== null) {
    modules.push({ label: `--against ${options.against}`, pool: await loadPool(options.against) });
  }
  const playedLoad = loadavg();
  const played: PlayedBreaks[] = [];
  const paths = [OURS, ...(options.against !== null ? [options.against] : [])];
  modules.forEach((m, k) => played.push(playInChild(m.label, paths[k]!, options.quick ? 10 : 100)));
  const playedLoadAfter = loadavg();
  const repeated = timePoolBreak(modules, options.repeats, options.quick ? 5 : 20);
  return { played, playedLoad, playedLoadAfter, repeated };
}
