/**
 * pool.html: wiring only. The worksheet scene (src/sim/worksheet) and the table (src/sim/pool)
 * hold the rules; src/app/pool builds the page from its parts (scene controllers, loops, pointer
 * gestures, panels, links) in an order where nothing can reach a part not built yet.
 */
import { byId } from '../dom';
import { installGlobalErrorHandler } from '../notice';
import { parseWorksheetUrl } from '../poolUrl';
import { startPoolPage } from '../pool/page';

installGlobalErrorHandler();

startPoolPage(
  document,
  {
    canvas: byId<HTMLCanvasElement>('canvas'),
    stage: byId('stage'),
    inset: byId<HTMLCanvasElement>('inset'),
    insetStage: byId('inset-stage'),
    gui: byId('gui'),
    behind: byId('behind'),
    tabs: {
      worksheet: byId<HTMLButtonElement>('tab-worksheet'),
      pool: byId<HTMLButtonElement>('tab-pool'),
    },
    projector: byId<HTMLButtonElement>('projector'),
    fullscreen: byId<HTMLButtonElement>('fullscreen'),
    side: {
      status: byId('status'),
      numbers: byId('numbers'),
      log: byId('log'),
      model: byId('model'),
      help: byId('help'),
    },
  },
  parseWorksheetUrl(location.search),
);
