/**
 * `node --import tsx scripts/benchPlayedChild.ts LABEL MODULE BREAKS`: plays BREAKS seeded breaks
 * of the pool module at MODULE (a checkout's src/sim/pool/index.ts) in this fresh process, which
 * loads nothing else (benchPlayed.ts playPoolBreaks), and prints the result as JSON.
 */
import { loadAgainst } from './benchAgainst';
import { type PoolModule, playPoolBreaks } from './benchPlayed';

const [label, path, breaks] = process.argv.slice(2);
if (label === undefined || path === undefined || !(Number(breaks) >= 1)) {
  throw new Error('usage: benchPlayedChild.ts LABEL MODULE BREAKS');
}
const pool = await loadAgainst<PoolModule>(path, ['rackBreak', 'stepTable', 'isSettled']);
process.stdout.write(JSON.stringify(await playPoolBreaks(label, pool, Number(breaks))));
