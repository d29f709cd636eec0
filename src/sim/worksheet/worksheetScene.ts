/**
 * Kept only so the files that still import this path (src/sim/pool/poolScene.ts and
 * src/lab/caseLink.ts, owned by other helpers this session) build; import from
 * `src/sim/worksheet` (its index.ts) instead. Remove once nothing imports it.
 */
export * from './index';
