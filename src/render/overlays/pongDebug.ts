/**
 * Pong's debug overlay (key D): small pure layers `(draw, data) → void` over the frame — the
 * boundary and paddle normals, the ball's velocity, the swept path of the last steps, the last
 * contact with its normal and, under engine physics, the contacts Box2D itself holds — each
 * labelled with live numbers. Labels are queued and placed last by layoutLabels
 * (src/render/pong/labelLayout.ts): inside the field on screen, none covering another or the
 * ball (so the velocity label never covers "n = (1, 0)" in the discrete-step demo, nor the contact
 * label leaves the field at 390 px wide).
 */
import type { Aabb, Vec2 } from '../../physics';
import type { Contact, PongState, StepTrace } from '../../sim/pong';
import { type Box, type PlacedLabel, layoutLabels, spotsAround } from '../pong/labelLayout';
import { penetrationLens } from './pongPenetration';
import {
  COLORS,
  type Draw,
  arrow,
  capsule,
  dot,
  fmt,
  fmtVec,
  labelScreen,
  terseLabel,
} from './draw';

/** A label waiting for its place: the text, its world anchor and the side it prefers. */
type Queued = Readonly<{
  id: string;
  at: Vec2;
  text: string;
  color: string;
  /** +1: to the right of the anchor on screen, −1: to the left. */
  toward: 1 | -1;
  up: boolean;
}>;

/** The overlay's labels this frame (layers push, drawPongDebug places and draws). */
type Labels = Queued[];
let queue: Labels = [];
const label = (
  _d: Draw,
  at: Vec2,
  text: string,
  o: Readonly<{ color: string; id: string; toward?: 1 | -1; up?: boolean }>,
): void => {
  queue.push({ id: o.id, at, text, color: o.color, toward: o.toward ?? 1, up: o.up ?? true });
};

const add = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x + b.x, y: a.y + b.y });
const mul = (v: Vec2, s: number): Vec2 => ({ x: v.x * s, y: v.y * s });

/** The walls' inward normals, drawn at two places along each wall. */
export function boundaryNormalsLayer(d: Draw, state: PongState): void {
  const { width, height } = state.config;
  const len = 0.9;
  for (const x of [-width / 4, width / 4]) {
    for (const [y, n] of [
      [height / 2, { x: 0, y: -1 }],
      [-height / 2, { x: 0, y: 1 }],
    ] as const) {
      const at = { x, y };
      dot(d, at, 4, COLORS.normal);
      arrow(d, at, add(at, mul(n, len)), { color: COLORS.normal, width: 3, head: 12 });
      if (x > 0) {
        label(d, add(at, mul(n, len)), `n = ${fmtVec(n, 0)}`, {
          color: COLORS.normal,
          id: n.y < 0 ? 'normal-top' : 'normal-bottom',
          up: n.y > 0,
        });
      }
    }
  }
}

/** Each paddle's outward face normals: the front face (long) and its two ends (short). */
export function paddleNormalsLayer(d: Draw, paddles: readonly [Aabb, Aabb]): void {
  paddles.forEach((box, i) => {
    const sign = i === 0 ? 1 : -1;
    const cy = (box.min.y + box.max.y) / 2;
    const front = { x: sign > 0 ? box.max.x : box.min.x, y: cy };
    const n = { x: sign, y: 0 };
    arrow(d, front, add(front, mul(n, 0.9)), { color: COLORS.normal, width: 3, head: 12 });
    label(d, add(front, mul(n, 0.95)), `n = ${fmtVec(n, 0)}`, {
      color: COLORS.normal,
      id: i === 0 ? 'normal-left-paddle' : 'normal-right-paddle',
      toward: sign > 0 ? 1 : -1,
    });
    const mid = (box.min.x + box.max.x) / 2;
    for (const [y, ny] of [
      [box.max.y, 1],
      [box.min.y, -1],
    ] as const) {
      const at = { x: mid, y };
      arrow(d, at, add(at, { x: 0, y: ny * 0.45 }), { color: COLORS.normal, width: 2, head: 9 });
    }
  });
}

/** The capsules the ball swept in recent steps (older fainter), the last one outlined. */
export function sweptPathLayer(d: Draw, traces: readonly StepTrace[], radius: number): void {
  const n = traces.length;
  traces.forEach((trace, k) => {
    d.ctx.save();
    d.ctx.globalAlpha = k === n - 1 ? 1 : 0.15 + (0.45 * (k + 1)) / n;
    for (let i = 1; i < trace.path.length; i++) {
      capsule(d, trace.path[i - 1]!, trace.path[i]!, radius);
    }
    d.ctx.restore();
  });
  const last = traces[n - 1];
  if (last) {
    for (const c of last.contacts) dot(d, c.center, 4, COLORS.vi);
  }
}

/** The ball's velocity as an arrow (0.12 s of travel, at most 2.5 units) with its numbers. */
export function velocityLayer(d: Draw, at: Vec2, v: Vec2): void {
  const speed = Math.hypot(v.x, v.y);
  if (!(speed > 0)) return;
  const tip = add(at, mul(v, Math.min(0.12, 2.5 / speed)));
  arrow(d, at, tip, { color: COLORS.vi, width: 4, head: 14 });
  label(d, tip, `v = ${fmtVec(v, 1)}  |v| = ${fmt(speed, 1)}`, {
    color: COLORS.vi,
    id: 'velocity',
    toward: v.x >= 0 ? 1 : -1,
    up: v.y >= 0,
  });
}

/** The most recent contact: the point, its normal and the approach speed. */
export function contactLayer(d: Draw, contact: Contact | null): void {
  if (contact === null) return;
  const tip = add(contact.point, mul(contact.normal, 1.1));
  dot(d, contact.point, 7, COLORS.danger);
  arrow(d, contact.point, tip, { color: COLORS.danger, width: 3, head: 12 });
  const text = `contact ${fmtVec(contact.point)}  n = ${fmtVec(contact.normal)}  in ${fmt(contact.speed, 1)}/s`;
  // Beside the arrow's tip, toward the middle of the field (layoutLabels keeps it inside).
  label(d, tip, text, {
    color: COLORS.danger,
    id: 'contact',
    toward: contact.point.x < 0 ? 1 : -1,
    up: contact.normal.y <= 0,
  });
}

/** Box2D's own contacts after the last step (engine physics): its points and normals. */
export function engineContactsLayer(d: Draw, trace: StepTrace | null): void {
  const list = trace?.engineContacts ?? [];
  list.forEach((c, i) => {
    const p = d.view.worldToScreen(c.point);
    d.ctx.save();
    d.ctx.strokeStyle = COLORS.negVi;
    d.ctx.lineWidth = 3;
    d.ctx.strokeRect(p.x - 7, p.y - 7, 14, 14);
    d.ctx.restore();
    arrow(d, c.point, add(c.point, mul(c.normal, 0.8)), {
      color: COLORS.negVi,
      width: 3,
      head: 11,
    });
    if (i === 0) {
      label(d, add(c.point, mul(c.normal, 0.8)), `Box2D contact n = ${fmtVec(c.normal)}`, {
        color: COLORS.negVi,
        id: 'engine-contact',
        toward: c.point.x < 0 ? 1 : -1,
        up: c.normal.y <= 0,
      });
    }
  });
}

export type PongDebugData = Readonly<{
  state: PongState;
  ball: Vec2;
  paddles: readonly [Aabb, Aabb];
  traces: readonly StepTrace[];
}>;

/** The field's rectangle on screen (either way up), inset by `inset` px. */
export function fieldBox(d: Draw, state: PongState, inset = 2): Box {
  const { width, height } = state.config;
  const a = d.view.worldToScreen({ x: -width / 2, y: -height / 2 });
  const b = d.view.worldToScreen({ x: width / 2, y: height / 2 });
  const x = Math.min(a.x, b.x) + inset;
  const y = Math.min(a.y, b.y) + inset;
  return { x, y, w: Math.abs(b.x - a.x) - 2 * inset, h: Math.abs(b.y - a.y) - 2 * inset };
}

export type DebugLabel = PlacedLabel & Readonly<{ text: string }>;

/** Places the queued labels inside the field, clear of each other and of the ball; draws them. */
function placeLabels(
  d: Draw,
  state: PongState,
  ball: Vec2,
  paddles: readonly [Aabb, Aabb],
): DebugLabel[] {
  const bounds = fieldBox(d, state);
  const b = d.view.worldToScreen(ball);
  const r = d.view.toScreenLength(state.ball.radius) + 3;
  // The ball and the paddles stay uncovered (a label on the paddle hid it in the fast-ball demo).
  const fixed: Box[] = [
    { x: b.x - r, y: b.y - r, w: 2 * r, h: 2 * r },
    ...paddles.map((p) => {
      const a = d.view.worldToScreen(p.min);
      const c = d.view.worldToScreen(p.max);
      const x = Math.min(a.x, c.x) - 2;
      const y = Math.min(a.y, c.y) - 2;
      return { x, y, w: Math.abs(c.x - a.x) + 4, h: Math.abs(c.y - a.y) + 4 };
    }),
  ];
  const h = Math.round(d.font * 1.3);
  const { ctx } = d;
  ctx.save();
  ctx.font = `700 ${d.font}px system-ui, sans-serif`;
  const texts = queue.map((q) => {
    // Too wide for the field (a phone): the name without its numbers (the panel lists them).
    const full = d.terse ? terseLabel(q.text) : q.text;
    return ctx.measureText(full).width <= bounds.w - 4 ? full : terseLabel(full);
  });
  const requests = queue.map((q, i) => {
    const w = Math.ceil(ctx.measureText(texts[i]!).width) + 2;
    const p = d.view.worldToScreen(q.at);
    return { id: q.id, anchor: p, w, h, spots: spotsAround(w, h, q.toward, q.up) };
  });
  ctx.restore();
  const placed = layoutLabels(requests, bounds, fixed);
  return placed.map((p, i) => {
    labelScreen(ctx, { x: p.box.x + 1, y: p.box.y + h / 2 }, texts[i]!, {
      color: queue[i]!.color,
      size: d.font,
      align: 'left',
    });
    return { ...p, text: texts[i]! };
  });
}

/**
 * All of the debug layers, in drawing order; their labels last (in priority order: the normals,
 * the paddles', the contact, Box2D's, the velocity), none covering another. Returns the labels'
 * boxes (CSS px), for the page's automation hook and the tests.
 */
export function drawPongDebug(d: Draw, data: PongDebugData): DebugLabel[] {
  queue = [];
  sweptPathLayer(d, data.traces, data.state.ball.radius);
  boundaryNormalsLayer(d, data.state);
  paddleNormalsLayer(d, data.paddles);
  contactLayer(d, data.state.lastContact);
  engineContactsLayer(d, data.traces[data.traces.length - 1] ?? data.state.trace);
  velocityLayer(d, data.ball, data.state.ball.velocity);
  const out = placeLabels(d, data.state, data.ball, data.paddles);
  queue = [];
  // Over the labels: it is the bug. The state's own ball and paddles, not the drawn pose (which
  // trails a step behind while stepping by hand).
  penetrationLens(d, data.state, data.state.ball.position, data.state.paddles);
  return out;
}
