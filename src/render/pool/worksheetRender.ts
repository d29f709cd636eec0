/**
 * Draws the worksheet scene: the green table, the wall with its bottom (a) and top (b) handles,
 * the white ball (drawn differently while it overlaps the wall), the cue, and the overlays the
 * user switched on. All numbers come from the sim's snapshot.
 */
import type { Vec2 } from '../../physics';
import type { WorksheetOverlay } from '../../sim/worksheet';
import type { View } from '../canvas';
import {
  COLORS,
  type Draw,
  type LabelBox,
  arrow,
  circle,
  fmt,
  flushLabels,
  label,
  labelBox,
  labelScreen,
  line,
} from '../overlays/draw';
import { boxesOverlap } from '../overlays/placeLabels';
import {
  type BounceData,
  type Capsule,
  type InsetBox,
  type MarkDrawing,
  bounceInsetLayer,
  markLayer,
  type ContactMark,
  bounceLayer,
  capsuleLayer,
  contactsLayer,
  distanceLayer,
  normalLayer,
  perpLayer,
  trailsLayer,
  wallCentreLayer,
  wallVecLayer,
} from '../overlays/layers';

export type WorksheetLayers = {
  wallVec: boolean;
  /** perp = Perpendicular(wallVec), before normalising (Q5 step 1); off unless asked for. */
  perp: boolean;
  wallCentre: boolean;
  normal: boolean;
  distance: boolean;
  vi: boolean;
  negVi: boolean;
  projection: boolean;
  twoP: boolean;
  vf: boolean;
  trails: boolean;
  contacts: boolean;
  capsule: boolean;
};

/** The default overlays: all of them but `perp` (it doubles the normal; the guide's Q5 shows it). */
export const ALL_WORKSHEET_LAYERS: WorksheetLayers = {
  wallVec: true,
  perp: false,
  wallCentre: true,
  normal: true,
  distance: true,
  vi: true,
  negVi: true,
  projection: true,
  twoP: true,
  vf: true,
  trails: true,
  contacts: true,
  capsule: true,
};

export type CueDrawing = Readonly<{
  ball: Vec2;
  pointer: Vec2;
  direction: Vec2;
  power: number; // 0..1
  speed: number;
  aimLength: number; // world length of the aim line
}>;

export type WorksheetFrame = Readonly<{
  view: View;
  size: Readonly<{ width: number; height: number }>;
  table: Readonly<{ min: Vec2; max: Vec2 }>;
  ball: Readonly<{ position: Vec2; radius: number; velocity: Vec2 }>;
  wall: Readonly<{ a: Vec2; b: Vec2 }>;
  walls: readonly Readonly<{ a: Vec2; b: Vec2 }>[];
  colliding: boolean;
  overlay: WorksheetOverlay;
  lastBounceCenter: Vec2 | null;
  trails: readonly (readonly Vec2[])[];
  contacts: readonly ContactMark[];
  capsule: Capsule | null;
  cue: CueDrawing | null;
  hoverHandle: 'a' | 'b' | null;
  dragging: 'ball' | 'a' | 'b' | null;
  layers: WorksheetLayers;
  font: number;
  /** A lab link's failure marker, or null. */
  mark: MarkDrawing | null;
}>;

/** The cue stick, aim line and power meter, shared with the table. */
export function drawCue(d: Draw, cue: CueDrawing): void {
  const { ball, pointer, direction, power } = cue;
  const aimEnd = {
    x: ball.x + direction.x * cue.aimLength,
    y: ball.y + direction.y * cue.aimLength,
  };
  line(d, ball, aimEnd, { color: 'rgba(255,255,255,0.85)', width: 2, dash: [10, 8] });
  // The stick: from the pointer back along the line, pointing at the ball.
  line(d, pointer, ball, { color: 'rgba(255, 209, 102, 0.55)', width: 4, dash: [3, 6] });
  const raw = d.view.worldToScreen(pointer);
  const { ctx } = d;
  const w = 120;
  const h = 14;
  // Keep the meter on the canvas even when the pointer is near an edge.
  const cw = ctx.canvas.clientWidth || Infinity;
  const chh = ctx.canvas.clientHeight || Infinity;
  const p = {
    x: Math.min(Math.max(raw.x, -12), cw - w - 30),
    y: Math.min(Math.max(raw.y, 0), chh - h - 30 - d.font * 1.6),
  };
  ctx.save();
  ctx.fillStyle = COLORS.halo;
  ctx.fillRect(p.x + 18, p.y + 14, w + 4, h + 4);
  const color = power < 0.5 ? COLORS.ok : power < 0.85 ? COLORS.vi : COLORS.danger;
  ctx.fillStyle = color;
  ctx.fillRect(p.x + 20, p.y + 16, w * power, h);
  ctx.strokeStyle = COLORS.text;
  ctx.lineWidth = 1.5;
  ctx.strokeRect(p.x + 20, p.y + 16, w, h);
  ctx.restore();
  // Labels keep off the meter and its line (on a phone they covered it).
  d.placed?.push({ x: p.x + 18, y: p.y + 14, w: Math.max(w + 4, 200), h: h + 4 + d.font * 1.6 });
  labelScreen(
    ctx,
    { x: p.x + 20, y: p.y + 16 + h + d.font * 0.8 },
    `power ${Math.round(power * 100)}% · ${fmt(cue.speed, 1)} /s`,
    {
      size: d.font,
      color,
    },
  );
}

/** The last bounce's construction, for the scene and the inset; null before any bounce. */
export function worksheetBounceData(
  f: Pick<WorksheetFrame, 'overlay' | 'lastBounceCenter' | 'layers' | 'table'>,
): BounceData | null {
  const o = f.overlay;
  const L = f.layers;
  if (!o.vi || !o.negVi || !o.projection || !o.twoP || !o.vf || !o.contact) return null;
  if (!o.bounceNormal || !f.lastBounceCenter) return null;
  const speed = Math.hypot(o.vi.x, o.vi.y);
  const span = Math.min(f.table.max.x - f.table.min.x, f.table.max.y - f.table.min.y);
  return {
    center: f.lastBounceCenter,
    point: o.contact,
    normal: o.bounceNormal,
    vi: o.vi,
    negVi: o.negVi,
    projection: o.projection,
    twoP: o.twoP,
    vf: o.vf,
    scale: speed > 0 ? (span * 0.25) / speed : 0,
    show: { vi: L.vi, negVi: L.negVi, projection: L.projection, twoP: L.twoP, vf: L.vf },
  };
}

/**
 * The construction panel (its own canvas beside the scene, so it never covers the ball): the
 * lecture slide's tip-to-tail drawing of the last bounce, or a hint before the first one.
 */
export function drawBounceInset(
  ctx: CanvasRenderingContext2D,
  size: Readonly<{ width: number; height: number }>,
  bounce: BounceData | null,
  font: number,
): void {
  const box: InsetBox = { x: 1, y: 1, width: size.width - 2, height: size.height - 2 };
  if (bounce) {
    bounceInsetLayer(ctx, box, bounce, font);
    return;
  }
  labelScreen(ctx, { x: size.width / 2, y: size.height / 2 - font }, 'No bounce yet.', {
    size: font,
    align: 'center',
    color: COLORS.muted,
  });
  labelScreen(
    ctx,
    { x: size.width / 2, y: size.height / 2 + font * 0.6 },
    'Shoot the ball at the wall:',
    {
      size: font,
      align: 'center',
      color: COLORS.muted,
    },
  );
  labelScreen(
    ctx,
    { x: size.width / 2, y: size.height / 2 + font * 2 },
    'vf = vi + 2·proj(−vi, n) appears here',
    {
      size: font,
      align: 'center',
      color: COLORS.muted,
    },
  );
}

/** Draws one frame of the worksheet scene. */
export function drawWorksheet(ctx: CanvasRenderingContext2D, f: WorksheetFrame): void {
  // Labels keep off the ball and the handles as well as off one another ("distance" is never on
  // the ball, nor "vf" under it).
  const d: Draw = {
    ctx,
    view: f.view,
    font: f.font,
    placed: worksheetObstacles(f),
    deferred: [],
    labels: [],
    segments: [],
    terse: f.size.width < TERSE_BELOW_PX,
    bounds: labelBounds(f),
  };
  drawWorksheetLayers(ctx, f, d);
  const labels = flushLabels(d); // labels last, above everything, none covering another
  edgeHint(ctx, f, [...labels, ...(d.placed ?? [])]);
}

/**
 * Where the scene's labels may go: the table's cloth as drawn, within the canvas. Labels placed
 * in the whole canvas sat in the dark margin beside the table ("wallVec = b − a" at 390 px) or
 * ran into the canvas's edge at 1024 px. A view framed tight on a lab case (the table larger
 * than the canvas) gives the canvas.
 */
function labelBounds(f: WorksheetFrame): LabelBox {
  const a = f.view.worldToScreen({ x: f.table.min.x, y: f.table.max.y });
  const b = f.view.worldToScreen({ x: f.table.max.x, y: f.table.min.y });
  const pad = 4;
  const x0 = Math.max(0, Math.min(a.x, b.x) + pad);
  const y0 = Math.max(0, Math.min(a.y, b.y) + pad);
  const x1 = Math.min(f.size.width, Math.max(a.x, b.x) - pad);
  const y1 = Math.min(f.size.height, Math.max(a.y, b.y) - pad);
  if (x1 - x0 < 80 || y1 - y0 < 40) return { x: 0, y: 0, w: f.size.width, h: f.size.height };
  return { x: x0, y: y0, w: x1 - x0, h: y1 - y0 };
}

/**
 * The cloth edge's hint, "edge: past here the ball goes back", in the table's bottom-right
 * corner, drawn only where it covers no label: it is a hint, not a measurement, so it gives way.
 * It used to be drawn first as an obstacle, and in a crowded corner (a lab case framed tight on
 * a wall, a student's zero wallVec pulling its label down there) placeLabels fell back to the
 * least overlap and drew a label across it; and with the corner off the canvas it was pulled
 * in to the canvas's corner (regression tests: tests/e2e/student-lab.test.ts and
 * tests/render/placeLabels.test.ts).
 */
function edgeHint(
  ctx: CanvasRenderingContext2D,
  f: WorksheetFrame,
  taken: readonly LabelBox[],
): void {
  if (f.size.width < 560) return;
  const br = f.view.worldToScreen({ x: f.table.max.x, y: f.table.min.y });
  const edge = 'edge: past here the ball goes back';
  const size = Math.max(12, Math.round(f.font * 0.7));
  const at = { x: br.x - 10, y: br.y - 14 };
  const box = labelBox(ctx, at, edge, { size, align: 'right' });
  // Where the corner is off the canvas (a view framed on a lab case) the edge it names is not in
  // sight: no hint (labelScreen would pull it in to the canvas's corner, naming nothing there).
  const onCanvas =
    box.x >= 0 && box.y >= 0 && box.x + box.w <= f.size.width && box.y + box.h <= f.size.height;
  if (!onCanvas || taken.some((b) => boxesOverlap(b, box))) return;
  labelScreen(ctx, at, edge, { size, color: 'rgba(255, 255, 255, 0.7)', align: 'right' });
}

/** Canvases narrower than this show label names without their numbers (see `terseLabel`). */
export const TERSE_BELOW_PX = 700;

/** Screen boxes (CSS px) labels must not cover: the ball and the two wall handles. */
export function worksheetObstacles(f: Pick<WorksheetFrame, 'view' | 'ball' | 'wall'>): LabelBox[] {
  const box = (p: Vec2, r: number): LabelBox => {
    const s = f.view.worldToScreen(p);
    return { x: s.x - r, y: s.y - r, w: 2 * r, h: 2 * r };
  };
  return [
    box(f.ball.position, f.view.toScreenLength(f.ball.radius) + 4),
    box(f.wall.a, 16),
    box(f.wall.b, 16),
  ];
}

function drawWorksheetLayers(ctx: CanvasRenderingContext2D, f: WorksheetFrame, d: Draw): void {
  const L = f.layers;
  // Cloth, and its edge drawn as what it is: not a rail (the ball does not bounce there) but
  // the line past which a ball goes back home. A wooden rail was drawn here once, and the ball
  // rolled over it and vanished home, which looked like a tunnelling bug.
  const tl = f.view.worldToScreen({ x: f.table.min.x, y: f.table.max.y });
  const br = f.view.worldToScreen({ x: f.table.max.x, y: f.table.min.y });
  ctx.save();
  ctx.fillStyle = '#1f6e43';
  ctx.fillRect(tl.x, tl.y, br.x - tl.x, br.y - tl.y);
  ctx.setLineDash([10, 8]);
  ctx.lineWidth = 2;
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.45)';
  ctx.strokeRect(tl.x + 1, tl.y + 1, br.x - tl.x - 2, br.y - tl.y - 2);
  ctx.restore();

  if (L.trails) trailsLayer(d, f.trails);
  if (L.capsule && f.capsule) capsuleLayer(d, [f.capsule]);

  // Extra walls (lab cases) and the wall with handles.
  for (const w of f.walls) line(d, w.a, w.b, { color: COLORS.wall, width: 5 });
  line(d, f.wall.a, f.wall.b, { color: COLORS.wall, width: 7 });
  for (const end of ['a', 'b'] as const) {
    const p = f.wall[end];
    const active = f.hoverHandle === end || f.dragging === end;
    circle(d, p, d.view.toWorldLength(active ? 15 : 12), {
      fill: active ? COLORS.vi : '#0f1724',
      stroke: COLORS.vi,
      width: 3,
    });
    label(d, p, end === 'a' ? 'a  bottom' : 'b  top', {
      color: COLORS.vi,
      dx: 22,
      dy: end === 'a' ? 14 : -14,
    });
  }

  const o = f.overlay;
  if (L.wallVec)
    wallVecLayer(d, { a: f.wall.a, b: f.wall.b, wallVec: o.wallVec, normal: o.normal });
  if (L.perp) perpLayer(d, { centre: o.wallCentre, wallVec: o.wallVec });
  if (L.wallCentre) wallCentreLayer(d, { centre: o.wallCentre, normal: o.normal });
  if (L.normal && o.normal) normalLayer(d, { centre: o.wallCentre, normal: o.normal });
  if (L.distance) {
    distanceLayer(d, {
      center: f.ball.position,
      closest: o.closest,
      distance: o.distance,
      radius: o.radius,
      colliding: f.colliding,
    });
  }
  const bounce = worksheetBounceData(f);
  if (bounce) bounceLayer(d, bounce);
  if (L.contacts) contactsLayer(d, f.contacts);

  // The ball: white; red ring and a red tint while it overlaps a wall.
  const r = f.ball.radius;
  circle(d, f.ball.position, r, {
    fill: f.colliding ? '#ffd6de' : '#f7f7f2',
    stroke: f.colliding ? COLORS.danger : '#c9ced6',
    width: f.colliding ? 6 : 2,
    ...(f.colliding ? { dash: [8, 5] } : {}),
  });
  const v = f.ball.velocity;
  if (v.x !== 0 || v.y !== 0) {
    const sp = Math.hypot(v.x, v.y);
    const len = d.view.toWorldLength(50) + r;
    arrow(
      d,
      f.ball.position,
      { x: f.ball.position.x + (v.x / sp) * len, y: f.ball.position.y + (v.y / sp) * len },
      {
        color: COLORS.vi,
        width: 3,
        head: 12,
      },
    );
  }
  if (f.mark) markLayer(d, f.mark);
  if (f.cue) drawCue(d, f.cue);
  if (f.colliding) {
    const size = Math.round(f.font * 1.6);
    labelScreen(ctx, { x: f.size.width / 2, y: 34 }, 'collision detected', {
      size,
      color: COLORS.danger,
      align: 'center',
    });
    d.placed?.push(
      labelBox(ctx, { x: f.size.width / 2, y: 34 }, 'collision detected', {
        size,
        align: 'center',
      }),
    );
  }
}
