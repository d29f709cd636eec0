/**
 * pool.html: wiring only. The worksheet scene (src/sim/worksheet) and the table (src/sim/pool)
 * hold the rules; src/app/pool builds the page from its parts (scene controllers, loops, pointer
 * gestures, panels, links) in an order where nothing can reach a part not built yet.
 */
import { byId, revealBuilt } from '../dom';
import { installGlobalErrorHandler } from '../notice';
import { parseWorksheetUrl } from '../poolUrl';
import { startPoolPage } from '../pool/page';
import { attachPoolStudentCode } from '../pool/studentCode';
import { offerOffline } from '../offline';
import { mountGuideOnDemand } from '../guide/onDemand';
import { mountTypedPanel } from '../pool/typedPanel';
import { placeUnderScene } from '../pool/underScene';
import { attachPrintTitle } from '../pool/printTitle';

offerOffline();
// Read before the page writes its scene into the address (history.replaceState).
const search = location.search;

installGlobalErrorHandler();
// On a 4:3 projector the room under the scene takes the inset (or, on the full table, the
// Contacts log); on wide screens they stay in the side column (src/app/pool/underScene.ts).
// Placed before the page sizes its canvases.
placeUnderScene({
  stage: byId('stage'),
  under: byId('pool-main'),
  inset: byId('inset-stage'),
  insetAfter: byId('guide-host'),
  log: byId('log-panel'),
  logAfter: byId('gui'),
});

const pool = startPoolPage(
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
  parseWorksheetUrl(search),
);

// Student code: the "Your code" box under the scene, loaded on demand; "Use my code"
// plays the worksheet scene on the student's functions (src/app/pool/studentCode.ts).
const main = document.querySelector('main');
const studentCode = main
  ? attachPoolStudentCode({
      worksheet: pool.worksheet,
      after: main,
      pause: () => window.ricochet?.pause(),
      redraw: () => pool.loop.wake(),
      scene: () => pool.scene(),
      stage: document.getElementById('stage'),
    })
  : null;
if (studentCode) pool.attachStudentCode(studentCode);

// The printed page's heading: the scene, the guide step and the address that reopens them.
attachPrintTitle({
  title: byId('print-title'),
  link: byId('print-link'),
  what: () => {
    const step = (
      window.ricochet as unknown as { guide?: { step(): string | null } }
    ).guide?.step();
    const scene = pool.scene() === 'worksheet' ? 'the worksheet wall' : 'the full table';
    return step ? `${scene}, guide step ${step}` : scene;
  },
});

// Type the numbers, save a PNG, print, under the live numbers.
mountTypedPanel(byId('typed-host'), pool);
// The Worksheet guide (src/app/guide): Q4 and Q5 here; `?guide=STEP` opens a step.
// Fetched on demand (src/app/guide/onDemand.ts): on Open, or at once for `?guide=`. The status
// line and the side column are shown once they are built and the guide is in its place
// (pool.html marks them `data-building`), so nothing in them moves while the page is built.
void mountGuideOnDemand(
  byId('guide-host'),
  async () => {
    try {
      const [mount, { poolGuideHost }] = await Promise.all([
        import('../guide/mount'),
        import('../guide/poolHost'),
      ]);
      return [mount, poolGuideHost(pool)] as const;
    } catch (e) {
      pool.setGuideStep(null); // not shown, so not in the address (the notice says why)
      throw e;
    }
  },
  search,
).finally(() => revealBuilt());
