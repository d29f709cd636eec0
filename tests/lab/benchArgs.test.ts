/**
 * The bench's command line (scripts/benchArgs.ts). Regressions of issue 10 item 23: a bad --out
 * was found only after the whole grid had run, and repeated --scenes / --methods ran each case
 * several times.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkOut, parseBenchArgs } from '../../scripts/benchArgs';

describe('bench arguments', () => {
  it('drops repeated scenes, methods and sizes, keeping the first order', () => {
    const a = parseBenchArgs([
      '--scenes',
      'pong,pong,wedge-5,pong',
      '--methods',
      'swept,swept,auto',
    ]);
    expect(a.scenes).toEqual(['pong', 'wedge-5']);
    expect(a.methods).toEqual(['swept', 'auto']);
    expect(parseBenchArgs(['--scaling', '--ns', '100,16,100']).ns).toEqual([100, 16]);
  });

  it('refuses unknown names, bad sizes and bad job counts with a readable message', () => {
    expect(() => parseBenchArgs(['--scenes', 'pong,nope'])).toThrow(/unknown scene nope/);
    expect(() => parseBenchArgs(['--methods', 'warp'])).toThrow(/unknown method warp/);
    expect(() => parseBenchArgs(['--ns', '10,abc'])).toThrow(/--ns/);
    expect(() => parseBenchArgs(['--jobs', '0'])).toThrow(/--jobs/);
    expect(() => parseBenchArgs(['--out'])).toThrow(/needs a value/);
  });

  it('--pool-break takes --against PATH and --repeats N, which need it', () => {
    const a = parseBenchArgs([
      '--pool-break',
      '--against',
      '/tmp/main/src/sim/pool/index.ts',
      '--repeats',
      '21',
    ]);
    expect([a.poolBreak, a.against, a.repeats]).toEqual([
      true,
      '/tmp/main/src/sim/pool/index.ts',
      21,
    ]);
    expect(parseBenchArgs(['--pool-break']).repeats).toBeNull();
    expect(() => parseBenchArgs(['--against', 'x.ts'])).toThrow(
      /goes with --pool-break, --world or --gas/,
    );
    expect(() => parseBenchArgs(['--pool-break', '--repeats', '0'])).toThrow(/--repeats/);
    expect(() => parseBenchArgs(['--pool-break', '--repeats', '2.5'])).toThrow(/--repeats/);
  });

  it('--world takes --against PATH, --ns and --repeats, and does not run with --pool-break', () => {
    const a = parseBenchArgs([
      '--world',
      '--against',
      '/tmp/main/src/lab/methods.ts',
      '--ns',
      '100',
    ]);
    expect([a.world, a.poolBreak, a.against, a.ns]).toEqual([
      true,
      false,
      '/tmp/main/src/lab/methods.ts',
      [100],
    ]);
    expect(parseBenchArgs(['--world', '--repeats', '4']).repeats).toBe(4);
    expect(() => parseBenchArgs(['--world', '--pool-break'])).toThrow(/one at a time/);
  });
});

describe('checkOut: a bad --out is refused before anything runs', () => {
  const dir = mkdtempSync(join(tmpdir(), 'ricochet-bench-'));

  it('a folder is refused', () => {
    expect(() => checkOut(dir)).toThrow(/is a folder/);
  });

  it('a path under a file is refused', () => {
    const file = join(dir, 'plain.txt');
    writeFileSync(file, 'x');
    expect(() => checkOut(join(file, 'out.json'))).toThrow(/cannot write/);
  });

  it('a good path gets its folders and a placeholder at once', () => {
    const out = join(dir, 'deep', 'er', 'bench.json');
    checkOut(out);
    expect(readFileSync(out, 'utf8')).toMatch(/pending/);
  });
});
