/**
 * One frame of the pool page: the active scene's view-model is made once (SceneController
 * `frame`), and the canvas, the worksheet's inset, the side panel, the live description and the
 * address all read that one frame. The address is encoded only when the scene changed (./links.ts).
 */
import type { CssSize } from '../../render/canvas';
import type { WorksheetLayers } from '../../render/pool/worksheetRender';
import type { LiveDescription } from '../liveDescription';
import type { SceneController, SceneFrame } from './controller';
import type { LinkWriter } from './links';
import type { PageView } from './pageView';
import type { ScenePointer } from './pagePointer';
import type { SidePanel } from './sidePanel';

/** A canvas as the frame draws on it (src/render/canvas.ts `CrispCanvas`). */
export type FrameCanvas = Readonly<{
  ctx: CanvasRenderingContext2D;
  size: CssSize;
  clear(fill?: string): void;
}>;

export type FrameParts = Readonly<{
  active(): SceneController;
  paused(): boolean;
  canvas: FrameCanvas;
  inset: FrameCanvas;
  /** The inset's container: `data-empty` lets pool.css fold it to a line when there is no bounce. */
  insetStage: HTMLElement;
  view: PageView;
  pointer: Pick<ScenePointer, 'gesture' | 'hover'>;
  layers(): WorksheetLayers & { aim: boolean };
  side: Pick<SidePanel, 'update'>;
  live: Pick<LiveDescription, 'offer'>;
  links: Pick<LinkWriter, 'write'>;
}>;

const BACKGROUND = '#0a111c';

/** Draws one frame of the active scene; returns its view-model (for a description now). */
export function drawFrame(p: FrameParts): SceneFrame {
  const c = p.active();
  const frame = c.frame(p.paused());
  const v = p.view.view();
  const layers = p.layers();
  const gesture = p.pointer.gesture;
  p.canvas.clear(BACKGROUND);
  frame.draw({
    ctx: p.canvas.ctx,
    view: v,
    size: p.canvas.size,
    font: p.view.font(),
    layers,
    cue: p.view.cueDrawing(v, gesture),
    hover: p.pointer.hover,
    dragging: gesture?.kind === 'drag' ? gesture.target : null,
    mark: p.view.markFor(c),
  });
  if (frame.drawInset) {
    p.inset.clear(BACKGROUND);
    const empty = String(!frame.drawInset(p.inset.ctx, p.inset.size, layers));
    if (p.insetStage.dataset.empty !== empty) p.insetStage.dataset.empty = empty;
  }
  p.side.update(c, frame);
  p.live.offer(() => frame.describe());
  p.links.write(false);
  return frame;
}
