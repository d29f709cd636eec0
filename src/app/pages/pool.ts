/**
 * pool.html: wiring only. The worksheet scene (src/sim/worksheet) and the table (src/sim/pool)
 * hold the rules; src/app/pool builds the page from its parts (scene controllers, loops, pointer
 * gestures, panels, links) in an order where nothing can reach a part not built yet.
 */
import { byId } from '../dom';
import { installGlobalErrorHandler } from '../notice';
import { parseWorksheetUrl } from '../poolUrl';
import { startPoolPage } from '../pool/page';
import { attachPoolStudentCode } from '../pool/studentCode';
import { offerOffline } from '../offline';

offerOffline();

installGlobalErrorHandler();

const page = startPoolPage(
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
      note: byId('numbers-note'),
      log: byId('log'),
      model: byId('model'),
      help: byId('help'),
    },
  },
  parseWorksheetUrl(location.search),
);

// Student code (issue 11): the "Your code" box under the scene, loaded on demand; "Use my code"
// plays the worksheet scene on the student's functions (src/app/pool/studentCode.ts).
const main = document.querySelector('main');
const studentCode = main
  ? attachPoolStudentCode({
      worksheet: page.worksheet,
      after: main,
      pause: () => window.ricochet?.pause(),
      scene: () => window.ricochet?.scene ?? '',
    })
  : null;
if (window.ricochet && studentCode) {
  const hook = window.ricochet as unknown as Record<string, unknown>;
  const state = window.ricochet.state.bind(window.ricochet);
  hook.studentCode = studentCode.automation;
  hook.state = () => ({ ...(state() as object), code: studentCode.inUse() });
}
