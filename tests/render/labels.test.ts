/**
 * Overlay labels never cover each other: with a per-frame `placed` list a label that would land
 * on an earlier one moves by a line, and with `deferred` labels wait for flushLabels so they are
 * drawn above the balls and walls. Regression for the worksheet scene, where at a bounce near the
 * wall's centre the vf, normalVec and distance labels were drawn on top of one another.
 */
import { describe, expect, it } from 'vitest';
import { type Draw, flushLabels, label } from '../../src/render/overlays/draw';
import type { View } from '../../src/render/canvas';

function fakeContext() {
  const drawn: { text: string; x: number; y: number }[] = [];
  const ctx = {
    canvas: { clientWidth: 1000, clientHeight: 800 },
    font: '',
    textAlign: 'left',
    textBaseline: 'middle',
    lineJoin: 'round',
    strokeStyle: '',
    fillStyle: '',
    lineWidth: 1,
    save() {},
    restore() {},
    measureText: (t: string) => ({ width: t.length * 10 }),
    strokeText() {},
    fillText(text: string, x: number, y: number) {
      drawn.push({ text, x, y });
    },
  };
  return { ctx: ctx as unknown as CanvasRenderingContext2D, drawn };
}

const view = {
  worldToScreen: (p: { x: number; y: number }) => ({ x: p.x, y: p.y }),
} as unknown as View;

describe('overlay labels', () => {
  it('a label that would cover an earlier one is moved off it', () => {
    const { ctx, drawn } = fakeContext();
    const d: Draw = { ctx, view, font: 20, placed: [] };
    label(d, { x: 100, y: 300 }, 'vf (-5.44, 6.08)');
    label(d, { x: 120, y: 305 }, 'normalVec n = (-0.95, 0.32)');
    label(d, { x: 600, y: 300 }, 'far away');
    expect(drawn).toHaveLength(3);
    const [a, b, c] = drawn;
    expect(Math.abs(a!.y - b!.y)).toBeGreaterThanOrEqual(20 * 1.3 - 1e-9);
    expect(c!.y).toBe(300); // nothing in its way: not moved
  });

  it('without a placed list labels go exactly where asked (other callers unchanged)', () => {
    const { ctx, drawn } = fakeContext();
    const d: Draw = { ctx, view, font: 20 };
    label(d, { x: 100, y: 300 }, 'one');
    label(d, { x: 100, y: 300 }, 'two');
    expect(drawn.map((t) => t.y)).toEqual([300, 300]);
  });

  it('deferred labels are drawn only by flushLabels, once', () => {
    const { ctx, drawn } = fakeContext();
    const d: Draw = { ctx, view, font: 20, placed: [], deferred: [] };
    label(d, { x: 100, y: 300 }, 'vi');
    expect(drawn).toHaveLength(0);
    flushLabels(d);
    flushLabels(d);
    expect(drawn.map((t) => t.text)).toEqual(['vi']);
  });
});
