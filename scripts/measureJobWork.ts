/**
 * Measures the lab's job work (src/app/lab/estimates.ts JOB_WORK, LATER_JOB, PROBE_WAIT_UNITS,
 * PROBE_STEPS) in Chromium, as a student's page would: each round opens fresh pages of the
 * built lab, lets the page-thread calibration finish, points at the experiment's controls (the
 * workers start and run the probe, src/lab/probe.ts), runs the grid and notes when each case
 * came in. A job's time is from the moment its worker took it (the pool deals the next job to
 * the first worker free: the k-th job to end frees the worker for job `workers + k`) to its
 * last case; its work is that over the page's probe unit (estimates.ts probeUnitMs).
 *
 *   npx vite build --outDir /tmp/d && npx tsx scripts/measureJobWork.ts --dist /tmp/d --rounds 4
 *   npx tsx scripts/measureJobWork.ts --fit /tmp/job-work.jsonl     # the table from saved runs
 *
 * Every page's record is appended to `--out` (default /tmp/job-work.jsonl) as one JSON line, so
 * runs at several loads can be fitted together. The figures are medians over pages: under load
 * one page's figure moves by a third.
 */
import { appendFileSync, readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium, type Page } from 'playwright-core';
import type {} from '../src/app/lab/hook'; // window.ricochetLab
import { probeUnitMs } from '../src/app/lab/estimates';
import { CHROMIUM_ARGS, findChromium } from '../tests/e2e/harness';
import { serveBuild } from './serveBuild';

/** One page's run: the probe, the calibration, and each case's arrival (s after Run). */
export type JobWorkRecord = Readonly<{
  grid: string;
  load: number;
  workers: number;
  estimate: number;
  runSeconds: number;
  readyMs: number;
  startupMs: readonly number[];
  compileMs: readonly (readonly number[])[];
  timedMs: readonly (readonly number[])[];
  stepsPerSecond: number | null;
  /** [seconds after Run, job `scene@speed`] for every case, in arrival order. */
  arrivals: readonly (readonly [number, string])[];
}>;

/** One job of a run: when its worker took it, when its last case came, and its place on it. */
export type JobSpan = Readonly<{ job: string; start: number; end: number; first: boolean }>;

/**
 * Each job's span in a run on `workers` workers, from its cases' arrivals. Jobs are dealt in
 * the order their first case came (a job's first case comes after it was dealt, and the pool
 * deals in order); the first `workers` jobs start at 0, and the k-th job to end (k from 0)
 * frees the worker that takes job `workers + k`, so that job starts then and is not that
 * worker's first.
 */
export function jobSpans(
  arrivals: readonly (readonly [number, string])[],
  workers: number,
): JobSpan[] {
  const order: string[] = [];
  const end = new Map<string, number>();
  for (const [t, job] of arrivals) {
    if (!end.has(job)) order.push(job);
    end.set(job, Math.max(end.get(job) ?? 0, t));
  }
  const ends = [...end.values()].sort((a, b) => a - b);
  return order.map((job, k) => ({
    job,
    start: k < workers ? 0 : ends[k - workers]!,
    end: end.get(job)!,
    first: k < workers,
  }));
}

const median = (xs: readonly number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

/** The table from many pages' records: each job's work, and the probe's own figures. */
export function fit(records: readonly JobWorkRecord[]): string[] {
  const work = new Map<string, { first: number[]; later: number[] }>();
  const waits: number[] = [];
  const steps: number[] = [];
  for (const r of records) {
    const unit = probeUnitMs(r);
    if (unit === null) continue;
    waits.push(r.readyMs / unit);
    if (r.stepsPerSecond) steps.push((r.stepsPerSecond * unit) / 1000);
    for (const span of jobSpans(r.arrivals, r.workers)) {
      const w = work.get(span.job) ?? { first: [], later: [] };
      (span.first ? w.first : w.later).push(((span.end - span.start) * 1000) / unit);
      work.set(span.job, w);
    }
  }
  const f = (xs: number[]) => (xs.length ? `${median(xs).toFixed(2)} (${xs.length})` : '-');
  const lines = [`${records.length} pages; job: work as a first job, as a later job (pages)`];
  const ratios: number[] = [];
  for (const [job, w] of [...work].sort(([a], [b]) => a.localeCompare(b))) {
    lines.push(`  ${job}: ${f(w.first)}, ${f(w.later)}`);
    if (w.first.length && w.later.length) ratios.push(median(w.later) / median(w.first));
  }
  lines.push(
    `later job / first, median over jobs: ${ratios.length ? median(ratios).toFixed(2) : '-'}`,
  );
  lines.push(`probe wait in units: ${f(waits)}; calibration steps per unit: ${f(steps)}`);
  return lines;
}

async function until(page: Page, source: string, timeoutMs: number): Promise<void> {
  const end = Date.now() + timeoutMs;
  while (!(await page.evaluate(source))) {
    if (Date.now() > end) throw new Error(`still not true after ${timeoutMs} ms: ${source}`);
    await page.waitForTimeout(100);
  }
}

/** One fresh page of `query`: the calibration, the probe, the run and every case's arrival. */
async function measure(page: Page, url: string, grid: string): Promise<JobWorkRecord> {
  await page.goto(url);
  await until(page, 'window.ricochetLab?.calibration() != null', 30_000);
  await page.hover('#grid');
  await until(
    page,
    "document.querySelector('#grid').selectedOptions[0].dataset.source === 'probe'",
    300_000,
  );
  const estimate = await page.evaluate(() =>
    Number(
      (document.getElementById('grid') as HTMLSelectElement).selectedOptions[0]!.dataset.estimate,
    ),
  );
  await page.evaluate(() => {
    const w = window as unknown as { arrivals: [number, string][]; t0: number; t1?: number };
    w.arrivals = [];
    new MutationObserver(() => {
      const rows = window.ricochetLab!.rows();
      const t = (performance.now() - w.t0) / 1000;
      for (const r of rows.slice(w.arrivals.length)) w.arrivals.push([t, `${r.scene}@${r.speed}`]);
      const state = document.body.dataset.labState;
      if (state !== 'running' && state !== 'idle') w.t1 ??= t;
    }).observe(document.body, {
      attributes: true,
      childList: true,
      subtree: true,
      characterData: true,
    });
    w.t0 = performance.now();
    document.getElementById('run')!.click();
  });
  await until(page, 'window.t1 !== undefined', 900_000);
  const r = await page.evaluate((g) => {
    const w = window as unknown as { arrivals: [number, string][]; t1: number };
    const lab = window.ricochetLab!;
    const p = lab.probed()!;
    const c = lab.calibration();
    return {
      grid: g,
      load: 0,
      workers: lab.workers,
      estimate: 0,
      runSeconds: w.t1,
      readyMs: p.readyMs,
      startupMs: p.startupMs,
      compileMs: p.compileMs,
      timedMs: p.timedMs,
      stepsPerSecond: c ? c.stepsPerSecond : null,
      arrivals: w.arrivals,
    };
  }, grid);
  return { ...r, estimate };
}

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      dist: { type: 'string' },
      rounds: { type: 'string', default: '3' },
      grids: { type: 'string', default: 'quick,scene:wedge-15,scene:paper-wall' },
      out: { type: 'string', default: '/tmp/job-work.jsonl' },
      fit: { type: 'string' },
    },
  });
  if (values.fit) {
    const records = values.fit
      .split(',')
      .flatMap((f) => readFileSync(f, 'utf8').split('\n').filter(Boolean))
      .map((l) => JSON.parse(l) as JobWorkRecord);
    console.log(fit(records).join('\n'));
    return;
  }
  const served = await serveBuild(resolve(import.meta.dirname, '..'), values.dist);
  const browser = await chromium.launch({ executablePath: findChromium(), args: CHROMIUM_ARGS });
  const records: JobWorkRecord[] = [];
  try {
    for (let round = 0; round < Number(values.rounds); round++) {
      for (const grid of values.grids.split(',')) {
        const [kind, scene] = grid.split(':');
        const query = scene ? `?scene=${scene}&grid=${kind}` : `?grid=${kind}`;
        const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
        const page = await context.newPage();
        const r = {
          ...(await measure(page, `${served.base}lab.html${query}`, grid)),
          load: loadavg()[0]!,
        };
        await context.close();
        appendFileSync(values.out, `${JSON.stringify(r)}\n`);
        records.push(r);
        console.log(
          `${grid}: estimate ${r.estimate.toFixed(2)} s, run ${r.runSeconds.toFixed(2)} s, ratio ${(r.runSeconds / r.estimate).toFixed(2)} (load ${r.load.toFixed(1)})`,
        );
      }
    }
  } finally {
    await browser.close();
    await served.close();
  }
  console.log(fit(records).join('\n'));
}

if (process.argv[1] && resolve(process.argv[1]) === resolve(import.meta.filename)) await main();
