/**
 * Draws the full table: wooden rails, cushions (noses and angled jaws, drawn where the balls
 * bounce), pockets, the 16 balls, the cue and ghost-ball aim, and the debugger's overlays.
 */
import type { Vec2 } from '../../physics';
import type { AimPreview } from '../../sim/pool/aim';
import type { PoolBall } from '../../sim/pool';
import type { TableGeometry } from '../../sim/pool/table';
import type { View } from '../canvas';
import { COLORS, type Draw, arrow, circle, flushLabels, labelScreen, line } from '../overlays/draw';
import {
  type Capsule,
  type ContactMark,
  type MarkDrawing,
  markLayer,
  capsuleLayer,
  contactsLayer,
  trailsLayer,
} from '../overlays/layers';
import { type CueDrawing, drawCue } from './worksheetRender';

/** Standard ball colours: 1–8 solids, 9–15 stripes of the same colours. */
const BALL_COLORS = [
  '#f5f5f0',
  '#f6c700',
  '#1f4fd1',
  '#d62828',
  '#6a2c91',
  '#f77f00',
  '#138a36',
  '#7a1f1f',
  '#111111',
];

export function ballColor(id: number): string {
  if (id === 0) return BALL_COLORS[0] as string;
  return BALL_COLORS[id <= 8 ? id : id - 8] as string;
}

export type TableLayers = { trails: boolean; contacts: boolean; capsule: boolean; aim: boolean };

export type TableFrame = Readonly<{
  view: View;
  size: Readonly<{ width: number; height: number }>;
  table: TableGeometry;
  /** False under rules with the pockets closed (the lab's table): no holes, and each mouth drawn as the cushion it is. */
  pockets: boolean;
  balls: readonly PoolBall[];
  trails: readonly (readonly Vec2[])[];
  contacts: readonly ContactMark[];
  capsules: readonly Capsule[];
  aim: AimPreview | null;
  cue: CueDrawing | null;
  dragId: number | null;
  refused: Readonly<{ at: Vec2; reason: string }> | null;
  message: string | null;
  layers: TableLayers;
  font: number;
  /** A lab link's failure marker, or null. */
  mark: MarkDrawing | null;
}>;

function polygon(d: Draw, pts: readonly Vec2[], fill: string): void {
  const { ctx, view } = d;
  ctx.save();
  ctx.beginPath();
  pts.forEach((p, i) => {
    const s = view.worldToScreen(p);
    if (i === 0) ctx.moveTo(s.x, s.y);
    else ctx.lineTo(s.x, s.y);
  });
  ctx.closePath();
  ctx.fillStyle = fill;
  ctx.fill();
  ctx.restore();
}

/** One ball: solid or striped, with its number. */
function drawBall(d: Draw, b: PoolBall, highlight: boolean): void {
  const { ctx, view } = d;
  const p = view.worldToScreen(b.position);
  const r = view.toScreenLength(b.radius);
  ctx.save();
  ctx.beginPath();
  ctx.arc(p.x, p.y, r, 0, Math.PI * 2);
  ctx.fillStyle = b.id > 8 ? '#f5f5f0' : ballColor(b.id);
  ctx.fill();
  if (b.id > 8) {
    ctx.save();
    ctx.clip();
    ctx.fillStyle = ballColor(b.id);
    ctx.fillRect(p.x - r, p.y - r * 0.55, 2 * r, r * 1.1);
    ctx.restore();
  }
  ctx.lineWidth = highlight ? 3 : 1.2;
  ctx.strokeStyle = highlight ? COLORS.vi : 'rgba(0,0,0,0.6)';
  ctx.stroke();
  if (b.id > 0 && r >= 7) {
    ctx.beginPath();
    ctx.arc(p.x, p.y, r * 0.5, 0, Math.PI * 2);
    ctx.fillStyle = '#f5f5f0';
    ctx.fill();
    ctx.fillStyle = '#111';
    ctx.font = `700 ${Math.max(8, Math.round(r * 0.72))}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(b.id), p.x, p.y + 0.5);
  }
  ctx.restore();
}

/** Draws one frame of the table. */
export function drawTable(ctx: CanvasRenderingContext2D, f: TableFrame): void {
  const d: Draw = { ctx, view: f.view, font: f.font, placed: [], deferred: [] };
  drawTableLayers(ctx, f, d);
  flushLabels(d); // labels last, above everything, none covering another
}

function drawTableLayers(ctx: CanvasRenderingContext2D, f: TableFrame, d: Draw): void {
  const t = f.table;
  const hx = t.dimensions.length / 2;
  const hy = t.dimensions.width / 2;
  const rail = 0.15;
  const cushion = 0.05;
  const rect = (m: number): Vec2[] => [
    { x: -hx - m, y: -hy - m },
    { x: hx + m, y: -hy - m },
    { x: hx + m, y: hy + m },
    { x: -hx - m, y: hy + m },
  ];
  polygon(d, rect(rail), '#6b4423');
  polygon(d, rect(cushion), '#14532f');
  // Cloth: the playing area plus each pocket's channel between its jaws.
  polygon(
    d,
    t.area.map((e) => e.a),
    '#1f6e43',
  );
  const jaws = t.cushions.slice(6);
  for (const p of f.pockets ? t.pockets : []) {
    // The jaw leaving the mouth's a end runs a → outward; the one at its b end runs outward → b.
    const j1 = jaws.find((j) => j.a.x === p.mouth.a.x && j.a.y === p.mouth.a.y);
    const j2 = jaws.find((j) => j.b.x === p.mouth.b.x && j.b.y === p.mouth.b.y);
    if (j1 && j2) polygon(d, [j1.a, j1.b, j2.a, j2.b], '#1f6e43');
  }
  if (f.pockets) {
    for (const p of t.pockets)
      circle(d, p.center, p.holeRadius, { fill: '#050505', stroke: '#2a2a2a', width: 2 });
  }
  // Diamonds on the rails (sights) and the head string.
  for (let i = 1; i < 8; i++) {
    if (i === 4) continue;
    const x = -hx + (i * t.dimensions.length) / 8;
    circle(d, { x, y: hy + rail * 0.55 }, 0.01, { fill: '#f1e3c6' });
    circle(d, { x, y: -hy - rail * 0.55 }, 0.01, { fill: '#f1e3c6' });
  }
  for (let i = 1; i < 4; i++) {
    const y = -hy + (i * t.dimensions.width) / 4;
    circle(d, { x: hx + rail * 0.55, y }, 0.01, { fill: '#f1e3c6' });
    circle(d, { x: -hx - rail * 0.55, y }, 0.01, { fill: '#f1e3c6' });
  }
  line(
    d,
    { x: t.headSpot.x, y: -hy },
    { x: t.headSpot.x, y: hy },
    { color: 'rgba(255,255,255,0.18)', width: 2 },
  );
  circle(d, t.footSpot, 0.008, { fill: 'rgba(255,255,255,0.5)' });
  // Cushion noses and jaws: the segments the balls bounce off.
  t.cushions.forEach((c, i) => {
    line(d, c.a, c.b, { color: t.cushionKinds[i] === 'jaw' ? '#7fe0a8' : '#3fa86b', width: 3 });
  });
  if (!f.pockets)
    for (const p of t.pockets) line(d, p.mouth.a, p.mouth.b, { color: '#3fa86b', width: 3 });

  if (f.layers.trails) trailsLayer(d, f.trails, 'rgba(255, 209, 102, 0.8)');
  if (f.layers.capsule) capsuleLayer(d, f.capsules);

  if (f.layers.contacts) contactsLayer(d, f.contacts, 22);
  for (const b of f.balls) if (!b.pocketed) drawBall(d, b, b.id === f.dragId);
  if (f.layers.aim && f.aim) {
    const a = f.aim;
    line(d, a.from, a.ghost, { color: 'rgba(255,255,255,0.9)', width: 2, dash: [8, 6] });
    const cue = f.balls.find((b) => b.id === 0);
    if (cue)
      circle(d, a.ghost, cue.radius, { stroke: 'rgba(255,255,255,0.95)', width: 2, dash: [4, 4] });
    const len = f.view.toWorldLength(70);
    if (a.objectDirection && a.contact) {
      const target = f.balls.find((b) => b.id === a.ballId);
      const from = target ? target.position : a.contact;
      arrow(
        d,
        from,
        { x: from.x + a.objectDirection.x * len, y: from.y + a.objectDirection.y * len },
        { color: COLORS.vf, width: 3, head: 11 },
      );
    }
    if (a.cueDirection) {
      arrow(
        d,
        a.ghost,
        {
          x: a.ghost.x + a.cueDirection.x * len * 0.8,
          y: a.ghost.y + a.cueDirection.y * len * 0.8,
        },
        { color: COLORS.normal, width: 3, head: 11 },
      );
    }
  }

  if (f.mark) markLayer(d, f.mark);
  if (f.cue) drawCue(d, f.cue);
  if (f.refused) {
    const cue = f.balls.find((b) => b.id === f.dragId);
    if (cue) circle(d, f.refused.at, cue.radius, { stroke: COLORS.danger, width: 3, dash: [4, 3] });
    const s = f.view.worldToScreen(f.refused.at);
    labelScreen(ctx, { x: s.x + 16, y: s.y - 20 }, `can't place: ${f.refused.reason}`, {
      color: COLORS.danger,
      size: f.font,
    });
  }
  // Pocketed balls in a tray along the bottom.
  const potted = f.balls.filter((b) => b.pocketed && b.id !== 0);
  const trayY = f.view.worldToScreen({ x: 0, y: -hy - rail }).y + 22;
  potted.forEach((b, i) => {
    const x = f.size.width / 2 + (i - (potted.length - 1) / 2) * 26;
    const at = f.view.screenToWorld({ x, y: trayY });
    drawBall(d, { ...b, position: at, radius: f.view.toWorldLength(11) }, false);
  });
  if (f.message) {
    labelScreen(ctx, { x: f.size.width / 2, y: 30 }, f.message, {
      size: Math.round(f.font * 1.3),
      color: COLORS.vi,
      align: 'center',
    });
  }
}
