/**
 * One interface for the two pool scenes, so the page wires a scene without asking which it is:
 * the worksheet (src/app/pool/worksheetController.ts) and the full table (tableController.ts).
 * A controller owns its scene state and its history; the page owns the loop, the pointer and the
 * panels and talks to whichever controller is active.
 */
import type { Method, Vec2 } from '../../physics';
import type { CueSettings, SceneModel } from '../../sim/worksheet';
import type { View, WorldRect } from '../../render/canvas';
import type { CueDrawing, WorksheetLayers } from '../../render/pool/worksheetRender';
import type { Mark, PoolScene } from '../poolUrl';
import type { Target } from './gestures';
import type { History } from './history';

/** One row of the side panel's live numbers. */
export type SideRow = Readonly<{ name: string; value: string; tone?: 'hit' | 'normal' | 'muted' }>;
export type Status = Readonly<{ text: string; kind: 'ok' | 'hit' | 'info' }>;

/** What the page passes a controller to draw one frame. */
export type DrawInputs = Readonly<{
  ctx: CanvasRenderingContext2D;
  view: View;
  size: Readonly<{ width: number; height: number }>;
  font: number;
  layers: WorksheetLayers & { aim: boolean };
  cue: CueDrawing | null;
  hover: Target | null;
  dragging: Target | null;
  mark: Mark | null;
}>;

export interface SceneController {
  readonly scene: PoolScene;
  /** The fixed step this scene's loop runs at. */
  readonly dt: number;
  readonly history: History;
  readonly model: SceneModel;
  readonly cue: CueSettings;
  /** Scene seconds a contact mark stays on screen. */
  readonly markLife: number;
  /** The world rectangle that shows the whole scene. */
  world(): WorldRect;
  /** A ball radius in world units (for framing and hit slop). */
  radius(): number;
  /** Where the scene's last contact was, or null. */
  lastContact(): Vec2 | null;
  /** Advances one fixed step. */
  step(dt: number): void;
  /** What lies under world point `p` (a ball, or a wall handle), with where it is now. */
  hitTest(p: Vec2, view: View): { target: Target; origin: Vec2 } | null;
  /** Moves a ball or a handle (refused moves are shown, not thrown). */
  drag(target: Target, to: Vec2): void;
  /** Ends a drag (clears a refusal shown while dragging). */
  endDrag(): void;
  /** The cue ball's centre, or null when it is off the table. */
  cueBall(): Vec2 | null;
  /** Why the cue cannot be used now, or null. */
  cueProblem(): string | null;
  shoot(velocity: Vec2): void;
  method(): Readonly<{ method: Method; substeps: number }>;
  setMethod(method: Method, substeps: number): void;
  /** Reset the ball (worksheet) or re-rack (table). */
  reset(): void;
  /** The JSON snapshot for `window.ricochet.state()`. */
  snapshot(paused: boolean): unknown;
  /** The scene in words, for the canvas's live description (./describe.ts). */
  describe(paused: boolean): string;
  /** The query string that reopens this scene as it is now (or as it was at the last shot). */
  url(paused: boolean): string;
  draw(inputs: DrawInputs): void;
  status(): Status;
  sideRows(): readonly SideRow[];
  /** A sentence under the numbers explaining them, or null. */
  readonly sideNote: string | null;
  /** Text for the canvas's aria-label and for the help line. */
  readonly ariaLabel: string;
  readonly help: readonly (string | { kbd: string } | { b: string })[];
}

/** A rectangle around `points`, padded by `pad` and at least `minHalf` from its centre each way. */
export function frameAround(points: readonly Vec2[], pad: number, minHalf: number): WorldRect {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const p of points) {
    minX = Math.min(minX, p.x);
    minY = Math.min(minY, p.y);
    maxX = Math.max(maxX, p.x);
    maxY = Math.max(maxY, p.y);
  }
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  const hx = Math.max(minHalf, (maxX - minX) / 2 + pad);
  const hy = Math.max(minHalf, (maxY - minY) / 2 + pad);
  return { min: { x: cx - hx, y: cy - hy }, max: { x: cx + hx, y: cy + hy } };
}

/** The words a mark is drawn with. */
export const MARK_LABELS: Readonly<Record<Mark['kind'], string>> = {
  tunnel: 'tunnelled here',
  stuck: 'stuck here',
  escaped: 'escaped here',
  energy: 'gained energy here',
};
