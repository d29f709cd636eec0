/**
 * Label placement (issue 10, item 7). The pure placer: each label at its anchor unless something
 * is there, then nudged; no two labels overlap and all stay inside the bounds. Then the two
 * drawings that crowded — the worksheet scene (on a phone, with the cue's power meter) and the
 * bounce inset (−vi touched vi; P was cut by an arrow) — drawn into a recording context, with
 * the drawn labels' boxes checked the same way.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type Box,
  boxesOverlap,
  placeLabels,
  segmentHitsBox,
} from '../../src/render/overlays/placeLabels';
import { bounceInsetLayer } from '../../src/render/overlays/layers';
import {
  drawWorksheet,
  worksheetBounceData,
  ALL_WORKSHEET_LAYERS,
} from '../../src/render/pool/worksheetRender';
import { fitView } from '../../src/render/canvas';
import {
  createWorksheet,
  stepWorksheet,
  worksheetOverlay,
  DEFAULT_TABLE,
} from '../../src/sim/worksheet';

const inside = (b: Box, bounds: Box) =>
  b.x >= bounds.x - 1e-9 &&
  b.y >= bounds.y - 1e-9 &&
  b.x + b.w <= bounds.x + bounds.w + 1e-9 &&
  b.y + b.h <= bounds.y + bounds.h + 1e-9;

function noOverlaps(boxes: readonly Box[]): boolean {
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) if (boxesOverlap(boxes[i]!, boxes[j]!)) return false;
  return true;
}

describe('placeLabels', () => {
  const bounds = { x: 0, y: 0, w: 800, h: 600 };

  it('a label with nothing in its way stays at its anchor', () => {
    expect(placeLabels([{ x: 100, y: 100, w: 80, h: 20 }], { bounds })).toEqual([
      { x: 100, y: 100, w: 80, h: 20 },
    ]);
  });

  it('two labels on one anchor end up apart; one off the edge comes inside', () => {
    const out = placeLabels(
      [
        { x: 300, y: 300, w: 120, h: 24 },
        { x: 300, y: 300, w: 120, h: 24 },
        { x: 760, y: -10, w: 120, h: 24 },
      ],
      { bounds },
    );
    expect(noOverlaps(out)).toBe(true);
    for (const b of out) expect(inside(b, bounds)).toBe(true);
    expect(out[0]).toEqual({ x: 300, y: 300, w: 120, h: 24 }); // the first keeps its spot
  });

  it('keeps off obstacles (the ball) and off drawn arrows', () => {
    const ball = { x: 290, y: 290, w: 60, h: 60 };
    const arrow = { a: { x: 200, y: 420 }, b: { x: 600, y: 420 } };
    const out = placeLabels(
      [
        { x: 300, y: 300, w: 100, h: 24 },
        { x: 380, y: 410, w: 100, h: 24 },
      ],
      { bounds, obstacles: [ball], segments: [arrow] },
    );
    expect(boxesOverlap(out[0]!, ball)).toBe(false);
    expect(segmentHitsBox(arrow, out[1]!)).toBe(false);
  });

  it('segmentHitsBox: through, beside, ending inside, and parallel along an edge', () => {
    const b = { x: 10, y: 10, w: 20, h: 10 };
    expect(segmentHitsBox({ a: { x: 0, y: 15 }, b: { x: 40, y: 15 } }, b)).toBe(true);
    expect(segmentHitsBox({ a: { x: 0, y: 25 }, b: { x: 40, y: 25 } }, b)).toBe(false);
    expect(segmentHitsBox({ a: { x: 0, y: 0 }, b: { x: 15, y: 12 } }, b)).toBe(true);
    expect(segmentHitsBox({ a: { x: 0, y: 0 }, b: { x: 9, y: 9 } }, b)).toBe(false);
    expect(segmentHitsBox({ a: { x: 40, y: 0 }, b: { x: 35, y: 40 } }, b)).toBe(false);
  });

  it('any few labels with room to spare: none overlap, all inside (property)', () => {
    const label = fc.record({
      x: fc.double({ min: -100, max: 900, noNaN: true }),
      y: fc.double({ min: -100, max: 700, noNaN: true }),
      w: fc.double({ min: 20, max: 200, noNaN: true }),
      h: fc.double({ min: 14, max: 30, noNaN: true }),
    });
    const ob = fc.record({
      x: fc.double({ min: 0, max: 760, noNaN: true }),
      y: fc.double({ min: 0, max: 560, noNaN: true }),
      w: fc.constant(40),
      h: fc.constant(40),
    });
    fc.assert(
      fc.property(
        fc.array(label, { minLength: 1, maxLength: 10 }),
        fc.array(ob, { maxLength: 3 }),
        (ls, obs) => {
          const out = placeLabels(ls, { bounds, obstacles: obs });
          expect(out).toHaveLength(ls.length);
          expect(noOverlaps(out)).toBe(true);
          for (const b of out) {
            expect(inside(b, bounds)).toBe(true);
            for (const o of obs) expect(boxesOverlap(b, o)).toBe(false);
          }
        },
      ),
      { numRuns: 100, endOnFailure: true },
    );
  });
});

/** A 2D context that draws nothing and records each text with the box it covers. */
function recorder(width: number, height: number) {
  const texts: { text: string; box: Box }[] = [];
  const state = { font: '18px x', textAlign: 'left' as CanvasTextAlign };
  const size = () => Number(/(\d+(?:\.\d+)?)px/.exec(state.font)?.[1] ?? 18);
  const measure = (t: string) => t.length * size() * 0.55;
  const target: Record<string, unknown> = {
    canvas: { clientWidth: width, clientHeight: height, width, height },
    measureText: (t: string) => ({ width: measure(t) }),
    fillText(text: string, x: number, y: number) {
      const w = measure(text);
      const h = size() * 1.3;
      const a = state.textAlign;
      const left = a === 'center' ? x - w / 2 : a === 'right' ? x - w : x;
      texts.push({ text, box: { x: left, y: y - h / 2, w, h } });
    },
  };
  const ctx = new Proxy(target, {
    get(t, k: string) {
      if (k === 'font') return state.font;
      if (k === 'textAlign') return state.textAlign;
      if (k in t) return t[k];
      return () => undefined; // save, restore, arc, stroke, fill, roundRect, …
    },
    set(t, k: string, v) {
      if (k === 'font') state.font = v as string;
      else if (k === 'textAlign') state.textAlign = v as CanvasTextAlign;
      else t[k] = v;
      return true;
    },
  });
  return { ctx: ctx as unknown as CanvasRenderingContext2D, texts };
}

/** The guide's bounce: the ball from (−2, 1.5) at (6, −1) against the worksheet's wall. */
function bounced() {
  let s = createWorksheet({
    ball: { x: -2, y: 1.5 },
    velocity: { x: 6, y: -1 },
    table: DEFAULT_TABLE,
  });
  for (let i = 0; i < 500 && !s.lastBounce; i++) s = stepWorksheet(s, s.dt).state;
  return s;
}

describe('the crowded drawings', () => {
  const state = bounced();
  const overlay = worksheetOverlay(state);
  const bounce = worksheetBounceData({
    overlay,
    lastBounceCenter: state.lastBounce!.center,
    layers: ALL_WORKSHEET_LAYERS,
    table: state.table,
  })!;

  it.each([
    [360, 230, 15],
    [390, 270, 15],
    [520, 360, 18],
  ])('the bounce inset at %i×%i: labels apart and inside', (w, h, font) => {
    const { ctx, texts } = recorder(w, h);
    bounceInsetLayer(ctx, { x: 1, y: 1, width: w - 2, height: h - 2 }, bounce, font);
    const labels = texts.filter((t) => /^(vi|−vi|P|2P|vf|n)\b/.test(t.text)).map((t) => t.box);
    expect(labels.length).toBe(6);
    expect(noOverlaps(labels)).toBe(true);
    for (const b of labels) expect(inside(b, { x: 0, y: 0, w, h })).toBe(true);
  });

  it.each([
    [390, 220, 15],
    [1024, 576, 18],
    [1280, 720, 22],
  ])(
    'the worksheet scene at %i×%i: labels apart, inside, off the ball and the power meter',
    (w, h, font) => {
      const { ctx, texts } = recorder(w, h);
      const view = fitView(state.table, { width: w, height: h }, { yUp: true, margin: 24 });
      const ball = state.ball;
      drawWorksheet(ctx, {
        view,
        size: { width: w, height: h },
        table: state.table,
        ball,
        wall: state.wall,
        walls: [],
        colliding: false,
        overlay,
        lastBounceCenter: state.lastBounce!.center,
        trails: [],
        contacts: [],
        capsule: null,
        cue: {
          ball: ball.position,
          pointer: { x: ball.position.x - 2, y: ball.position.y - 1 },
          direction: { x: 1, y: 0 },
          power: 0.5,
          speed: 10,
          aimLength: 3,
        },
        hoverHandle: null,
        dragging: null,
        layers: { ...ALL_WORKSHEET_LAYERS, perp: true },
        font,
        mark: null,
      });
      const labels = texts.filter(
        (t) => !/^power|^edge/.test(t.text) && !/collision detected/.test(t.text),
      );
      expect(labels.length).toBeGreaterThanOrEqual(8);
      const boxes = labels.map((t) => t.box);
      expect(noOverlaps(boxes)).toBe(true);
      const c = view.worldToScreen(ball.position);
      const r = view.toScreenLength(ball.radius);
      const ballBox = { x: c.x - r, y: c.y - r, w: 2 * r, h: 2 * r };
      const meter = texts.find((t) => t.text.startsWith('power'))!.box;
      for (const b of boxes) {
        expect(inside(b, { x: 0, y: 0, w, h })).toBe(true);
        expect(boxesOverlap(b, ballBox)).toBe(false);
        expect(boxesOverlap(b, meter)).toBe(false);
      }
    },
  );
});

describe('the cloth-edge hint', () => {
  // "edge: past here the ball goes back" names the table's bottom-right corner. A lab case opens
  // with the view framed on the ball, the corner far off the canvas; labelScreen then pulled the
  // hint in to the canvas's corner, where it named nothing and lay across the wall's labels.
  const table = { min: { x: -102, y: -102 }, max: { x: 102, y: 102 } };
  const s = createWorksheet({
    ball: { x: -0.4172, y: 16.4458 },
    velocity: { x: 2975, y: 386.7 },
    radius: 1,
    wall: { a: { x: 0, y: -60 }, b: { x: 0, y: 60 } },
    table,
  });
  const hintIn = (viewed: { min: { x: number; y: number }; max: { x: number; y: number } }) => {
    const { ctx, texts } = recorder(844, 475);
    drawWorksheet(ctx, {
      view: fitView(viewed, { width: 844, height: 475 }, { yUp: true, margin: 0 }),
      size: { width: 844, height: 475 },
      table,
      ball: s.ball,
      wall: s.wall,
      walls: [],
      colliding: false,
      overlay: worksheetOverlay(s),
      lastBounceCenter: null,
      trails: [],
      contacts: [],
      capsule: null,
      cue: null,
      hoverHandle: null,
      dragging: null,
      layers: ALL_WORKSHEET_LAYERS,
      font: 15,
      mark: null,
    });
    return texts.some((t) => t.text.startsWith('edge'));
  };

  it('is drawn when the corner is on the canvas, and not when the view is framed away from it', () => {
    expect(hintIn({ min: { x: -110, y: -110 }, max: { x: 110, y: 110 } })).toBe(true);
    expect(hintIn({ min: { x: -16.63, y: 10.75 }, max: { x: 15.01, y: 28.56 } })).toBe(false);
  });
});
