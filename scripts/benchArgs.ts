/**
 * The bench's command line (scripts/bench.ts): parsing, and the checks that must happen before
 * anything runs. Bugs fixed here (issue 10 item 23): a bad `--out` (a folder, a path under a
 * file, an unwritable place) was found only after the whole grid had run, and
 * `--scenes pong,pong --methods swept,swept` ran each case four times.
 */
import { closeSync, mkdirSync, openSync, statSync, writeSync } from 'node:fs';
import { dirname } from 'node:path';
import { isMethodName } from '../src/lab/names';
import { SCENE_IDS } from '../src/lab/scenes';

export type BenchArgs = {
  poolTable: boolean;
  poolBreak: boolean;
  /** --world: the multi-ball swept world's contacts per CPU-second (scripts/benchWorld.ts). */
  world: boolean;
  /** --gas: the gas table, Ricochet's world against the engines (scripts/benchGas.ts). */
  gas: boolean;
  /** --gas: area fractions (with --ns: every n at each; alone: the default cases at these). */
  fractions: number[] | null;
  /** --gas: simulated seconds of warm-up and of timing per run. */
  warmup: number | null;
  seconds: number | null;
  /**
   * --pool-break: another checkout's src/sim/pool/index.ts; --world and --gas: its
   * src/lab/methods.ts; timed side by side.
   */
  against: string | null;
  /**
   * --pool-break: interleaved repeats of every step; --world: of every case (minimum kept);
   * --gas: of every run (min and median kept).
   */
  repeats: number | null;
  scaling: boolean;
  quick: boolean;
  out: string | null;
  clock: 'wall' | 'cpu';
  scenes: string[] | null;
  methods: string[] | null;
  ns: number[] | null;
  jobs: number;
};

/** A comma list without empty items and without repeats, in first-seen order. */
function list(v: string): string[] {
  return [...new Set(v.split(',').filter((s) => s !== ''))];
}

/** Parses the bench's arguments; an Error with a readable message for anything wrong. */
export function parseBenchArgs(argv: readonly string[]): BenchArgs {
  const args: BenchArgs = {
    poolTable: false,
    poolBreak: false,
    world: false,
    gas: false,
    fractions: null,
    warmup: null,
    seconds: null,
    against: null,
    repeats: null,
    scaling: false,
    quick: false,
    out: null,
    clock: 'wall',
    scenes: null,
    methods: null,
    ns: null,
    jobs: 1,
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
    else if (a === '--scaling') args.scaling = true;
    else if (a === '--pool-break') args.poolBreak = true;
    else if (a === '--world') args.world = true;
    else if (a === '--gas') args.gas = true;
    else if (a === '--fractions') {
      const fs = list(value()).map(Number);
      for (const f of fs) {
        if (!(f > 0 && f <= 0.65)) {
          throw new Error(
            `--fractions takes area fractions above 0 and at most 0.65 (got ${fs.join(',')})`,
          );
        }
      }
      args.fractions = [...new Set(fs)];
    } else if (a === '--warmup' || a === '--seconds') {
      const t = Number(value());
      const low = a === '--warmup' ? 0 : 1 / 60;
      if (!(t >= low && t <= 60)) {
        throw new Error(`${a} takes simulated seconds from ${a === '--warmup' ? 0 : '1/60'} to 60`);
      }
      if (a === '--warmup') args.warmup = t;
      else args.seconds = t;
    } else if (a === '--against') args.against = value();
    else if (a === '--repeats') {
      const n = Number(value());
      if (!Number.isInteger(n) || n < 1 || n > 1000) {
        throw new Error(`--repeats must be a whole number from 1 to 1000`);
      }
      args.repeats = n;
    } else if (a === '--out') args.out = value();
    else if (a === '--clock') {
      const v = value();
      if (v !== 'wall' && v !== 'cpu') throw new Error(`--clock must be wall or cpu (got ${v})`);
      args.clock = v;
    } else if (a === '--scenes') args.scenes = list(value());
    else if (a === '--methods') args.methods = list(value());
    else if (a === '--ns') {
      const ns = list(value()).map(Number);
      for (const n of ns) {
        if (!Number.isInteger(n) || n < 1 || n > 100000) {
          throw new Error(`--ns takes whole numbers from 1 to 100000 (got ${ns.join(',')})`);
        }
      }
      args.ns = [...new Set(ns)];
    } else if (a === '--jobs') {
      const n = Number(value());
      if (!Number.isInteger(n) || n < 1 || n > 64) {
        throw new Error(`--jobs must be a whole number from 1 to 64`);
      }
      args.jobs = n;
    } else throw new Error(`unknown option ${a} (see the comment at the top of scripts/bench.ts)`);
  }
  if (args.repeats !== null && !args.poolBreak && !args.world && !args.gas) {
    throw new Error('--repeats goes with --pool-break, --world or --gas');
  }
  if (args.against !== null && !args.poolBreak && !args.world && !args.gas) {
    throw new Error('--against goes with --pool-break, --world or --gas');
  }
  if ([args.poolBreak, args.world, args.gas].filter(Boolean).length > 1) {
    throw new Error('--pool-break, --world and --gas run one at a time');
  }
  if ((args.fractions || args.warmup !== null || args.seconds !== null) && !args.gas) {
    throw new Error('--fractions, --warmup and --seconds go with --gas');
  }
  for (const s of args.scenes ?? []) {
    if (!(SCENE_IDS as readonly string[]).includes(s))
      throw new Error(`unknown scene ${s} (${SCENE_IDS.join(', ')})`);
  }
  for (const m of args.methods ?? []) {
    if (!isMethodName(m)) throw new Error(`unknown method ${m}`);
  }
  return args;
}

/**
 * Makes sure `out` can be written, before any case runs: its folder is created, a folder at
 * `out` itself or a file where a folder should be is refused, and a placeholder is written and
 * flushed (so a read-only place or a full disk fails now, not after the grid). Throws an Error
 * naming the path and the reason.
 */
export function checkOut(out: string): void {
  let isDir = false;
  try {
    isDir = statSync(out).isDirectory();
  } catch {
    // does not exist yet: fine
  }
  if (isDir) throw new Error(`--out ${out} is a folder; give a file name`);
  try {
    mkdirSync(dirname(out), { recursive: true });
    const fd = openSync(out, 'w');
    try {
      writeSync(fd, '{"pending": "the bench is running"}\n');
    } finally {
      closeSync(fd);
    }
  } catch (err) {
    const why = err instanceof Error ? err.message : String(err);
    throw new Error(`cannot write --out ${out}: ${why}`, { cause: err });
  }
}
