/**
 * The pool debugger case for one lab case: the ball as it was just before the case first failed
 * (or at the start, for a case that never failed), the scene's walls, the method and the step,
 * paused. The wall nearest the ball gets the draggable handles. The page turns it into a link
 * with src/app/poolUrl.ts `encodeWorksheetUrl` (the lab layer does not import the app). DOM-free.
 */
import { distanceToSegment, type Method, type Segment } from '../physics/index';
import type { WorksheetSpec } from '../sim/worksheet/worksheetScene';
import type { MethodName } from './methods';
import type { Row } from './run';
import { buildScene } from './scenes';

/** The debugger's method for a lab method (the engines and auto open as swept, the exact one). */
export function debuggerMethod(name: MethodName): { method: Method; substeps?: number } {
  if (name === 'discrete' || name === 'pushout') return { method: name };
  const m = /^substep-(\d+)$/.exec(name);
  if (m) return { method: 'substep', substeps: Number(m[1]) };
  return { method: 'swept' };
}

export type DebuggerCase =
  | Readonly<{ scene: 'worksheet'; spec: WorksheetSpec }>
  | Readonly<{ scene: 'pool'; query: string }>;

/** The debugger case for `row`: a worksheet spec, or for the 16-ball break the full table's query. */
export function debuggerCase(
  row: Pick<Row, 'scene' | 'method' | 'speed' | 'dt' | 'failureBalls'>,
): DebuggerCase {
  const { method, substeps } = debuggerMethod(row.method);
  if (row.scene === 'pool-break') {
    // The debugger's worksheet holds one ball: the break opens on the full table instead.
    const sub = substeps !== undefined ? `&substeps=${substeps}` : '';
    return { scene: 'pool', query: `?scene=pool&method=${method}${sub}&dt=${row.dt}&paused=1` };
  }
  const scene = buildScene(row.scene, row.speed);
  const ball = row.failureBalls?.[0] ?? scene.balls[0]!;
  const walls = scene.walls.slice();
  let nearest = 0;
  for (let i = 1; i < walls.length; i++) {
    if (
      distanceToSegment(ball.position, walls[i]!) <
      distanceToSegment(ball.position, walls[nearest]!)
    ) {
      nearest = i;
    }
  }
  const [wall] = walls.splice(nearest, 1) as [Segment];
  const xs = scene.table.map((p) => p.x);
  const ys = scene.table.map((p) => p.y);
  const pad = 2 * scene.radius;
  return {
    scene: 'worksheet',
    spec: {
      ball: ball.position,
      velocity: ball.velocity,
      radius: ball.radius,
      wall,
      walls,
      method,
      ...(substeps !== undefined ? { substeps } : {}),
      dt: row.dt,
      paused: true,
      table: {
        min: { x: Math.min(...xs) - pad, y: Math.min(...ys) - pad },
        max: { x: Math.max(...xs) + pad, y: Math.max(...ys) + pad },
      },
    },
  };
}
