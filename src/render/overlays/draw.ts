/**
 * Drawing primitives for overlays, in CSS pixels through a world↔screen view: arrows, labels with
 * a dark halo (readable on the cloth and on a projector), dashed lines, capsules. Layers call
 * these; they never compute physics.
 */
import type { Vec2 } from '../../physics';
import type { View } from '../canvas';
import { type Box, type Segment, placeLabels } from './placeLabels';

/** A label's box on screen, CSS px. */
export type LabelBox = Box;

/** A label waiting for flushLabels: its preferred box and how to draw it. */
export type QueuedLabel = Readonly<{ box: LabelBox; text: string; options: LabelOptions }>;

/**
 * What every layer draws with: a 2D context in CSS pixels and the scene's view. `placed`, when
 * given (a fresh array each frame), collects the boxes of the labels drawn so far, so a label that
 * would cover an earlier one is moved up or down by a line until it is clear.
 */
export type Draw = Readonly<{
  ctx: CanvasRenderingContext2D;
  view: View;
  font: number;
  placed?: LabelBox[];
  /** When given, labels are queued here and drawn by flushLabels at the end, above everything. */
  deferred?: (() => void)[];
  /**
   * When given, labels are queued here and placed all together by flushLabels (placeLabels.ts):
   * off each other, off `placed` (obstacles: the ball, handles, power meter), off `segments`,
   * inside `bounds`. Takes precedence over `deferred` for labels.
   */
  labels?: QueuedLabel[];
  /** Screen segments of the arrows and lines drawn so far, which queued labels keep off. */
  segments?: Segment[];
  /** Where queued labels must stay (CSS px); default the whole canvas. */
  bounds?: LabelBox;
  /**
   * Names only, no numbers ("vi", not "vi (5.90, 1.11)"): for a small canvas (a phone, a
   * projector's corner), where the numbers crowd the ball; the side panel lists them.
   */
  terse?: boolean;
}>;

/**
 * A label's name without its numbers: "vi (5.90, 1.11)" → "vi", "normalVec n = (−0.95, 0.32)" →
 * "normalVec n", "wallVec = b − a = (2.00, 6.00)" → "wallVec = b − a", "distance 1.86 > r 0.50"
 * → "distance". A label that starts with a number is kept whole.
 */
export function terseLabel(text: string): string {
  const cut = text.replace(/ (= )?\(?[-−]?\d.*$/u, '');
  return cut.length > 0 ? cut : text;
}

/** The overlay palette (the shared theme plus two for the construction). */
export const COLORS = {
  text: '#e8eef7',
  muted: '#a9b6c9',
  wall: '#f1f5fb',
  wallVec: '#e8eef7',
  normal: '#4cc9f0',
  perp: '#90e0ef',
  vi: '#ffd166',
  negVi: '#f8961e',
  projection: '#c77dff',
  vf: '#06d6a0',
  danger: '#ef476f',
  ok: '#06d6a0',
  halo: 'rgba(8, 14, 24, 0.92)',
  capsule: 'rgba(76, 201, 240, 0.22)',
  capsuleEdge: 'rgba(76, 201, 240, 0.85)',
} as const;

/** Formats a number for a label: fixed decimals, no "-0". */
export function fmt(n: number, digits = 2): string {
  if (!Number.isFinite(n)) return String(n);
  const s = n.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/** "(x, y)" for a label. */
export function fmtVec(v: Vec2, digits = 2): string {
  return `(${fmt(v.x, digits)}, ${fmt(v.y, digits)})`;
}

export type LineStyle = Readonly<{ color: string; width?: number; dash?: readonly number[] }>;

/** A line between two world points. */
export function line(d: Draw, a: Vec2, b: Vec2, style: LineStyle): void {
  const { ctx, view } = d;
  const p = view.worldToScreen(a);
  const q = view.worldToScreen(b);
  d.segments?.push({ a: p, b: q });
  ctx.save();
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width ?? 3;
  ctx.lineCap = 'round';
  ctx.setLineDash(style.dash ? [...style.dash] : []);
  ctx.beginPath();
  ctx.moveTo(p.x, p.y);
  ctx.lineTo(q.x, q.y);
  ctx.stroke();
  ctx.restore();
}

/** An arrow from world point a to world point b, head at b (head size in CSS px). */
export function arrow(d: Draw, a: Vec2, b: Vec2, style: LineStyle & { head?: number }): void {
  const { ctx, view } = d;
  const p = view.worldToScreen(a);
  const q = view.worldToScreen(b);
  const len = Math.hypot(q.x - p.x, q.y - p.y);
  if (!(len > 0.5)) return;
  d.segments?.push({ a: p, b: q });
  const head = Math.min(style.head ?? 16, len * 0.6);
  const ux = (q.x - p.x) / len;
  const uy = (q.y - p.y) / len;
  const bx = q.x - ux * head;
  const by = q.y - uy * head;
  ctx.save();
  // A dark halo under the shaft keeps thin arrows visible on the cloth.
  ctx.lineCap = 'round';
  ctx.setLineDash(style.dash ? [...style.dash] : []);
  ctx.strokeStyle = COLORS.halo;
  ctx.lineWidth = (style.width ?? 4) + 3;
  ctx.beginPath();
  ctx.moveTo(p.x, p.y);
  ctx.lineTo(bx, by);
  ctx.stroke();
  ctx.strokeStyle = style.color;
  ctx.lineWidth = style.width ?? 4;
  ctx.beginPath();
  ctx.moveTo(p.x, p.y);
  ctx.lineTo(bx, by);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = style.color;
  ctx.strokeStyle = COLORS.halo;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(q.x, q.y);
  ctx.lineTo(bx - uy * head * 0.5, by + ux * head * 0.5);
  ctx.lineTo(bx + uy * head * 0.5, by - ux * head * 0.5);
  ctx.closePath();
  ctx.stroke();
  ctx.fill();
  ctx.restore();
}

export type LabelOptions = Readonly<{
  color?: string;
  size?: number; // CSS px; default the Draw's font size
  align?: CanvasTextAlign;
  baseline?: CanvasTextBaseline;
  dx?: number; // CSS px offset
  dy?: number;
  bold?: boolean;
}>;

/** Text at a world point, with a dark halo, moved off any label already placed this frame. */
export function label(d: Draw, at: Vec2, full: string, options: LabelOptions = {}): void {
  const text = d.terse ? terseLabel(full) : full;
  const p = d.view.worldToScreen(at);
  const size = options.size ?? d.font;
  let spot = { x: p.x + (options.dx ?? 0), y: p.y + (options.dy ?? 0) };
  if (d.labels) {
    d.labels.push({
      box: labelBox(d.ctx, spot, text, { ...options, size }),
      text,
      options: { ...options, size },
    });
    return;
  }
  if (d.placed) {
    d.ctx.save();
    d.ctx.font = `${options.bold === false ? 500 : 700} ${size}px system-ui, sans-serif`;
    const w = d.ctx.measureText(text).width;
    d.ctx.restore();
    const h = size * 1.3;
    const align = options.align ?? 'left';
    const left = align === 'center' ? spot.x - w / 2 : align === 'right' ? spot.x - w : spot.x;
    const boxAt = (k: number): LabelBox => ({ x: left, y: spot.y + k * h - h / 2, w, h });
    const clear = (b: LabelBox) =>
      d.placed!.every(
        (o) => b.x + b.w <= o.x || o.x + o.w <= b.x || b.y + b.h <= o.y || o.y + o.h <= b.y,
      );
    const k = [0, 1, -1, 2, -2, 3, -3].find((n) => clear(boxAt(n))) ?? 0;
    d.placed.push(boxAt(k));
    spot = { x: spot.x, y: spot.y + k * h };
  }
  if (d.deferred) d.deferred.push(() => labelScreen(d.ctx, spot, text, { ...options, size }));
  else labelScreen(d.ctx, spot, text, { ...options, size });
}

/** The box a label's text takes at `spot` (its align; baseline middle), CSS px, halo included. */
export function labelBox(
  ctx: CanvasRenderingContext2D,
  spot: Vec2,
  text: string,
  options: LabelOptions & { size: number },
): LabelBox {
  ctx.save();
  ctx.font = `${options.bold === false ? 500 : 700} ${options.size}px system-ui, sans-serif`;
  const w = ctx.measureText(text).width + 4;
  ctx.restore();
  const h = options.size * 1.3;
  const align = options.align ?? 'left';
  const left = align === 'center' ? spot.x - w / 2 : align === 'right' ? spot.x - w : spot.x;
  return { x: left, y: spot.y - h / 2, w, h };
}

/**
 * Draws the queued labels above balls, walls and arrows: `d.labels` placed together by
 * placeLabels (none covering another, an obstacle or a drawn line where there is room, all
 * inside the bounds), then `d.deferred`. Returns the boxes the placed labels took.
 */
export function flushLabels(d: Draw): readonly LabelBox[] {
  let placed: readonly LabelBox[] = [];
  if (d.labels && d.labels.length > 0) {
    const cw = d.ctx.canvas.clientWidth || d.ctx.canvas.width;
    const ch = d.ctx.canvas.clientHeight || d.ctx.canvas.height;
    const boxes = placeLabels(
      d.labels.map((l) => l.box),
      {
        bounds: d.bounds ?? { x: 0, y: 0, w: cw, h: ch },
        obstacles: d.placed ?? [],
        segments: d.segments ?? [],
      },
    );
    d.labels.forEach((l, i) => {
      const b = boxes[i]!;
      labelScreen(d.ctx, { x: b.x + 2, y: b.y + b.h / 2 }, l.text, { ...l.options, align: 'left' });
    });
    d.labels.splice(0);
    placed = boxes;
  }
  for (const draw of d.deferred ?? []) draw();
  d.deferred?.splice(0);
  return placed;
}

/** The smallest a screen label is set to fit the canvas (px): still readable on a phone. */
export const MIN_LABEL_PX = 11;
/** The gap a screen label keeps from the canvas's edges (px). */
const LABEL_EDGE_PX = 4;

/** Text at a screen point (CSS px), with a dark halo. */
export function labelScreen(
  ctx: CanvasRenderingContext2D,
  at: Vec2,
  text: string,
  options: LabelOptions = {},
): void {
  ctx.save();
  const weight = options.bold === false ? 500 : 700;
  let size = options.size ?? 18;
  ctx.font = `${weight} ${size}px system-ui, sans-serif`;
  ctx.textAlign = options.align ?? 'left';
  ctx.textBaseline = options.baseline ?? 'middle';
  ctx.lineJoin = 'round';
  // Keep the whole label on the canvas: a label wider than the canvas (a long message on a
  // phone) is set smaller to fit, down to MIN_LABEL_PX; then it is shifted in from the edges.
  let w = ctx.measureText(text).width;
  const cw = ctx.canvas.clientWidth || Infinity;
  const ch = ctx.canvas.clientHeight || Infinity;
  const room = cw - 2 * LABEL_EDGE_PX;
  if (w > room && size > MIN_LABEL_PX) {
    size = Math.max(MIN_LABEL_PX, Math.floor((size * room) / w));
    ctx.font = `${weight} ${size}px system-ui, sans-serif`;
    w = ctx.measureText(text).width;
  }
  const align = ctx.textAlign;
  const left =
    align === 'center' ? at.x - w / 2 : align === 'right' || align === 'end' ? at.x - w : at.x;
  const shift = Math.max(LABEL_EDGE_PX - left, Math.min(0, cw - LABEL_EDGE_PX - (left + w)));
  const half = size * 0.6;
  const x = at.x + shift;
  const y = Math.min(Math.max(at.y, half + 2), ch - half - 2);
  ctx.strokeStyle = COLORS.halo;
  ctx.lineWidth = Math.max(4, size / 3.5);
  ctx.strokeText(text, x, y);
  ctx.fillStyle = options.color ?? COLORS.text;
  ctx.fillText(text, x, y);
  ctx.restore();
}

/** A filled and/or stroked circle at a world centre with a world radius. */
export function circle(
  d: Draw,
  center: Vec2,
  radius: number,
  style: Readonly<{ fill?: string; stroke?: string; width?: number; dash?: readonly number[] }>,
): void {
  const { ctx, view } = d;
  const p = view.worldToScreen(center);
  const r = Math.max(0.5, view.toScreenLength(radius));
  ctx.save();
  ctx.beginPath();
  ctx.arc(p.x, p.y, r, 0, Math.PI * 2);
  if (style.fill) {
    ctx.fillStyle = style.fill;
    ctx.fill();
  }
  if (style.stroke) {
    ctx.strokeStyle = style.stroke;
    ctx.lineWidth = style.width ?? 2;
    ctx.setLineDash(style.dash ? [...style.dash] : []);
    ctx.stroke();
  }
  ctx.restore();
}

/** A dot of a fixed screen size (CSS px) at a world point. */
export function dot(d: Draw, at: Vec2, sizePx: number, color: string): void {
  const p = d.view.worldToScreen(at);
  const { ctx } = d;
  ctx.save();
  ctx.beginPath();
  ctx.arc(p.x, p.y, sizePx, 0, Math.PI * 2);
  ctx.fillStyle = color;
  ctx.fill();
  ctx.strokeStyle = COLORS.halo;
  ctx.lineWidth = 2;
  ctx.stroke();
  ctx.restore();
}

/** The capsule swept by a circle of world radius r from `from` to `to`. */
export function capsule(d: Draw, from: Vec2, to: Vec2, r: number): void {
  const { ctx, view } = d;
  const p = view.worldToScreen(from);
  const q = view.worldToScreen(to);
  const rs = Math.max(1, view.toScreenLength(r));
  const ang = Math.atan2(q.y - p.y, q.x - p.x);
  ctx.save();
  ctx.beginPath();
  ctx.arc(q.x, q.y, rs, ang - Math.PI / 2, ang + Math.PI / 2);
  ctx.arc(p.x, p.y, rs, ang + Math.PI / 2, ang + (3 * Math.PI) / 2);
  ctx.closePath();
  ctx.fillStyle = COLORS.capsule;
  ctx.fill();
  ctx.strokeStyle = COLORS.capsuleEdge;
  ctx.lineWidth = 2;
  ctx.setLineDash([6, 5]);
  ctx.stroke();
  ctx.restore();
}

/** A polyline through world points (for trails), fading from old to new. */
export function trail(d: Draw, points: readonly Vec2[], color: string, widthPx: number): void {
  if (points.length < 2) return;
  const { ctx, view } = d;
  ctx.save();
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.strokeStyle = color;
  ctx.lineWidth = widthPx;
  const n = points.length;
  // Draw in a few chunks of rising opacity: cheap and reads as a fade.
  const chunks = 6;
  for (let c = 0; c < chunks; c++) {
    const i0 = Math.floor((c * (n - 1)) / chunks);
    const i1 = Math.floor(((c + 1) * (n - 1)) / chunks);
    if (i1 <= i0) continue;
    ctx.globalAlpha = 0.15 + (0.75 * (c + 1)) / chunks;
    ctx.beginPath();
    const s = view.worldToScreen(points[i0] as Vec2);
    ctx.moveTo(s.x, s.y);
    for (let i = i0 + 1; i <= i1; i++) {
      const q = view.worldToScreen(points[i] as Vec2);
      ctx.lineTo(q.x, q.y);
    }
    ctx.stroke();
  }
  ctx.restore();
}
