/**
 * The pool page's scenes in words, for the canvas's live description (src/app/liveDescription.ts):
 * what a student sees, in the numbers the side panel uses. Pure: a snapshot in, a sentence out.
 */
import type { Vec2 } from '../../physics';
import type { WorksheetSnapshot } from '../snapshots/worksheet';
import type { PoolSnapshot } from '../snapshots/pool';

const f = (x: number): string => (Math.abs(x) < 0.005 ? '0' : x.toFixed(2));
const v = (p: Vec2): string => `(${f(p.x)}, ${f(p.y)})`;
const speed = (p: Vec2): number => Math.hypot(p.x, p.y);

export function describeWorksheet(s: WorksheetSnapshot): string {
  const b = s.ball;
  const moving =
    speed(b.velocity) > 1e-9 ? `moving ${v(b.velocity)}, speed ${f(speed(b.velocity))}` : 'at rest';
  const parts = [
    `Ball at ${v(b.position)}, radius ${f(b.radius)}, ${moving}.`,
    `Wall from a (bottom) ${v(s.wall.a)} to b (top) ${v(s.wall.b)}.`,
    s.colliding
      ? 'The ball touches the wall: collision detected.'
      : `Distance to the wall ${f(s.overlay.distance)}: no collision.`,
  ];
  if (s.lastBounce) {
    parts.push(`Last bounce: vi ${v(s.lastBounce.vi)} became vf ${v(s.lastBounce.vf)}.`);
  }
  if (s.paused) parts.push('Paused.');
  return parts.join(' ');
}

export function describeTable(s: PoolSnapshot): string {
  const on = s.balls.filter((b) => !b.pocketed);
  const moving = on.filter((b) => speed(b.velocity) > 1e-3).length;
  const cue = on.find((b) => b.id === 0);
  const parts = [
    `${on.length} ball${on.length === 1 ? '' : 's'} on the table, ${moving} moving; ${s.potted} potted.`,
    cue ? `Cue ball at ${v(cue.position)} m.` : 'The cue ball is off the table.',
  ];
  if (s.paused) parts.push('Paused.');
  return parts.join(' ');
}
