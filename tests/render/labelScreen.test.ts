/**
 * A screen label stays whole on the canvas: the table's "Ball in hand: drag the cue ball to a
 * free spot" ran off both sides of a 390 px phone's canvas (shifting cannot fit a label wider
 * than the canvas), so a label too wide is set smaller to fit, and never below MIN_LABEL_PX.
 * A recording context measures text at 0.55 em per character.
 */
import { describe, expect, it } from 'vitest';
import { MIN_LABEL_PX, labelScreen } from '../../src/render/overlays/draw';

function recorder(canvasWidth: number) {
  const drawn: { text: string; x: number; size: number }[] = [];
  const ctx = {
    canvas: { clientWidth: canvasWidth, clientHeight: 300 },
    font: '',
    textAlign: 'left',
    textBaseline: 'middle',
    lineJoin: 'miter',
    strokeStyle: '',
    fillStyle: '',
    lineWidth: 1,
    save() {},
    restore() {},
    measureText(t: string) {
      return { width: t.length * 0.55 * Number(/(\d+)px/.exec(this.font)![1]) };
    },
    strokeText() {},
    fillText(text: string, x: number) {
      drawn.push({ text, x, size: Number(/(\d+)px/.exec(this.font)![1]) });
    },
  };
  return { ctx: ctx as unknown as CanvasRenderingContext2D, drawn, measure: ctx };
}

const MESSAGE = 'Ball in hand: drag the cue ball to a free spot';

describe('labelScreen', () => {
  it('sets a label wider than the canvas smaller, so it fits between the edges', () => {
    const r = recorder(374);
    labelScreen(r.ctx, { x: 187, y: 30 }, MESSAGE, { size: 24, align: 'center' });
    const [d] = r.drawn;
    expect(d!.size).toBeLessThan(24);
    expect(d!.size).toBeGreaterThanOrEqual(MIN_LABEL_PX);
    const w = MESSAGE.length * 0.55 * d!.size;
    expect(d!.x - w / 2).toBeGreaterThanOrEqual(4);
    expect(d!.x + w / 2).toBeLessThanOrEqual(374 - 4);
  });

  it('keeps the size asked for when the label fits, and shifts it in from an edge', () => {
    const r = recorder(1000);
    labelScreen(r.ctx, { x: 990, y: 30 }, 'vf', { size: 18 });
    expect(r.drawn[0]!.size).toBe(18);
    expect(r.drawn[0]!.x + 2 * 0.55 * 18).toBeLessThanOrEqual(1000 - 4);
  });

  it('goes no smaller than MIN_LABEL_PX on a canvas too narrow for any size', () => {
    const r = recorder(60);
    labelScreen(r.ctx, { x: 30, y: 30 }, MESSAGE, { size: 24, align: 'center' });
    expect(r.drawn[0]!.size).toBe(MIN_LABEL_PX);
  });
});
