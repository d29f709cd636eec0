/**
 * A case drawn as a small picture: the wall, the ball, the input, the right answer (green) and
 * the student's answer (orange) beside it, with their numbers. `sceneOf` turns a case result into
 * plain shapes in world units (y up); `drawCase` fits them into a canvas.
 */
import { type Vec2, closestPointOnSegment } from '../../physics';
import type { CaseResult } from '../../student/judge';
import type { Exercise, StudentBall, StudentBounds, StudentWall } from '../../student/exercises';
import { fmt, fmtVec } from '../../student/hints';
import type { BallMotion } from '../../student/reference';

export const COLORS = {
  wall: '#e8eef7',
  input: '#a9b6c9',
  expected: '#06d6a0',
  got: '#ff9f1c',
  ball: '#4cc9f0',
  bg: '#0f1724',
};

export type Palette = typeof COLORS;

/**
 * The printed report's colours: white paper, dark lines, and the screen's green, orange and blue
 * darkened until each reads on white (4.5:1 or more), so a report costs little ink.
 */
export const PRINT_COLORS: Palette = {
  wall: '#222222',
  input: '#5c6470',
  expected: '#00795a',
  got: '#b34700',
  ball: '#00668f',
  bg: '#ffffff',
};

/** `color` (one of COLORS) in `palette`; a colour not in COLORS is kept. */
function paint(color: string, palette: Palette): string {
  for (const k of Object.keys(COLORS) as (keyof Palette)[])
    if (COLORS[k] === color) return palette[k];
  return color;
}

type Shape =
  | { kind: 'segment'; a: Vec2; b: Vec2; color: string; width: number; dash?: boolean }
  | { kind: 'arrow'; from: Vec2; v: Vec2; color: string; label: string }
  | { kind: 'circle'; c: Vec2; r: number; color: string; dash?: boolean };

const add = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x + b.x, y: a.y + b.y });
const mid = (w: StudentWall): Vec2 => ({ x: (w.a.x + w.b.x) / 2, y: (w.a.y + w.b.y) / 2 });
const isVec = (v: unknown): v is Vec2 =>
  typeof v === 'object' && v !== null && typeof (v as Vec2).x === 'number';

/**
 * The wall's infinite line (dashed), drawn as far past the ends as the ball is, so a case past an
 * end shows the line an n·(p − centre) test measures to, and where the wall really stops.
 */
function lineThrough(w: StudentWall, b: StudentBall): Shape | null {
  const dx = w.b.x - w.a.x;
  const dy = w.b.y - w.a.y;
  const len2 = dx * dx + dy * dy;
  if (len2 === 0) return null;
  const t = ((b.position.x - w.a.x) * dx + (b.position.y - w.a.y) * dy) / len2;
  if (t >= 0 && t <= 1) return null; // beside the wall: the line adds nothing
  const pad = (3 * b.radius) / Math.sqrt(len2);
  const t0 = Math.min(0, t - pad);
  const t1 = Math.max(1, t + pad);
  return {
    kind: 'segment',
    a: { x: w.a.x + t0 * dx, y: w.a.y + t0 * dy },
    b: { x: w.a.x + t1 * dx, y: w.a.y + t1 * dy },
    color: COLORS.input,
    width: 1.5,
    dash: true,
  };
}

function wallShape(w: StudentWall): Shape {
  return { kind: 'segment', a: w.a, b: w.b, color: COLORS.wall, width: 3 };
}

/** The shapes of one case (world units, y up). */
export function sceneOf(exercise: Exercise, r: CaseResult): Shape[] {
  const out: Shape[] = [];
  const got = r.got;
  const lab = (who: string, v: Vec2) => `${who} ${fmtVec(v)}`;
  switch (exercise) {
    case 'wallVector': {
      const w = r.args[0] as StudentWall;
      out.push(wallShape(w));
      out.push({
        kind: 'arrow',
        from: w.a,
        v: r.expected as Vec2,
        color: COLORS.expected,
        label: lab('right', r.expected as Vec2),
      });
      if (isVec(got))
        out.push({ kind: 'arrow', from: w.a, v: got, color: COLORS.got, label: lab('yours', got) });
      break;
    }
    case 'normalVector': {
      const w = r.args[0] as StudentWall;
      const m = mid(w);
      const len = Math.hypot(w.b.x - w.a.x, w.b.y - w.a.y) / 2;
      out.push(wallShape(w));
      const e = r.expected as Vec2;
      out.push({
        kind: 'arrow',
        from: m,
        v: { x: e.x * len, y: e.y * len },
        color: COLORS.expected,
        label: lab('right', e),
      });
      if (isVec(got)) {
        out.push({
          kind: 'arrow',
          from: m,
          v: { x: got.x * len, y: got.y * len },
          color: COLORS.got,
          label: lab('yours', got),
        });
      }
      break;
    }
    case 'response': {
      const vi = r.args[0] as Vec2;
      const w = r.args[1] as StudentWall;
      const m = mid(w);
      const s =
        Math.hypot(w.b.x - w.a.x, w.b.y - w.a.y) / 2 / Math.max(1e-9, Math.hypot(vi.x, vi.y), 1);
      const sc = (v: Vec2): Vec2 => ({ x: v.x * s, y: v.y * s });
      out.push(wallShape(w));
      out.push({
        kind: 'arrow',
        from: add(m, sc({ x: -vi.x, y: -vi.y })),
        v: sc(vi),
        color: COLORS.input,
        label: lab('vi', vi),
      });
      out.push({
        kind: 'arrow',
        from: m,
        v: sc(r.expected as Vec2),
        color: COLORS.expected,
        label: lab('right vf', r.expected as Vec2),
      });
      if (isVec(got))
        out.push({
          kind: 'arrow',
          from: m,
          v: sc(got),
          color: COLORS.got,
          label: lab('your vf', got),
        });
      break;
    }
    case 'isColliding': {
      const b = r.args[0] as StudentBall;
      const w = r.args[1] as StudentWall;
      const line = lineThrough(w, b);
      if (line) out.push(line);
      out.push(wallShape(w));
      out.push({ kind: 'circle', c: b.position, r: b.radius, color: COLORS.ball });
      // The distance that decides it: from the centre to the wall's nearest point (an end, when
      // the ball is past one), drawn so a ball beside the line but past the end shows its gap.
      const q = closestPointOnSegment(b.position, w);
      out.push({
        kind: 'segment',
        a: b.position,
        b: q,
        color: r.expected ? COLORS.expected : COLORS.got,
        width: 1.5,
      });
      out.push({ kind: 'circle', c: q, r: 0, color: COLORS.wall });
      break;
    }
    case 'boundary':
    case 'updateOrder': {
      const b = r.args[0] as StudentBall;
      const bounds = r.args[1] as StudentBounds;
      const y = b.position.y > 0 ? bounds.max.y : bounds.min.y;
      const x0 = b.position.x - 2;
      const x1 = b.position.x + 2;
      out.push({ kind: 'segment', a: { x: x0, y }, b: { x: x1, y }, color: COLORS.wall, width: 3 });
      for (const xe of [bounds.min.x, bounds.max.x]) {
        if (xe > x0 - 1 && xe < x1 + 1) {
          out.push({
            kind: 'segment',
            a: { x: xe, y: y - 1.5 * Math.sign(y) },
            b: { x: xe, y },
            color: COLORS.input,
            width: 1,
            dash: true,
          });
        }
      }
      const k = 0.6 / Math.max(1, Math.hypot(b.velocity.x, b.velocity.y));
      const arrow = (m: BallMotion, color: string, who: string): void => {
        out.push({ kind: 'circle', c: m.position, r: b.radius, color });
        out.push({
          kind: 'arrow',
          from: m.position,
          v: { x: m.velocity.x * k, y: m.velocity.y * k },
          color,
          label: `${who} ${fmtVec(m.position)} v ${fmtVec(m.velocity)}`,
        });
      };
      out.push({ kind: 'circle', c: b.position, r: b.radius, color: COLORS.input, dash: true });
      arrow(r.expected as BallMotion, COLORS.expected, 'right');
      if (got && typeof got === 'object' && 'position' in got) arrow(got, COLORS.got, 'yours');
      break;
    }
  }
  return out;
}

function bounds(shapes: Shape[]): { min: Vec2; max: Vec2 } {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  const see = (p: Vec2, pad = 0) => {
    minX = Math.min(minX, p.x - pad);
    minY = Math.min(minY, p.y - pad);
    maxX = Math.max(maxX, p.x + pad);
    maxY = Math.max(maxY, p.y + pad);
  };
  for (const s of shapes) {
    if (s.kind === 'segment') {
      see(s.a);
      see(s.b);
    } else if (s.kind === 'arrow') {
      see(s.from);
      see(add(s.from, s.v));
    } else see(s.c, s.r);
  }
  return { min: { x: minX, y: minY }, max: { x: maxX, y: maxY } };
}

function collisionFrame(r: CaseResult): { min: Vec2; max: Vec2 } {
  const b = r.args[0] as StudentBall;
  const q = closestPointOnSegment(b.position, r.args[1] as StudentWall);
  const m = 2.5 * b.radius;
  return bounds([
    { kind: 'circle', c: b.position, r: m, color: '' },
    { kind: 'circle', c: q, r: m, color: '' },
  ]);
}

/** Draws a case into `canvas` (CSS size w × h, crisp on any pixel ratio). */
export function drawCase(
  canvas: HTMLCanvasElement,
  exercise: Exercise,
  r: CaseResult,
  w = 280,
  h = 170,
  palette: Palette = COLORS,
): void {
  const dpr = Math.min(3, globalThis.devicePixelRatio || 1);
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = palette.bg;
  ctx.fillRect(0, 0, w, h);
  const shapes = sceneOf(exercise, r);
  const labelRows =
    exercise === 'isColliding' ? 3 : shapes.filter((s) => s.kind === 'arrow').length;
  const top = 6 + labelRows * 16;
  // A collision case is framed on the ball and the wall's nearest point (an end, past one), so
  // the gap that decides it is large enough to see; the rest of the wall runs off the picture.
  const box = exercise === 'isColliding' ? collisionFrame(r) : bounds(shapes);
  const sx = (w - 24) / Math.max(1e-9, box.max.x - box.min.x);
  const sy = (h - top - 12) / Math.max(1e-9, box.max.y - box.min.y);
  const s = Math.min(sx, sy, 80);
  const cx = (box.min.x + box.max.x) / 2;
  const cy = (box.min.y + box.max.y) / 2;
  const px = (p: Vec2) => ({ x: w / 2 + (p.x - cx) * s, y: top + (h - top) / 2 - (p.y - cy) * s });
  let row = 0;
  ctx.lineCap = 'round';
  for (const sh of shapes) {
    ctx.setLineDash(sh.kind !== 'arrow' && sh.dash ? [4, 4] : []);
    if (sh.kind === 'segment') {
      const a = px(sh.a);
      const b = px(sh.b);
      ctx.strokeStyle = paint(sh.color, palette);
      ctx.lineWidth = sh.width;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
    } else if (sh.kind === 'circle') {
      const c = px(sh.c);
      ctx.strokeStyle = paint(sh.color, palette);
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(c.x, c.y, Math.max(2, sh.r * s), 0, Math.PI * 2);
      ctx.stroke();
    } else {
      const a = px(sh.from);
      const b = px(add(sh.from, sh.v));
      ctx.strokeStyle = ctx.fillStyle = paint(sh.color, palette);
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(a.x, a.y);
      ctx.lineTo(b.x, b.y);
      ctx.stroke();
      const ang = Math.atan2(b.y - a.y, b.x - a.x);
      if (Math.hypot(b.x - a.x, b.y - a.y) > 4) {
        ctx.beginPath();
        ctx.moveTo(b.x, b.y);
        ctx.lineTo(b.x - 10 * Math.cos(ang - 0.45), b.y - 10 * Math.sin(ang - 0.45));
        ctx.lineTo(b.x - 10 * Math.cos(ang + 0.45), b.y - 10 * Math.sin(ang + 0.45));
        ctx.closePath();
        ctx.fill();
      }
      ctx.font = '13px system-ui, sans-serif';
      ctx.fillText(sh.label, 8, 18 + row * 16);
      row++;
    }
  }
  if (exercise === 'isColliding') {
    const b = r.args[0] as StudentBall;
    const q = closestPointOnSegment(b.position, r.args[1] as StudentWall);
    const d = Math.hypot(b.position.x - q.x, b.position.y - q.y);
    ctx.font = '13px system-ui, sans-serif';
    ctx.fillStyle = palette.expected;
    ctx.fillText(`right: ${r.expected ? 'colliding' : 'not colliding'}`, 8, 18);
    ctx.fillStyle = palette.got;
    ctx.fillText(`yours: ${r.got === null ? '—' : r.got ? 'colliding' : 'not colliding'}`, 8, 34);
    ctx.fillStyle = palette.wall;
    ctx.fillText(`to the wall ${fmt(d)} ${d <= b.radius ? '≤' : '>'} r ${fmt(b.radius)}`, 8, 50);
  }
}
