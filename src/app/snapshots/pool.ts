/**
 * The JSON snapshot `window.ricochet.state()` returns for the full table. (Until the physics
 * helper moves `poolSnapshot` here from src/sim/pool, this re-exports it.)
 */
export { poolSnapshot } from '../../sim/pool/poolScene';
