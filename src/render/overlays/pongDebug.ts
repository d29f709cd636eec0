/**
 * Pong's debug overlay (key D): small pure layers `(draw, data) → void` over the frame — the
 * boundary and paddle normals, the ball's velocity, the swept path of the last steps, and the
 * last contact with its normal — each labelled with live numbers.
 */
import type { Aabb, Vec2 } from '../../physics';
import type { Contact, PongState, StepTrace } from '../../sim/pong';
import { COLORS, type Draw, arrow, capsule, dot, flushLabels, fmt, fmtVec, label } from './draw';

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
          dx: 10,
          dy: n.y < 0 ? 4 : -4,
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
      dx: sign * 6,
      dy: -d.font,
      align: sign > 0 ? 'left' : 'right',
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
    dx: v.x >= 0 ? 10 : -10,
    dy: v.y >= 0 ? -16 : 16,
    align: v.x >= 0 ? 'left' : 'right',
  });
}

/** The most recent contact: the point, its normal and the approach speed. */
export function contactLayer(d: Draw, contact: Contact | null): void {
  if (contact === null) return;
  const tip = add(contact.point, mul(contact.normal, 1.1));
  dot(d, contact.point, 7, COLORS.danger);
  arrow(d, contact.point, tip, { color: COLORS.danger, width: 3, head: 12 });
  const text = `contact ${fmtVec(contact.point)}  n = ${fmtVec(contact.normal)}  in ${fmt(contact.speed, 1)}/s`;
  const towardField = contact.point.x < 0 ? 1 : -1;
  const align = towardField > 0 ? 'left' : 'right';
  if (contact.kind === 'wall') {
    // Beside the arrow's tip, inside the field.
    label(d, tip, text, {
      color: COLORS.danger,
      dx: towardField * 8,
      dy: contact.normal.y > 0 ? -14 : 14,
      align,
    });
  } else {
    // A paddle's: over toward the middle of the field, clear of the paddle's own labels.
    const at = { x: contact.point.x, y: contact.point.y + (contact.point.y > 0 ? -1.3 : 1.3) };
    label(d, at, text, { color: COLORS.danger, dx: towardField * 8, align });
  }
}

export type PongDebugData = Readonly<{
  state: PongState;
  ball: Vec2;
  paddles: readonly [Aabb, Aabb];
  traces: readonly StepTrace[];
}>;

/** All of the debug layers, in drawing order; their labels last, none covering another. */
export function drawPongDebug(d: Draw, data: PongDebugData): void {
  const withLabels: Draw = { ...d, placed: d.placed ?? [], deferred: d.deferred ?? [] };
  sweptPathLayer(withLabels, data.traces, data.state.ball.radius);
  boundaryNormalsLayer(withLabels, data.state);
  paddleNormalsLayer(withLabels, data.paddles);
  contactLayer(withLabels, data.state.lastContact);
  velocityLayer(withLabels, data.ball, data.state.ball.velocity);
  flushLabels(withLabels);
}
