/**
 * Where the Pong debug overlay's labels go: each label is a box on screen
 * (CSS px) near its anchor; in priority order, each takes the first of its candidate spots that,
 * once moved inside `bounds` (the field on screen), covers no label placed before it. A spot is
 * tried as given, then a line up or down (±1…±3 lines); then every line the bounds hold, nearest
 * first. If none is clear, the clamped spot with the least overlap is used (never outside the
 * bounds). Pure: no canvas, so it is unit-tested.
 */
import type { Vec2 } from '../../physics';

export type Box = Readonly<{ x: number; y: number; w: number; h: number }>;

export type LabelRequest = Readonly<{
  id: string;
  /** The screen point the label belongs to. */
  anchor: Vec2;
  w: number;
  h: number;
  /** Offsets of the box's top-left corner from the anchor, best first. */
  spots: readonly Vec2[];
}>;

export type PlacedLabel = Readonly<{ id: string; box: Box }>;

/** The box moved (not resized) to lie inside `bounds`; a box wider or taller is pinned left/top. */
export function clampBox(b: Box, bounds: Box): Box {
  const x = Math.max(bounds.x, Math.min(b.x, bounds.x + bounds.w - b.w));
  const y = Math.max(bounds.y, Math.min(b.y, bounds.y + bounds.h - b.h));
  return { ...b, x, y };
}

/** The area two boxes share (0 when they only touch). */
export function overlapArea(a: Box, b: Box): number {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

/** Whether `inner` lies inside `outer` (to a hundredth of a pixel). */
export function insideBox(inner: Box, outer: Box): boolean {
  const e = 0.01;
  return (
    inner.x >= outer.x - e &&
    inner.y >= outer.y - e &&
    inner.x + inner.w <= outer.x + outer.w + e &&
    inner.y + inner.h <= outer.y + outer.h + e
  );
}

/** Places the labels in order (earlier ones win); `fixed` boxes (e.g. the ball) are avoided too. */
export function layoutLabels(
  requests: readonly LabelRequest[],
  bounds: Box,
  fixed: readonly Box[] = [],
): PlacedLabel[] {
  const placed: PlacedLabel[] = [];
  const taken = (): Box[] => [...fixed, ...placed.map((p) => p.box)];
  for (const r of requests) {
    const others = taken();
    let best: Box | null = null;
    let bestOverlap = Infinity;
    const cost = (b: Box): number => others.reduce((n, o) => n + overlapArea(b, o), 0);
    // Nearest lines first: 0, +1, −1, +2, … as far as the bounds reach (after ±3 on every spot).
    const reach = Math.ceil(bounds.h / Math.max(1, r.h));
    const near = [0, 1, -1, 2, -2, 3, -3];
    const far = Array.from({ length: Math.max(0, 2 * (reach - 3)) }, (_, i) =>
      i % 2 === 0 ? 4 + i / 2 : -(4 + (i - 1) / 2),
    );
    const rounds = [near, far];
    search: for (const ks of rounds)
      for (const spot of r.spots) {
        for (const k of ks) {
          const b = clampBox(
            { x: r.anchor.x + spot.x, y: r.anchor.y + spot.y + k * r.h, w: r.w, h: r.h },
            bounds,
          );
          const c = cost(b);
          if (c < bestOverlap) {
            best = b;
            bestOverlap = c;
          }
          if (c === 0) break search;
        }
      }
    placed.push({ id: r.id, box: best ?? clampBox({ ...r.anchor, w: r.w, h: r.h }, bounds) });
  }
  return placed;
}

/**
 * The usual spots for a label of size w × h beside an anchor, preferring the side `toward`
 * (+1 right, −1 left) and then above (`up` true) or below: beside it, the other side, above,
 * below.
 */
export function spotsAround(w: number, h: number, toward: 1 | -1, up: boolean, gap = 8): Vec2[] {
  const right = { x: gap, y: -h / 2 };
  const left = { x: -gap - w, y: -h / 2 };
  const side = toward > 0 ? [right, left] : [left, right];
  const above = { x: -w / 2, y: -gap - h };
  const below = { x: -w / 2, y: gap };
  const shiftY = (s: Vec2, dy: number): Vec2 => ({ x: s.x, y: s.y + dy });
  const lean = up ? -h / 2 - gap / 2 : h / 2 + gap / 2;
  return [
    shiftY(side[0]!, lean),
    side[0]!,
    shiftY(side[1]!, lean),
    side[1]!,
    ...(up ? [above, below] : [below, above]),
  ];
}
