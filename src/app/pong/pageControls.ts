/**
 * The Pong page's buttons and keys: the menu's and the win screen's buttons, pause, step, the
 * debugger, sound and the projector. Keys are heard at the document, in the capture phase (as
 * createKeyboard does: lil-gui stops key events from bubbling out of its panel); a focused
 * control keeps the keys it uses (src/app/input.ts).
 */
import { byId } from '../dom';
import { keyBelongsToControl } from '../input';
import { attachMenuChoices } from './menuChoices';
import type { PongBase } from './pageBase';
import type { PongFlow } from './pageFlow';
import { attachProjectorButton } from './projector';

export function attachPongControls(doc: Document, b: PongBase, flow: PongFlow): void {
  const { session, loop } = { session: b.session, loop: flow.loop };
  const focusField = () => b.canvas.focus({ preventScroll: true });
  attachMenuChoices(session, b.save);
  byId('start-1p').addEventListener('click', () => flow.start('1p'));
  byId('start-2p').addEventListener('click', () => flow.start('2p'));
  byId('start-watch').addEventListener('click', () => flow.start('watch'));
  byId('again').addEventListener('click', () => {
    session.requestRestart();
    if (loop.paused) loop.resume();
    focusField();
  });
  byId('to-menu').addEventListener('click', flow.toMenu);
  byId('paused-menu').addEventListener('click', flow.toMenu);
  byId('resume').addEventListener('click', () => {
    loop.resume();
    focusField();
  });
  byId('step').addEventListener('click', () => loop.step(1));
  byId('btn-pause').addEventListener('click', flow.togglePause);
  byId('btn-debug').addEventListener('click', flow.toggleDebug);
  attachProjectorButton(byId<HTMLButtonElement>('btn-projector'));
  byId('btn-mute').addEventListener('click', () => {
    // soundControls toggled it; keep the announcement in one place.
    b.announcer.say(b.sound.bank.muted ? 'Sound muted' : 'Sound on');
  });
  doc.addEventListener(
    'keydown',
    (e) => {
      if (e.repeat || keyBelongsToControl(e.target, e.code)) return;
      switch (e.code) {
        case 'KeyP':
        case 'Escape':
          flow.togglePause();
          break;
        case 'KeyD':
          flow.toggleDebug();
          break;
        case 'KeyM':
          b.announcer.say(b.sound.toggleMute() ? 'Sound muted' : 'Sound on');
          break;
        case 'Period':
          if (session.screen === 'game') loop.step(1);
          break;
        case 'Enter':
        case 'Space':
          if (session.screen === 'game' && session.game.phase === 'win') {
            e.preventDefault();
            session.requestRestart();
          }
          break;
      }
    },
    true,
  );
}
