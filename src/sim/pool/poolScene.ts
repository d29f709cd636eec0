/**
 * Kept only so files that still import '…/sim/pool/poolScene' compile while their owners move
 * to '…/sim/pool' (src/sim/pool/index.ts, the one public API). Delete when nothing imports it.
 */
export * from './index';
