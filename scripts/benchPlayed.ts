/**
 * The pool break as a game plays it (`npm run bench -- --pool-break`, benchPoolBreak.ts runs it
 * in a fresh process per module, benchPlayedChild.ts): seeded breaks from the rack to rest, every
 * step timed once, as a frame would see it, GC pauses matched to the steps they overlap; and the
 * Markdown table of the result.
 */
import { performance, PerformanceObserver } from 'node:perf_hooks';
import { StepLog } from './benchStepLog';

/** The part of src/sim/pool the bench needs (so an older checkout's module fits). */
export type PoolModule = Readonly<{
  rackBreak: (options: { seed: number; speed: number; angle: number }) => unknown;
  stepTable: (state: never) => { state: unknown };
  isSettled: (state: never) => boolean;
}>;

/** Steps after which a break is cut off (every break here settles well before). */
export const MAX_BREAK_STEPS = 4000;

/** One GC pause V8 reported (a `gc` performance entry), in ms on performance.now's clock. */
export type GcPause = Readonly<{ start: number; duration: number; kind: string }>;

/** The breaks as a game plays them: every step timed once, on its first and only pass. */
export type PlayedBreaks = Readonly<{
  label: string;
  breaks: number;
  steps: number;
  meanStepUs: number;
  medianStepUs: number;
  p99StepUs: number;
  worstStepUs: number;
  /** Where the worst step was: the break (seed) and the step within it. */
  worstBreak: number;
  worstStepInBreak: number;
  /** Mean process CPU time per step (process.cpuUsage around each step), µs. */
  cpuMeanStepUs: number;
  /**
   * Steps over 2 ms (the limit); how many of them a GC pause overlapped; and how many
   * were descheduled (the process got under half the step's wall time in CPU: another process
   * had the core, which on a shared machine is the load, not the solver).
   */
  over2ms: number;
  over2msWithGc: number;
  over2msDescheduled: number;
  /** GC pauses during the breaks: count, total and longest (ms), by kind. */
  gc: Readonly<{
    count: number;
    totalMs: number;
    longestMs: number;
    byKind: Record<string, number>;
  }>;
  /** The GC pauses that overlapped the worst step (an empty list: the step was the solver's own). */
  worstStepGc: readonly GcPause[];
  /** The 5 slowest steps, each with the GC time inside it and its CPU time. */
  slowest: readonly { us: number; cpuUs: number; breakSeed: number; step: number; gcMs: number }[];
}>;

const GC_KINDS: Record<number, string> = {
  1: 'minor',
  2: 'major',
  4: 'incremental',
  8: 'weak callbacks',
};

/**
 * Plays `breaks` seeded breaks (seed k at 6 + (k mod 7) m/s, (k mod 5) − 2 degrees, as
 * breakStates) from the rack to rest, timing each stepTable call once with performance.now as a
 * game's frame would see it: no repeats, no minimum, garbage collection included. V8's GC pauses
 * are recorded alongside (a PerformanceObserver on `gc` entries) and matched to the steps they
 * overlap, so a slow step says whether the collector or the solver took the time.
 */
export async function playPoolBreaks(
  label: string,
  pool: PoolModule,
  breaks: number,
): Promise<PlayedBreaks> {
  const pauses: GcPause[] = [];
  const observer = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) {
      const kind = (e as { detail?: { kind?: number } }).detail?.kind ?? 0;
      pauses.push({
        start: e.startTime,
        duration: e.duration,
        kind: GC_KINDS[kind] ?? `kind ${kind}`,
      });
    }
  });
  observer.observe({ entryTypes: ['gc'] });
  // The record of every step is written in place (benchStepLog.ts), so the harness itself
  // makes (almost) no garbage while the steps are timed: what the collector does is the game's.
  const log = new StepLog();
  for (let seed = 1; seed <= breaks; seed++) {
    let s = pool.rackBreak({ seed, speed: 6 + (seed % 7), angle: (seed % 5) - 2 });
    for (let i = 0; i < MAX_BREAK_STEPS && !pool.isSettled(s as never); i++) {
      log.room();
      const k = log.count++;
      const c0 = process.cpuUsage();
      const t0 = performance.now();
      s = pool.stepTable(s as never).state;
      log.t1[k] = performance.now();
      const c = process.cpuUsage(c0);
      log.cpuUs[k] = c.user + c.system;
      log.t0[k] = t0;
      log.seed[k] = seed;
      log.step[k] = i;
    }
  }
  const count = log.count;
  const starts = Array.from(log.t0.subarray(0, count));
  const ends = Array.from(log.t1.subarray(0, count));
  const cpus = Array.from(log.cpuUs.subarray(0, count));
  const where = Array.from({ length: count }, (_, k): [number, number] => [
    log.seed[k]!,
    log.step[k]!,
  ]);
  // GC entries are delivered asynchronously: let the observer's queue drain.
  await new Promise((resolve) => setTimeout(resolve, 50));
  observer.disconnect();
  const gcInside = (k: number) =>
    pauses.filter((p) => p.start < ends[k]! && p.start + p.duration > starts[k]!);
  const gcMs = (k: number) =>
    gcInside(k).reduce(
      (t, p) => t + Math.min(ends[k]!, p.start + p.duration) - Math.max(starts[k]!, p.start),
      0,
    );
  const us = starts.map((t, k) => (ends[k]! - t) * 1000);
  const order = us.map((_, k) => k).sort((a, b) => us[b]! - us[a]!);
  const sorted = order.map((k) => us[k]!).reverse();
  const worst = order[0] ?? 0;
  const over = order.filter((k) => us[k]! > 2000);
  const during = pauses.filter((p) => p.start >= (starts[0] ?? 0) && p.start <= (ends.at(-1) ?? 0));
  const byKind: Record<string, number> = {};
  for (const p of during) byKind[p.kind] = (byKind[p.kind] ?? 0) + 1;
  return {
    label,
    breaks,
    steps: us.length,
    meanStepUs: us.reduce((a, b) => a + b, 0) / us.length,
    medianStepUs: sorted[sorted.length >> 1] ?? NaN,
    p99StepUs: sorted[Math.floor(sorted.length * 0.99)] ?? NaN,
    worstStepUs: us[worst] ?? NaN,
    worstBreak: where[worst]?.[0] ?? 0,
    worstStepInBreak: where[worst]?.[1] ?? 0,
    cpuMeanStepUs: cpus.reduce((a, b) => a + b, 0) / cpus.length,
    over2ms: over.length,
    over2msWithGc: over.filter((k) => gcInside(k).length > 0).length,
    over2msDescheduled: over.filter((k) => cpus[k]! < 0.5 * us[k]!).length,
    gc: {
      count: during.length,
      totalMs: during.reduce((t, p) => t + p.duration, 0),
      longestMs: Math.max(0, ...during.map((p) => p.duration)),
      byKind,
    },
    worstStepGc: gcInside(worst),
    slowest: order.slice(0, 5).map((k) => ({
      us: us[k]!,
      cpuUs: cpus[k]!,
      breakSeed: where[k]![0],
      step: where[k]![1],
      gcMs: gcMs(k),
    })),
  };
}

/** The played breaks as a Markdown table and a line on GC, ready for docs/lab.md. */
export function playedTable(
  rows: readonly PlayedBreaks[],
  load: number[],
  loadAfter: number[],
): string {
  const l = (x: number[]) => x.map((v) => v.toFixed(1)).join(', ');
  const lines = [
    `Pool break as a game plays it (src/sim/pool, 120 Hz): ${rows[0]?.breaks ?? 0} seeded breaks from the ` +
      `rack to rest, every step timed once (performance.now, first pass, GC included); load average ` +
      `${l(load)} before, ${l(loadAfter)} after.`,
    '',
    '| solver | steps | mean µs (limit 10) | median µs | p99 µs (limit 40) | worst µs (limit 2000) | worst at | CPU per step µs | steps over 2 ms (GC in them; descheduled) | GC pauses | GC in worst step |',
    '| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | --- | --- |',
  ];
  for (const r of rows) {
    const kinds = Object.entries(r.gc.byKind)
      .map(([k, n]) => `${n} ${k}`)
      .join(', ');
    const inWorst =
      r.worstStepGc.length === 0
        ? 'none'
        : r.worstStepGc.map((p) => `${p.kind} ${f1(p.duration * 1000)} µs`).join(', ');
    lines.push(
      `| ${r.label} | ${r.steps} | ${f1(r.meanStepUs)} | ${f1(r.medianStepUs)} | ${f1(r.p99StepUs)} | ` +
        `${f1(r.worstStepUs)} | break ${r.worstBreak}, step ${r.worstStepInBreak} | ${f1(r.cpuMeanStepUs)} | ` +
        `${r.over2ms} (${r.over2msWithGc}; ${r.over2msDescheduled}) | ` +
        `${r.gc.count} (${kinds || 'none'}), ${f1(r.gc.totalMs)} ms in all, longest ${f1(r.gc.longestMs * 1000)} µs | ${inWorst} |`,
    );
  }
  const r = rows[0];
  if (r) {
    lines.push(
      '',
      `Slowest steps (${r.label}): ` +
        r.slowest
          .map(
            (x) =>
              `${f1(x.us)} µs (break ${x.breakSeed}, step ${x.step}; CPU ${f1(x.cpuUs)} µs, GC ${f1(x.gcMs * 1000)} µs)`,
          )
          .join('; ') +
        '.',
    );
  }
  return lines.join('\n');
}

const f1 = (x: number) => (Number.isFinite(x) ? x.toFixed(1) : String(x));
