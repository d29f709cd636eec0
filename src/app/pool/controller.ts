/**
 * One interface for the two pool scenes, so the page wires a scene without asking which it is:
 * the worksheet (src/app/pool/worksheetController.ts) and the full table (tableController.ts).
 * A controller owns its scene state and its history; the page owns the loop, the pointer and the
 * panels and talks to whichever controller is active.
 */
import type { Method, Vec2 } from '../../physics';
import type { SoundCue } from '../../audio';
import type { SceneModel } from '../../sim/scene';
import type { CueSettings } from '../../sim/worksheet';
import type { View, WorldRect } from '../../render/canvas';
import type { CueDrawing, WorksheetLayers } from '../../render/pool/worksheetRender';
import type { Mark, PoolScene } from '../poolUrl';
import type { Target } from './gestures';
import type { History, HistoryLimits } from './history';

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

/** What a controller needs from the page: sound, messages, and how much history to keep. */
export type ControllerDeps = Readonly<{
  /** Plays the sounds for a batch of events (null: no sound for that event). */
  play(cues: readonly (SoundCue | null)[]): void;
  /** Shows a short message (a refused drag or shot). */
  notify(text: string): void;
  limits: HistoryLimits;
}>;

/**
 * What one frame shows of a scene: its view-model, derived once from the scene's state and
 * then read by the canvas, the side panel, the live description and the hook's snapshot.
 */
export interface SceneFrame {
  readonly status: Status;
  readonly rows: readonly SideRow[];
  /** The method in use as the Model panel names it ("swept", "substep × 4"). */
  readonly methodName: string;
  draw(inputs: DrawInputs): void;
  /** The scene in words, for the canvas's live description (./describe.ts). */
  describe(): string;
  /** The JSON snapshot for `window.ricochet.state()`. */
  snapshot(): object;
  /**
   * The worksheet's inset: the lecture slide's construction of the last bounce, on its own
   * canvas; false when there is no bounce to draw. Absent for a scene with no inset.
   */
  drawInset?(
    ctx: CanvasRenderingContext2D,
    size: Readonly<{ width: number; height: number }>,
    layers: DrawInputs['layers'],
  ): boolean;
}

/** A scene's fixed words: the canvas's label, the help line and the note under the numbers. */
export type SceneText = Readonly<{
  /** Text for the canvas's aria-label. */
  ariaLabel: string;
  help: readonly (string | { kbd: string } | { b: string })[];
  /** A sentence under the numbers explaining them, or null. */
  sideNote: string | null;
}>;

export interface SceneController {
  readonly scene: PoolScene;
  /**
   * The scene's state: replaced, never changed in place, on every step and edit, so the page
   * can tell a changed scene by identity (the address is re-encoded only then).
   */
  readonly state: object;
  /** The fixed step this scene's loop runs at. */
  readonly dt: number;
  readonly history: History;
  readonly model: SceneModel;
  readonly cue: CueSettings;
  readonly text: SceneText;
  /** The world rectangle that shows the whole scene. */
  world(): WorldRect;
  /** A ball radius in world units (for framing and hit slop). */
  radius(): number;
  /** Where the scene's last contact was, or null. */
  lastContact(): Vec2 | null;
  /** Advances one fixed step. */
  step(dt: number): void;
  /**
   * True when another step would change nothing drawn: nothing moves, no contact mark is still
   * fading, and no one else's code (the student's) takes the steps. The page's loop sleeps then.
   */
  atRest(): boolean;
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
  /** The view-model of the scene as it is now: the page makes one per frame. */
  frame(paused: boolean): SceneFrame;
  /** The query string that reopens this scene as it is now (or as it was at the last shot). */
  url(paused: boolean): string;
}

/** The method as the panels name it. */
export function methodName(m: Readonly<{ method: Method; substeps: number }>): string {
  return m.method === 'substep' ? `substep × ${m.substeps}` : m.method;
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
