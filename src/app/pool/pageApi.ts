/** The pool page as the guide and the typed-values panel see it (built by page.ts). */
import type { WorksheetLayers } from '../../render/pool/worksheetRender';
import type { Loop } from '../loop';
import type { PoolScene } from '../poolUrl';
import type { StudentHookPart } from './hook';
import type { WorksheetController } from './worksheetController';

/** What the guide and the typed-values panel (src/app/guide, ./typedPanel.ts) work the page with. */
export type PoolPage = Readonly<{
  worksheet: WorksheetController;
  scene(): PoolScene;
  setScene(next: PoolScene): void;
  readonly loop: Loop;
  /** Overlays chosen by a guide step, over the saved ones (null: the saved ones). */
  setLayers(override: Partial<WorksheetLayers> | null): void;
  /** The guide step shown (null: the guide is closed), written into the address as `guide=`. */
  setGuideStep(id: string | null): void;
  /** Redraws and rewrites the address after a change made from outside. */
  changed(): void;
  canvas: HTMLCanvasElement;
  inset: HTMLCanvasElement;
  /** Gives window.ricochet the "Your code" part: `studentCode`, and `code` in state(). */
  attachStudentCode(part: StudentHookPart): void;
}>;
