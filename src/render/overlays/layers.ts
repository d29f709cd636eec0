/**
 * The overlays, one small pure layer each: `(draw, data) → void`. The data is computed by the
 * sim (src/sim/worksheet, src/sim/pool); a layer only draws it, labelled with its live numbers.
 * A scene composes the layers it wants, each switchable.
 */
import type { Vec2 } from '../../physics';
import {
  COLORS,
  type Draw,
  arrow,
  capsule,
  circle,
  dot,
  flushLabels,
  fmt,
  fmtVec,
  label,
  labelScreen,
  line,
  trail,
} from './draw';

const add = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x + b.x, y: a.y + b.y });
const mul = (a: Vec2, s: number): Vec2 => ({ x: a.x * s, y: a.y * s });

/** wallVec = b − a, drawn beside the wall from the bottom (a) handle to the top (b). */
export function wallVecLayer(
  d: Draw,
  data: Readonly<{ a: Vec2; b: Vec2; wallVec: Vec2; normal: Vec2 | null }>,
): void {
  // Offset to the side opposite the normal so it doesn't cover the wall or the normal arrow.
  const side = data.normal ? mul(data.normal, -d.view.toWorldLength(26)) : { x: 0, y: 0 };
  const a = add(data.a, side);
  const b = add(data.b, side);
  arrow(d, a, b, { color: COLORS.wallVec, width: 3, dash: [10, 6] });
  // The label sits beside the arrow's middle, on the far side from the normal.
  const mid = add(mul(add(a, b), 0.5), mul(side, 1.6));
  const leftward = data.normal ? data.normal.x > 0 : false;
  label(d, mid, `wallVec = b − a = ${fmtVec(data.wallVec)}`, {
    color: COLORS.wallVec,
    align: leftward ? 'right' : 'left',
    dy: -d.font * 1.3,
  });
}

/** The wall's centre (a + b) / 2, labelled on the side away from the normal. */
export function wallCentreLayer(
  d: Draw,
  data: Readonly<{ centre: Vec2; normal: Vec2 | null }>,
): void {
  dot(d, data.centre, 7, COLORS.wallVec);
  const right = data.normal ? data.normal.x <= 0 : true;
  label(d, data.centre, `centre ${fmtVec(data.centre)}`, {
    dx: right ? 16 : -16,
    align: right ? 'left' : 'right',
    dy: d.font * 1.3,
  });
}

/**
 * perp = Perpendicular(wallVec) = (−y, x), drawn from the wall's centre at its true world length
 * (as long as the wall): the worksheet's step before normalising, so beside n it shows what
 * `.normalized` changes (the direction stays, the length becomes 1).
 */
export function perpLayer(d: Draw, data: Readonly<{ centre: Vec2; wallVec: Vec2 }>): void {
  const perp = { x: -data.wallVec.y, y: data.wallVec.x };
  const tip = add(data.centre, perp);
  arrow(d, data.centre, tip, { color: COLORS.perp, width: 4, dash: [12, 6] });
  label(d, tip, `perp = ${fmtVec(perp)}, |perp| = ${fmt(Math.hypot(perp.x, perp.y))}`, {
    color: COLORS.perp,
    dx: perp.x >= 0 ? 10 : -10,
    align: perp.x >= 0 ? 'left' : 'right',
    dy: perp.y >= 0 ? -12 : 12,
  });
}

/** normalVec = normalize(perpendicular(wallVec)), from the wall's centre, a fixed screen length. */
export function normalLayer(d: Draw, data: Readonly<{ centre: Vec2; normal: Vec2 }>): void {
  const tip = add(data.centre, mul(data.normal, d.view.toWorldLength(110)));
  arrow(d, data.centre, tip, { color: COLORS.normal, width: 5 });
  label(d, tip, `normalVec n = ${fmtVec(data.normal)}`, {
    color: COLORS.normal,
    dx: data.normal.x >= 0 ? 10 : -10,
    align: data.normal.x >= 0 ? 'left' : 'right',
    dy: data.normal.y >= 0 ? -10 : 10,
  });
}

/** The distance from the ball's centre to the wall's closest point, against the radius. */
export function distanceLayer(
  d: Draw,
  data: Readonly<{
    center: Vec2;
    closest: Vec2;
    distance: number;
    radius: number;
    colliding: boolean;
  }>,
): void {
  const color = data.colliding ? COLORS.danger : COLORS.text;
  line(d, data.center, data.closest, { color, width: 3, dash: [4, 6] });
  dot(d, data.closest, 6, color);
  // The label sits beside the distance line's middle, off to one side (perpendicular).
  const dx = data.closest.x - data.center.x;
  const dy = data.closest.y - data.center.y;
  const len = Math.hypot(dx, dy) || 1;
  const off = d.view.toWorldLength(d.font * 1.2);
  const mid = {
    x: (data.center.x + data.closest.x) / 2 - (dy / len) * off,
    y: (data.center.y + data.closest.y) / 2 + (dx / len) * off,
  };
  const sign = data.colliding ? '≤' : '>';
  label(d, mid, `distance ${fmt(data.distance)} ${sign} r ${fmt(data.radius)}`, {
    color,
    align: 'center',
  });
}

export type BounceData = Readonly<{
  center: Vec2; // ball centre at the contact
  point: Vec2; // contact point on the wall
  normal: Vec2; // unit, wall → ball
  vi: Vec2;
  negVi: Vec2;
  projection: Vec2;
  twoP: Vec2;
  vf: Vec2;
  scale: number; // world units drawn per (world unit / s)
  show: Readonly<{ vi: boolean; negVi: boolean; projection: boolean; twoP: boolean; vf: boolean }>;
}>;

/**
 * The last bounce where it happened: vi arriving at the ball's centre C at contact, vf leaving
 * it, and the contact point on the wall. The full construction is drawn by `bounceInsetLayer`.
 */
export function bounceLayer(d: Draw, b: BounceData): void {
  const c = b.center;
  const s = b.scale;
  const viTail = add(c, mul(b.vi, -s));
  const vfTip = add(c, mul(b.vf, s));
  const side = (v: Vec2, px: number): Vec2 => {
    const len = Math.hypot(v.x, v.y) || 1;
    return mul({ x: -v.y / len, y: v.x / len }, d.view.toWorldLength(px));
  };
  circle(d, c, d.view.toWorldLength(5), { stroke: COLORS.text, width: 2 });
  if (b.show.vi) {
    arrow(d, viTail, c, { color: COLORS.vi, width: 5 });
    label(d, add(mul(add(viTail, c), 0.5), side(b.vi, 22)), `vi ${fmtVec(b.vi)}`, {
      color: COLORS.vi,
      align: 'center',
    });
  }
  if (b.show.vf) {
    arrow(d, c, vfTip, { color: COLORS.vf, width: 6 });
    label(d, add(mul(add(c, vfTip), 0.5), side(b.vf, -26)), `vf ${fmtVec(b.vf)}`, {
      color: COLORS.vf,
      align: 'center',
    });
  }
  dot(d, b.point, 6, COLORS.danger);
}

export type InsetBox = Readonly<{ x: number; y: number; width: number; height: number }>;

/**
 * The lecture slide's construction for the last bounce, big, in a box of its own (screen px):
 * from the contact O, vi arriving (O − vi → O) and going on as a dashed ghost (O → O + vi);
 * −vi back from O; P = proj(−vi, n) along the normal with the dotted drop from −vi's tip;
 * 2P tip to tail from the ghost's tip; and vf from O to the same point: vi + 2P = vf.
 * The wall runs through O. Screen y points down, so world vectors are flipped in y here.
 */
export function bounceInsetLayer(
  ctx: CanvasRenderingContext2D,
  box: InsetBox,
  b: BounceData,
  font: number,
): void {
  const v = (p: Vec2): Vec2 => ({ x: p.x, y: -p.y }); // world (y up) → screen direction
  const pts = [v(mul(b.vi, -1)), v(b.vi), v(b.vf), v(b.projection), { x: 0, y: 0 }];
  const minX = Math.min(...pts.map((p) => p.x));
  const maxX = Math.max(...pts.map((p) => p.x));
  const minY = Math.min(...pts.map((p) => p.y));
  const maxY = Math.max(...pts.map((p) => p.y));
  const padX = font * 5.5;
  const padTop = font * 2.6;
  const padBottom = font * 1.4;
  const k = Math.min(
    (box.width - 2 * padX) / Math.max(1e-9, maxX - minX),
    (box.height - padTop - padBottom) / Math.max(1e-9, maxY - minY),
  );
  const ox = box.x + padX + (box.width - 2 * padX - (maxX - minX) * k) / 2 - minX * k;
  const oy = box.y + padTop + (box.height - padTop - padBottom - (maxY - minY) * k) / 2 - minY * k;
  const at = (p: Vec2): Vec2 => ({ x: ox + v(p).x * k, y: oy + v(p).y * k });
  // A Draw whose "world" is this box's vector space (identity view in screen px).
  const view = {
    scale: 1,
    yUp: false,
    origin: { x: 0, y: 0 },
    worldToScreen: (p: Vec2) => p,
    screenToWorld: (p: Vec2) => p,
    toScreenLength: (l: number) => l,
    toWorldLength: (l: number) => l,
  };
  // Labels are placed together at the end (placeLabels.ts): off each other, the arrows, the
  // title and the contact dot, inside the box (−vi used to touch vi, and P was cut by an arrow).
  const titleBox = { x: box.x, y: box.y, w: box.width, h: font * 1.8 };
  const d: Draw = {
    ctx,
    view,
    font,
    placed: [titleBox],
    labels: [],
    segments: [],
    bounds: {
      x: box.x + 4,
      y: box.y + font * 1.8,
      w: box.width - 8,
      h: box.height - font * 1.8 - 4,
    },
  };
  ctx.save();
  ctx.fillStyle = 'rgba(10, 17, 28, 0.9)';
  ctx.strokeStyle = '#2c3d5e';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.roundRect(box.x, box.y, box.width, box.height, 12);
  ctx.fill();
  ctx.stroke();
  ctx.restore();
  labelScreen(
    ctx,
    { x: box.x + 12, y: box.y + font * 0.9 },
    'last bounce: vf = vi + 2·proj(−vi, n)',
    {
      size: font,
      color: COLORS.text,
    },
  );
  const o = at({ x: 0, y: 0 });
  // The wall through O (perpendicular to n) and the normal.
  const t = { x: -b.normal.y, y: b.normal.x };
  const reach = Math.hypot(box.width, box.height);
  const w1 = { x: o.x + v(t).x * reach, y: o.y + v(t).y * reach };
  const w2 = { x: o.x - v(t).x * reach, y: o.y - v(t).y * reach };
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.x + 2, box.y + font * 1.8, box.width - 4, box.height - font * 1.8 - 2);
  ctx.clip();
  line(d, w1, w2, { color: 'rgba(241,245,251,0.55)', width: 4 });
  ctx.restore();
  const nTip = { x: o.x + v(b.normal).x * font * 2.2, y: o.y + v(b.normal).y * font * 2.2 };
  arrow(d, o, nTip, { color: COLORS.normal, width: 3, head: 10 });
  label(d, nTip, 'n', { size: font, color: COLORS.normal, dx: 6 });
  const viTail = at(mul(b.vi, -1));
  const viGhost = at(b.vi);
  const pTip = at(b.projection);
  const vfTip = at(b.vf);
  const tag = (p: Vec2, text: string, color: string, align: CanvasTextAlign = 'center'): void =>
    label(d, p, text, { size: font, color, align });
  if (b.show.vi) {
    arrow(d, viTail, o, { color: COLORS.vi, width: 5 });
    // Beside the middle of the incoming arrow, on the side away from the normal.
    const lx = o.x - viTail.x;
    const ly = o.y - viTail.y;
    const ll = Math.hypot(lx, ly) || 1;
    const nx = v(b.normal).x;
    const ny = v(b.normal).y;
    const sgn = (-ly / ll) * nx + (lx / ll) * ny > 0 ? -1 : 1;
    tag(
      {
        x: (viTail.x + o.x) / 2 + sgn * (-ly / ll) * font * 1.4,
        y: (viTail.y + o.y) / 2 + sgn * (lx / ll) * font * 1.4,
      },
      `vi ${fmtVec(b.vi)}`,
      COLORS.vi,
    );
  }
  if (b.show.negVi) {
    arrow(d, o, viTail, { color: COLORS.negVi, width: 3, dash: [8, 6], head: 12 });
    {
      // Past −vi's tip, on the normal's side (vi's label is on the other side).
      const ux = viTail.x - o.x;
      const uy = viTail.y - o.y;
      const ul = Math.hypot(ux, uy) || 1;
      tag(
        {
          x: viTail.x + (ux / ul) * 8 + v(b.normal).x * font,
          y: viTail.y + (uy / ul) * 8 + v(b.normal).y * font,
        },
        `−vi ${fmtVec(b.negVi)}`,
        COLORS.negVi,
        ux < 0 ? 'right' : 'left',
      );
    }
  }
  if (b.show.projection) {
    line(d, viTail, pTip, { color: COLORS.projection, width: 2, dash: [2, 6] });
    arrow(d, o, pTip, { color: COLORS.projection, width: 5 });
    tag({ x: pTip.x, y: pTip.y - font * 0.9 }, `P ${fmtVec(b.projection)}`, COLORS.projection);
  }
  if (b.show.twoP) {
    arrow(d, o, viGhost, { color: COLORS.vi, width: 2, dash: [6, 8], head: 10 });
    arrow(d, viGhost, vfTip, { color: COLORS.projection, width: 4, dash: [12, 6] });
    const mid = { x: (viGhost.x + vfTip.x) / 2, y: (viGhost.y + vfTip.y) / 2 };
    tag({ x: mid.x + 10, y: mid.y }, `2P ${fmtVec(b.twoP)}`, COLORS.projection, 'left');
  }
  if (b.show.vf) {
    arrow(d, o, vfTip, { color: COLORS.vf, width: 6 });
    tag({ x: vfTip.x, y: vfTip.y - font * 0.9 }, `vf ${fmtVec(b.vf)}`, COLORS.vf);
  }
  dot(d, o, 5, COLORS.danger);
  d.placed!.push({ x: o.x - 7, y: o.y - 7, w: 14, h: 14 });
  flushLabels(d);
}

export type ContactMark = Readonly<{ point: Vec2; normal: Vec2; age: number }>;

/** Contact points and their normals (newest brightest); `lengthPx` is the normal's length. */
export function contactsLayer(d: Draw, contacts: readonly ContactMark[], lengthPx = 40): void {
  const len = d.view.toWorldLength(lengthPx);
  for (const c of contacts) {
    if (c.age >= 1) continue;
    d.ctx.save();
    d.ctx.globalAlpha = Math.max(0.25, 1 - c.age);
    dot(d, c.point, lengthPx < 30 ? 3 : 5, COLORS.danger);
    arrow(d, c.point, add(c.point, mul(c.normal, len)), {
      color: COLORS.normal,
      width: 2,
      head: lengthPx < 30 ? 6 : 9,
    });
    d.ctx.restore();
  }
}

export type Capsule = Readonly<{ from: Vec2; to: Vec2; radius: number }>;

/** The capsule each moving ball's centre swept in the last step (what a swept test checks). */
export function capsuleLayer(d: Draw, capsules: readonly Capsule[]): void {
  for (const c of capsules) capsule(d, c.from, c.to, c.radius);
}

/** Recent paths of the balls. */
export function trailsLayer(
  d: Draw,
  trails: readonly (readonly Vec2[])[],
  color: string = COLORS.vi,
): void {
  for (const t of trails) trail(d, t, color, 3);
}

export type MarkDrawing = Readonly<{ at: Vec2; text: string; radius: number }>;

/**
 * A lab link's failure marker ("tunnelled here", "stuck here"…): a dashed red ring twice the
 * ball's size at the point, a cross at its centre and the words, so the failure is found at once.
 */
export function markLayer(d: Draw, m: MarkDrawing): void {
  const ringPx = Math.max(18, d.view.toScreenLength(m.radius * 2));
  const ring = d.view.toWorldLength(ringPx);
  circle(d, m.at, ring, { stroke: COLORS.danger, width: 4, dash: [7, 5] });
  const arm = d.view.toWorldLength(7);
  line(
    d,
    { x: m.at.x - arm, y: m.at.y - arm },
    { x: m.at.x + arm, y: m.at.y + arm },
    { color: COLORS.danger, width: 3 },
  );
  line(
    d,
    { x: m.at.x - arm, y: m.at.y + arm },
    { x: m.at.x + arm, y: m.at.y - arm },
    { color: COLORS.danger, width: 3 },
  );
  label(d, m.at, m.text, { color: COLORS.danger, dx: ringPx + 8, dy: -ringPx * 0.6 });
}
