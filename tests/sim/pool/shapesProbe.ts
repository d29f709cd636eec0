/**
 * Run by shapes.test.ts in a fresh node process (`node --allow-natives-syntax --import tsx`),
 * printing JSON: how many V8 shapes (maps) the table's states and balls come in. It racks and
 * plays seeded breaks to rest, shoots, places the cue ball, switches method and re-racks, and
 * keeps every state and ball made on the way (stepped, settled, after a scratch, potted,
 * escaped); two objects share a shape when V8's %HaveSameMap says so (a natives call, hence
 * the flag and the fresh process).
 */
import {
  type PoolBall,
  type TableState,
  applyPoolAction,
  isSettled,
  rackBreak,
  stepTable,
} from '../../../src/sim/pool';

const sameMap = new Function('a', 'b', 'return %HaveSameMap(a, b)') as (
  a: object,
  b: object,
) => boolean;

/** How many distinct shapes among `objects`. */
function shapes(objects: readonly object[]): number {
  const kinds: object[] = [];
  for (const o of objects) if (!kinds.some((k) => sameMap(k, o))) kinds.push(o);
  return kinds.length;
}

const states: TableState[] = [];
const balls: PoolBall[] = [];
const keep = (s: TableState) => {
  states.push(s);
  balls.push(...s.balls);
};
for (let seed = 1; seed <= 12; seed++) {
  let s = rackBreak({ seed, speed: 6 + (seed % 7), angle: (seed % 5) - 2 });
  keep(s);
  for (let i = 0; i < 4000 && !isSettled(s); i++) {
    s = stepTable(s).state;
    keep(s);
  }
  const cue = s.balls.find((b) => b.id === 0)!;
  const placed = applyPoolAction(s, { type: 'placeBall', id: 0, to: cue.position }).state;
  const shot = applyPoolAction(placed, { type: 'shoot', velocity: { x: 1.5, y: 0.25 } }).state;
  const method = applyPoolAction(shot, { type: 'setMethod', method: 'discrete' }).state;
  const rerack = applyPoolAction(method, { type: 'rerack' }).state;
  for (const x of [placed, shot, method, rerack]) keep(x);
}
const pocketed = balls.filter((b) => b.pocketed).length;
console.log(
  JSON.stringify({ states: shapes(states), balls: shapes(balls), pocketed, count: states.length }),
);
