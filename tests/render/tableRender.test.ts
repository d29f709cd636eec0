/**
 * The table under lab rules (pockets closed, src/sim/pool TableRules) must look closed: a lab
 * link opened on the pool page once drew six open pockets that the balls then bounced off,
 * because the renderer drew the pockets whatever the rules said. A recording 2D context counts
 * the pocket holes (the only fills in #050505) and the straight cushion strokes.
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../src/render/canvas';
import { type TableFrame, drawTable } from '../../src/render/pool/tableRender';
import { LAB_TABLE_RULES, rackBreak } from '../../src/sim/pool';

type Recorded = { holes: number; lines: number };

/** A CanvasRenderingContext2D stand-in: every method is a no-op; fills and line strokes counted. */
function recorder(): { ctx: CanvasRenderingContext2D; seen: Recorded } {
  const seen: Recorded = { holes: 0, lines: 0 };
  const state: Record<string | symbol, unknown> = { fillStyle: '#000' };
  let path: string[] = [];
  const ctx = new Proxy(state, {
    get(target, key) {
      if (key in target && typeof target[key] !== 'function') return target[key];
      if (key === 'measureText') return (t: string) => ({ width: t.length * 7 });
      return () => {
        if (key === 'beginPath') path = [];
        else if (key === 'arc' || key === 'lineTo' || key === 'moveTo') path.push(String(key));
        else if (key === 'fill' && target.fillStyle === '#050505' && path.includes('arc'))
          seen.holes++;
        else if (key === 'stroke' && path.length === 2 && path[0] === 'moveTo') seen.lines++;
        return undefined;
      };
    },
    set(target, key, value) {
      target[key] = value;
      return true;
    },
  }) as unknown as CanvasRenderingContext2D;
  return { ctx, seen };
}

function frame(pockets: boolean): TableFrame {
  const state = rackBreak(pockets ? {} : { rules: LAB_TABLE_RULES });
  const hx = state.table.dimensions.length / 2 + 0.2;
  const hy = state.table.dimensions.width / 2 + 0.2;
  const size = { width: 1000, height: 560 };
  return {
    view: fitView({ min: { x: -hx, y: -hy }, max: { x: hx, y: hy } }, size, { yUp: true }),
    size,
    table: state.table,
    pockets,
    balls: state.balls,
    trails: [],
    contacts: [],
    capsules: [],
    aim: null,
    cue: null,
    dragId: null,
    refused: null,
    message: null,
    layers: { trails: false, contacts: false, capsule: false, aim: false },
    font: 14,
    mark: null,
  };
}

describe('drawTable and the table rules', () => {
  it('draws the six pocket holes on the real table', () => {
    const { ctx, seen } = recorder();
    drawTable(ctx, frame(true));
    expect(seen.holes).toBe(6);
  });

  it('draws no holes with the pockets closed, and each mouth as one more cushion line', () => {
    const open = recorder();
    drawTable(open.ctx, frame(true));
    const closed = recorder();
    drawTable(closed.ctx, frame(false));
    expect(closed.seen.holes).toBe(0);
    expect(closed.seen.lines - open.seen.lines).toBe(6);
  });
});
