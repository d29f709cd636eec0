/**
 * The debug overlay's label layout (issue 10, item 7): labels end inside the field box, clear of
 * each other and of fixed boxes (the ball), earlier labels keep their first choice, and a label
 * pushed off the field's edge is moved back in rather than cut.
 */
import { describe, expect, it } from 'vitest';
import {
  type Box,
  type LabelRequest,
  clampBox,
  insideBox,
  layoutLabels,
  overlapArea,
  spotsAround,
} from '../../../src/render/pong/labelLayout';

const field: Box = { x: 10, y: 20, w: 370, h: 600 };
const req = (
  id: string,
  x: number,
  y: number,
  w = 120,
  h = 20,
  toward: 1 | -1 = 1,
): LabelRequest => ({
  id,
  anchor: { x, y },
  w,
  h,
  spots: spotsAround(w, h, toward, true),
});

describe('label layout', () => {
  it('overlapArea and clampBox by hand', () => {
    expect(overlapArea({ x: 0, y: 0, w: 10, h: 10 }, { x: 5, y: 5, w: 10, h: 10 })).toBe(25);
    expect(overlapArea({ x: 0, y: 0, w: 10, h: 10 }, { x: 10, y: 0, w: 5, h: 5 })).toBe(0);
    expect(clampBox({ x: 360, y: 0, w: 100, h: 20 }, field)).toEqual({
      x: 280,
      y: 20,
      w: 100,
      h: 20,
    });
    expect(clampBox({ x: -50, y: 700, w: 100, h: 20 }, field)).toEqual({
      x: 10,
      y: 600,
      w: 100,
      h: 20,
    });
  });

  it('the first label takes its first spot: right of the anchor, leaning up', () => {
    const [p] = layoutLabels([req('a', 100, 300)], field);
    // spotsAround(120, 20, +1, up): x + 8, y − h/2 − (h/2 + 4) = y − 24
    expect(p!.box).toEqual({ x: 108, y: 276, w: 120, h: 20 });
  });

  it('a label at the field edge is moved inside, not cut (the contact label at 390 px)', () => {
    const [p] = layoutLabels([req('contact', 370, 25, 330)], field);
    expect(insideBox(p!.box, field)).toBe(true);
  });

  it('two labels at the same anchor do not overlap, and neither covers the ball', () => {
    const ball: Box = { x: 95, y: 280, w: 30, h: 30 };
    const out = layoutLabels(
      [req('n', 100, 300), req('v', 100, 300), req('c', 102, 298, 200)],
      field,
      [ball],
    );
    for (const a of out) {
      expect(insideBox(a.box, field)).toBe(true);
      expect(overlapArea(a.box, ball)).toBe(0);
      for (const b of out) if (a !== b) expect(overlapArea(a.box, b.box)).toBe(0);
    }
  });

  it('twelve labels crowded into one corner of a phone-sized field stay inside and apart', () => {
    const small: Box = { x: 0, y: 0, w: 360, h: 640 };
    const many = Array.from({ length: 12 }, (_, i) => req(`l${i}`, 350, 630, 150, 22, -1));
    const out = layoutLabels(many, small);
    for (const a of out) {
      expect(insideBox(a.box, small)).toBe(true);
      for (const b of out) if (a !== b) expect(overlapArea(a.box, b.box)).toBe(0);
    }
  });
});
