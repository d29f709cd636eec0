/**
 * A crisp canvas at any devicePixelRatio, and a world↔screen view.
 *
 * `createCrispCanvas(canvas)` sizes the canvas's backing store to CSS size × DPR, keeps it in
 * step with its container (ResizeObserver, window resize) and with DPR changes (browser zoom,
 * moving the window to another monitor: matchMedia on the current resolution), and hands out a
 * 2D context whose transform already maps CSS pixels. Put the canvas inside a sized container;
 * theme.css's `.stage` class does that without feedback loops.
 *
 * `fitView(world, size, options)` fits a world rectangle into the canvas (uniform scale, centred,
 * with a margin in CSS pixels), optionally with y pointing up, and converts points both ways in
 * CSS pixels relative to the canvas's top-left.
 */

import type { Vec2 } from '../physics';
export type WorldRect = Readonly<{ min: Vec2; max: Vec2 }>;
export type CssSize = Readonly<{ width: number; height: number }>;

export type CrispCanvas = {
  readonly canvas: HTMLCanvasElement;
  /** 2D context with the DPR scale applied: draw in CSS pixels. */
  readonly ctx: CanvasRenderingContext2D;
  /** Size in CSS pixels. */
  readonly size: CssSize;
  readonly dpr: number;
  /** Resets the transform to CSS pixels and clears (optionally fills) the whole canvas. */
  clear(fill?: string): void;
  /** Measures again now (also done automatically). */
  resize(): void;
  /** Called after every size or DPR change (and once when registered). Returns an unsubscribe. */
  onResize(listener: (c: CrispCanvas) => void): () => void;
  dispose(): void;
};

export type CrispCanvasOptions = Readonly<{
  /** Element whose content box gives the size (default: the canvas's parent). */
  container?: HTMLElement;
  /** Window to watch for DPR changes (default: `window`). */
  win?: Window;
  /** Context attributes, e.g. `{ alpha: false }`. */
  context?: CanvasRenderingContext2DSettings;
}>;

/** Backing-store size for a CSS size at a DPR: whole device pixels, at least 1. */
export function backingSize(css: CssSize, dpr: number): CssSize {
  const d = Number.isFinite(dpr) && dpr > 0 ? dpr : 1;
  return {
    width: Math.max(1, Math.round(css.width * d)),
    height: Math.max(1, Math.round(css.height * d)),
  };
}

/** Makes `canvas` crisp and self-resizing; throws only if the browser gives no 2D context. */
export function createCrispCanvas(
  canvas: HTMLCanvasElement,
  options: CrispCanvasOptions = {},
): CrispCanvas {
  const win = options.win ?? window;
  const container = options.container ?? canvas.parentElement ?? canvas;
  const ctx = canvas.getContext('2d', options.context);
  if (!ctx) throw new Error('This browser could not create a 2D canvas context.');

  let size: CssSize = { width: 1, height: 1 };
  let dpr = 1;
  const listeners = new Set<(c: CrispCanvas) => void>();
  let mql: MediaQueryList | null = null;

  const measure = (): CssSize => {
    const r = container.getBoundingClientRect();
    if (container === canvas) return { width: r.width, height: r.height };
    const cs = win.getComputedStyle(container);
    const padX = parseFloat(cs.paddingLeft) + parseFloat(cs.paddingRight) || 0;
    const padY = parseFloat(cs.paddingTop) + parseFloat(cs.paddingBottom) || 0;
    const bX = parseFloat(cs.borderLeftWidth) + parseFloat(cs.borderRightWidth) || 0;
    const bY = parseFloat(cs.borderTopWidth) + parseFloat(cs.borderBottomWidth) || 0;
    return { width: Math.max(0, r.width - padX - bX), height: Math.max(0, r.height - padY - bY) };
  };

  const resize = (): void => {
    const css = measure();
    const nextDpr = win.devicePixelRatio > 0 ? win.devicePixelRatio : 1;
    const back = backingSize(css, nextDpr);
    const changed =
      css.width !== size.width ||
      css.height !== size.height ||
      nextDpr !== dpr ||
      canvas.width !== back.width ||
      canvas.height !== back.height;
    if (nextDpr !== dpr) watchDpr(nextDpr);
    size = { width: Math.max(1, css.width), height: Math.max(1, css.height) };
    dpr = nextDpr;
    if (!changed) return;
    canvas.width = back.width;
    canvas.height = back.height;
    canvas.style.width = `${size.width}px`;
    canvas.style.height = `${size.height}px`;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    for (const l of listeners) l(crisp);
  };

  // A media query matches only the current DPR; when it stops matching, re-arm for the new one.
  const onDprChange = (): void => resize();
  function watchDpr(current: number): void {
    mql?.removeEventListener('change', onDprChange);
    mql =
      typeof win.matchMedia === 'function' ? win.matchMedia(`(resolution: ${current}dppx)`) : null;
    mql?.addEventListener('change', onDprChange);
  }

  const ro = typeof ResizeObserver === 'function' ? new ResizeObserver(() => resize()) : null;
  ro?.observe(container);
  win.addEventListener('resize', resize);

  const crisp: CrispCanvas = {
    canvas,
    ctx,
    get size() {
      return size;
    },
    get dpr() {
      return dpr;
    },
    clear(fill) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      if (fill) {
        ctx.fillStyle = fill;
        ctx.fillRect(0, 0, canvas.width, canvas.height);
      } else {
        ctx.clearRect(0, 0, canvas.width, canvas.height);
      }
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    },
    resize,
    onResize(listener) {
      listeners.add(listener);
      listener(crisp);
      return () => listeners.delete(listener);
    },
    dispose() {
      ro?.disconnect();
      win.removeEventListener('resize', resize);
      mql?.removeEventListener('change', onDprChange);
      listeners.clear();
    },
  };
  dpr = 0; // force the first resize to apply
  resize();
  return crisp;
}

export type ViewOptions = Readonly<{
  /** Space kept free on every side, CSS pixels (default 16). */
  margin?: number;
  /** World y points up (maths convention); default false (y down, like the screen). */
  yUp?: boolean;
}>;

/** A uniform-scale mapping between world units and CSS pixels. */
export type View = Readonly<{
  /** CSS pixels per world unit. */
  scale: number;
  yUp: boolean;
  /** Screen position (CSS px) of the world origin. */
  origin: Vec2;
  worldToScreen(p: Vec2): Vec2;
  screenToWorld(p: Vec2): Vec2;
  /** A world length in CSS pixels. */
  toScreenLength(worldLength: number): number;
  /** A CSS-pixel length in world units (for hit radii, line widths). */
  toWorldLength(cssLength: number): number;
}>;

/**
 * Fits `world` into `size` with `margin` CSS pixels each side, keeping the aspect ratio and
 * centring the spare space. A degenerate world or canvas gives scale 1 rather than NaN.
 */
export function fitView(world: WorldRect, size: CssSize, options: ViewOptions = {}): View {
  const margin = Math.max(0, options.margin ?? 16);
  const yUp = options.yUp ?? false;
  const ww = world.max.x - world.min.x;
  const wh = world.max.y - world.min.y;
  const aw = Math.max(1, size.width - 2 * margin);
  const ah = Math.max(1, size.height - 2 * margin);
  let scale = Math.min(aw / ww, ah / wh);
  if (!Number.isFinite(scale) || scale <= 0) scale = 1;
  // Centre of the world rectangle maps to the centre of the canvas.
  const cx = (world.min.x + world.max.x) / 2;
  const cy = (world.min.y + world.max.y) / 2;
  const sx = size.width / 2;
  const sy = size.height / 2;
  const ys = yUp ? -scale : scale;
  const origin = { x: sx - cx * scale, y: sy - cy * ys };
  return {
    scale,
    yUp,
    origin,
    worldToScreen: (p) => ({ x: origin.x + p.x * scale, y: origin.y + p.y * ys }),
    screenToWorld: (p) => ({ x: (p.x - origin.x) / scale, y: (p.y - origin.y) / ys }),
    toScreenLength: (l) => l * scale,
    toWorldLength: (l) => l / scale,
  };
}
