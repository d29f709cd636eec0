/**
 * The Pong page's first parts, none of which calls the loop: the saved settings and the address
 * (this visit only; never saved), the input kind, the session (the game, ./session.ts), the
 * screens, the announcer, the sound, the canvas and how the field fits it, the keys and drags.
 */
import { createCrispCanvas } from '../../render/canvas';
import { type PongView, pongView } from '../../render/pong/pongView';
import { byId } from '../dom';
import { createKeyboard } from '../input';
import { attachLiveDescription } from '../liveDescription';
import { showNotice } from '../notice';
import { watchReducedMotion } from '../reducedMotion';
import { pageStorage } from '../storage';
import { createAnnouncer } from './announcer';
import { attachPaddleDrags } from './drags';
import {
  type PongSettings,
  effectiveSettings,
  openPongSettings,
  readPongParams,
} from './pageConfig';
import { createScreens } from './screens';
import { createPongSession } from './session';
import { createSoundControls } from './soundControls';

export type PongBase = ReturnType<typeof openPongBase>;

export function openPongBase(doc: Document, search: string) {
  const settings = openPongSettings(pageStorage());
  if (settings.notice) showNotice(settings.notice, { kind: 'warning' });
  const params = readPongParams(search, settings.value);
  if (params.notice) showNotice(params.notice, { kind: 'warning' });
  const visit = effectiveSettings(settings.value, params);
  /** Saves a choice; a storage problem it meets is shown once. */
  const save = (patch: Partial<PongSettings>): void => {
    const before = settings.notice;
    settings.update(patch);
    if (settings.notice && settings.notice !== before) {
      showNotice(settings.notice, { kind: 'warning' });
    }
  };
  // Touch devices get touch hints, not key hints.
  const touch = matchMedia('(pointer: coarse)').matches && !matchMedia('(pointer: fine)').matches;
  doc.documentElement.dataset.input = touch ? 'touch' : 'keys';
  const motion = { reduced: false };
  watchReducedMotion((reduce) => {
    motion.reduced = reduce;
  });

  const session = createPongSession({
    seed: params.seed ?? Math.floor(Date.now() % 1_000_000),
    target: visit.target,
    difficulty: visit.difficulty,
    traceKeep: 30,
  });
  const screens = createScreens(doc);
  const canvas = byId<HTMLCanvasElement>('canvas', doc);
  const crisp = createCrispCanvas(canvas, { container: byId('stage', doc) });
  // Room under the field for the pause bar, used only when the stage has spare height: a paused
  // rally's lower wall is then not under the bar.
  const view = (): PongView =>
    pongView(session.game.config, crisp.size, 12, true, screens.barRoom());
  return {
    params,
    visit,
    settings,
    save,
    warn: (text: string): void => void showNotice(text, { kind: 'warning' }),
    touch,
    motion: motion as Readonly<typeof motion>,
    session,
    screens,
    announcer: createAnnouncer(byId('announce', doc)),
    sound: createSoundControls(settings.value, (choice) => save(choice)),
    canvas,
    crisp,
    live: attachLiveDescription(canvas),
    view,
    keyboard: createKeyboard(doc, { preventDefault: ['ArrowUp', 'ArrowDown', 'Space'] }, window),
    drags: attachPaddleDrags(canvas, {
      screen: () => session.screen,
      mode: () => session.mode,
      toWorld: (p) => view().screenToWorld(p),
      onPress: () => canvas.focus({ preventScroll: true }),
    }),
  };
}
