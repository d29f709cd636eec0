/**
 * Lighthouse 12.2.3 on the built site: every page, desktop and mobile, one after another.
 *
 *   npm run lighthouse                     # build into a temporary folder, serve it, audit it
 *   npm run lighthouse -- --dist /tmp/d    # audit an existing build
 *   npm run lighthouse -- --runs 3         # the median of 3 runs per page and form factor
 *   npm run lighthouse -- --pages pong.html,pool.html --forms desktop
 *   npm run lighthouse -- --why            # also the two scripts busiest on the main thread
 *
 * Prints, per page and form factor, the performance, accessibility, best-practices and SEO
 * scores, cumulative layout shift and total blocking time, with the load average before and
 * after, and exits non-zero when a page misses the targets (layout shift ≤ 0.02 everywhere,
 * accessibility 100, performance ≥ 90 on desktop). Not run in CI: the scores depend on the
 * machine's load, so report them with it (docs/testing.md).
 *
 * The browser is the one the tests use (tests/e2e/harness.ts findChromium), started with the
 * tests' flags, a fresh profile and a DevTools port for Lighthouse; the site is served by
 * `vite preview` on 127.0.0.1.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtemp, rm } from 'node:fs/promises';
import { loadavg, tmpdir } from 'node:os';
import { parseArgs } from 'node:util';
import { join, resolve } from 'node:path';
import lighthouse, { desktopConfig } from 'lighthouse';
import { CHROMIUM_ARGS, findChromium } from '../tests/e2e/harness';
import { serveBuild } from './serveBuild';

const PAGES = [
  'index.html',
  'pong.html',
  'pool.html',
  'pool.html?scene=pool',
  'lab.html',
  'findings.html',
  'teacher.html',
];
type Form = 'desktop' | 'mobile';

type Scores = {
  performance: number;
  accessibility: number;
  bestPractices: number;
  seo: number;
  cls: number;
  tbtMs: number;
  fcpMs: number;
  lcpMs: number;
  /** The main thread's longest tasks' owners, for finding what blocks (bootup-time). */
  busiest: string;
};

const { values: args } = parseArgs({
  options: {
    runs: { type: 'string' },
    pages: { type: 'string' },
    forms: { type: 'string' },
    dist: { type: 'string' },
    why: { type: 'boolean' },
  },
  strict: false,
});
const argValue = (name: 'runs' | 'pages' | 'forms' | 'dist'): string | undefined =>
  typeof args[name] === 'string' ? args[name] : undefined;

/** The median of `xs` (the middle value; the lower middle for an even count). */
function median(xs: readonly number[]): number {
  const s = xs.slice().sort((a, b) => a - b);
  return s[Math.floor((s.length - 1) / 2)]!;
}

/** Starts Chromium with a DevTools port; resolves once it says where it listens. */
async function startChromium(profile: string): Promise<{ port: number; proc: ChildProcess }> {
  const proc = spawn(
    findChromium(),
    [...CHROMIUM_ARGS, `--user-data-dir=${profile}`, '--remote-debugging-port=0', 'about:blank'],
    { stdio: ['ignore', 'ignore', 'pipe'] },
  );
  const port = await new Promise<number>((done, fail) => {
    let said = '';
    proc.stderr!.on('data', (chunk: Buffer) => {
      said += chunk.toString();
      const m = /DevTools listening on ws:\/\/[^:]+:(\d+)\//.exec(said);
      if (m) done(Number(m[1]));
    });
    proc.on('exit', (code) =>
      fail(new Error(`Chromium exited (${code}) before it listened:\n${said}`)),
    );
  });
  return { port, proc };
}

async function audit(url: string, port: number, form: Form): Promise<Scores> {
  const result = await lighthouse(
    url,
    { port, output: 'json', logLevel: 'error' },
    form === 'desktop' ? desktopConfig : undefined,
  );
  if (!result) throw new Error(`Lighthouse gave no result for ${url}`);
  const { categories, audits } = result.lhr;
  const score = (k: string) => Math.round((categories[k]?.score ?? 0) * 100);
  return {
    performance: score('performance'),
    accessibility: score('accessibility'),
    bestPractices: score('best-practices'),
    seo: score('seo'),
    cls: audits['cumulative-layout-shift']?.numericValue ?? NaN,
    tbtMs: audits['total-blocking-time']?.numericValue ?? NaN,
    fcpMs: audits['first-contentful-paint']?.numericValue ?? NaN,
    lcpMs: audits['largest-contentful-paint']?.numericValue ?? NaN,
    busiest: busiestScripts(audits['bootup-time']?.details),
  };
}

/** The two scripts with the most main-thread time (bootup-time's table), as "file 123 ms". */
function busiestScripts(details: unknown): string {
  const items = (details as { items?: { url?: string; total?: number }[] } | undefined)?.items;
  return (items ?? [])
    .slice()
    .sort((a, b) => (b.total ?? 0) - (a.total ?? 0))
    .slice(0, 2)
    .map((i) => `${(i.url ?? '?').split('/').pop()} ${Math.round(i.total ?? 0)} ms`)
    .join(', ');
}

/** The targets a page misses, in words (none: []). */
export function misses(s: Scores, form: Form): string[] {
  const out: string[] = [];
  if (!(s.cls <= 0.02)) out.push(`layout shift ${s.cls.toFixed(3)} > 0.02`);
  if (s.accessibility < 100) out.push(`accessibility ${s.accessibility} < 100`);
  if (form === 'desktop' && s.performance < 90) out.push(`performance ${s.performance} < 90`);
  return out;
}

async function main(): Promise<void> {
  const root = resolve(import.meta.dirname, '..');
  const runs = Math.max(1, Number(argValue('runs') ?? 1));
  const pages = argValue('pages')?.split(',') ?? PAGES;
  const forms = (argValue('forms')?.split(',') ?? ['desktop', 'mobile']) as Form[];
  const site = await serveBuild(root, argValue('dist'));
  const base = site.base;
  const profile = await mkdtemp(join(tmpdir(), 'ricochet-lighthouse-profile-'));
  const chrome = await startChromium(profile);
  const loadBefore = loadavg();
  let failed = 0;
  try {
    console.log(`Lighthouse on ${base} (${runs} run${runs === 1 ? '' : 's'} each, median)`);
    console.log('page | form | perf | a11y | best | seo | CLS | TBT ms | FCP ms | LCP ms');
    for (const page of pages) {
      for (const form of forms) {
        const all: Scores[] = [];
        for (let i = 0; i < runs; i++)
          all.push(await audit(new URL(page, base).href, chrome.port, form));
        const m: Scores = {
          performance: median(all.map((s) => s.performance)),
          accessibility: median(all.map((s) => s.accessibility)),
          bestPractices: median(all.map((s) => s.bestPractices)),
          seo: median(all.map((s) => s.seo)),
          cls: median(all.map((s) => s.cls)),
          tbtMs: median(all.map((s) => s.tbtMs)),
          fcpMs: median(all.map((s) => s.fcpMs)),
          lcpMs: median(all.map((s) => s.lcpMs)),
          busiest: all[0]!.busiest,
        };
        const miss = misses(m, form);
        if (miss.length > 0) failed++;
        console.log(
          `${page} | ${form} | ${m.performance} | ${m.accessibility} | ${m.bestPractices} | ${m.seo} | ${m.cls.toFixed(3)} | ${Math.round(m.tbtMs)} | ${Math.round(m.fcpMs)} | ${Math.round(m.lcpMs)}${miss.length ? `  MISSES: ${miss.join('; ')}` : ''}`,
        );
        if (args.why === true) console.log(`  main thread: ${m.busiest}`);
      }
    }
  } finally {
    chrome.proc.kill();
    await new Promise((done) => chrome.proc.once('exit', done));
    await rm(profile, { recursive: true, force: true });
    await site.close();
  }
  const loadAfter = loadavg();
  console.log(
    `load average before ${loadBefore.map((l) => l.toFixed(1)).join(' ')}, after ${loadAfter.map((l) => l.toFixed(1)).join(' ')}`,
  );
  if (failed > 0) {
    console.log(`${failed} page and form pairs miss a target`);
    process.exitCode = 1;
  }
}

await main();
