/**
 * Label placement: each label starts at its anchor and is nudged, nearest spot
 * first, until it covers no other label, no obstacle (the ball, the handles, the power meter)
 * and no drawn arrow or line, and lies inside the bounds. Pure; boxes in CSS px, y down.
 *
 * Greedy in the order given (earlier labels keep their spots), over a fixed ring of candidate
 * offsets sorted by distance (vertical moves count less than sideways ones, so a label stays
 * beside what it names). When no candidate is clear, the one covering least is used, inside the
 * bounds: a crowded frame degrades to the smallest overlap rather than to a label off screen.
 */

export type Box = Readonly<{ x: number; y: number; w: number; h: number }>;
export type Segment = Readonly<{
  a: Readonly<{ x: number; y: number }>;
  b: Readonly<{ x: number; y: number }>;
}>;

export type PlaceOptions = Readonly<{
  bounds: Box;
  /** Boxes no label may cover. */
  obstacles?: readonly Box[];
  /** Lines and arrows no label may cross (screen segments). */
  segments?: readonly Segment[];
  /** Gap kept between a label and anything else, px. */
  gap?: number;
}>;

/** Axis-aligned boxes overlap (touching edges do not). */
export function boxesOverlap(p: Box, q: Box): boolean {
  return p.x < q.x + q.w && q.x < p.x + p.w && p.y < q.y + q.h && q.y < p.y + p.h;
}

function overlapArea(p: Box, q: Box): number {
  const w = Math.min(p.x + p.w, q.x + q.w) - Math.max(p.x, q.x);
  const h = Math.min(p.y + p.h, q.y + q.h) - Math.max(p.y, q.y);
  return w > 0 && h > 0 ? w * h : 0;
}

/**
 * Whether segment s crosses box b: Liang–Barsky clipping of the segment's parameter t ∈ [0, 1]
 * against the box's four slabs; a non-empty interval left means part of it is inside.
 */
export function segmentHitsBox(s: Segment, b: Box): boolean {
  const dx = s.b.x - s.a.x;
  const dy = s.b.y - s.a.y;
  let t0 = 0;
  let t1 = 1;
  const clip = (p: number, q: number): boolean => {
    if (p === 0) return q >= 0; // parallel to the slab: inside it or not at all
    const r = q / p;
    if (p < 0) {
      if (r > t1) return false;
      if (r > t0) t0 = r;
    } else {
      if (r < t0) return false;
      if (r < t1) t1 = r;
    }
    return true;
  };
  return (
    clip(-dx, s.a.x - b.x) &&
    clip(dx, b.x + b.w - s.a.x) &&
    clip(-dy, s.a.y - b.y) &&
    clip(dy, b.y + b.h - s.a.y) &&
    t0 < t1
  );
}

/** Moves a box inside the bounds (when it fits; else pinned to the top-left). */
export function clampBox(b: Box, bounds: Box): Box {
  const x = Math.max(bounds.x, Math.min(b.x, bounds.x + bounds.w - b.w));
  const y = Math.max(bounds.y, Math.min(b.y, bounds.y + bounds.h - b.h));
  return { x, y, w: b.w, h: b.h };
}

const ORDERS = new Map<number, readonly (readonly [number, number])[]>();

/**
 * Candidate offsets (i half-widths sideways, j two-thirds of a line up or down), nearest first.
 * The order depends only on the label's shape, so it is worked out once per width:height ratio
 * (to the nearest half) and kept: a frame places a dozen labels, 60 times a second.
 */
function offsets(w: number, h: number): readonly (readonly [number, number])[] {
  const ratio = Math.max(0.5, Math.min(40, Math.round((w / Math.max(h, 1e-9)) * 2) / 2));
  let order = ORDERS.get(ratio);
  if (!order) {
    const out: (readonly [number, number, number])[] = [];
    // Wide enough that a label pushed against an edge or a corner (where half the offsets clamp
    // onto the same spot) still finds room: up to 3 widths sideways and 7 lines up or down.
    for (let i = -6; i <= 6; i++)
      for (let j = -10; j <= 10; j++)
        out.push([i, j, Math.hypot(((i * ratio) / 2) * 1.6, j / 1.5)]);
    out.sort((p, q) => p[2] - q[2]);
    order = out.map(([i, j]) => [i, j] as const);
    ORDERS.set(ratio, order);
  }
  return order;
}

/**
 * The crowded case: no spot near the anchor is clear, so the whole bounds are searched on a grid
 * (a quarter width by a third of a line) for the clear spot nearest the anchor; null if none.
 */
function scan(
  want: Box,
  bounds: Box,
  blocked: readonly Box[],
  segments: readonly Segment[],
  grow: (b: Box) => Box,
): Box | null {
  const sx = Math.max(2, want.w / 4);
  const sy = Math.max(2, want.h / 3);
  let best: Box | null = null;
  let bestD = Infinity;
  for (let y = bounds.y; y + want.h <= bounds.y + bounds.h + 1e-9; y += sy) {
    for (let x = bounds.x; x + want.w <= bounds.x + bounds.w + 1e-9; x += sx) {
      const d = Math.hypot((x - want.x) * 1.6, y - want.y);
      if (d >= bestD) continue;
      const box = { x, y, w: want.w, h: want.h };
      const g = grow(box);
      if (blocked.some((o) => boxesOverlap(g, o))) continue;
      if (segments.some((s) => segmentHitsBox(s, box))) continue;
      best = box;
      bestD = d;
    }
  }
  return best;
}

/** Places `labels` (each given at its preferred box); returns one box per label, same order. */
export function placeLabels(labels: readonly Box[], options: PlaceOptions): Box[] {
  const gap = options.gap ?? 2;
  const grow = (b: Box): Box => ({
    x: b.x - gap,
    y: b.y - gap,
    w: b.w + 2 * gap,
    h: b.h + 2 * gap,
  });
  const blocked: Box[] = [...(options.obstacles ?? [])];
  const segments = options.segments ?? [];
  const placed: Box[] = [];
  for (const given of labels) {
    // Off-screen anchors come inside first, so every candidate offset is a real spot.
    const want = clampBox(given, options.bounds);
    let best: Box | null = null;
    let bestCost = Infinity;
    for (const [i, j] of offsets(want.w, want.h)) {
      const box = clampBox(
        { x: want.x + (i * want.w) / 2, y: want.y + (j * want.h) / 1.5, w: want.w, h: want.h },
        options.bounds,
      );
      const g = grow(box);
      let cost = 0;
      for (const o of blocked) cost += overlapArea(g, o);
      for (const s of segments) if (segmentHitsBox(s, box)) cost += box.w * box.h * 0.25;
      if (cost === 0) {
        best = box;
        bestCost = 0;
        break;
      }
      if (cost < bestCost) {
        bestCost = cost;
        best = box;
      }
    }
    if (bestCost > 0) best = scan(want, options.bounds, blocked, segments, grow) ?? best;
    const chosen = best ?? clampBox(want, options.bounds);
    placed.push(chosen);
    blocked.push(chosen);
  }
  return placed;
}
