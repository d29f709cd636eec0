/**
 * The Pong page's debugger column: the panel (the classic-bug switches, "Show me", stepping and
 * slow motion, the live numbers) and the physics switch (the engine loads on demand,
 * ./physics.ts). Both follow the flow through its listener lists.
 */
import { NO_BUGS } from '../../sim/pong';
import { byId } from '../dom';
import { createDebugPanel } from './debugPanel';
import type { PongBase } from './pageBase';
import type { PongFlow } from './pageFlow';
import { type PhysicsSwitch, attachPhysicsSwitch, demoNote, physicsSentence } from './physics';

/** How often the live numbers are rewritten while the game runs (every frame when paused). */
const NUMBERS_EVERY_MS = 100;

export function attachPongDebugger(b: PongBase, flow: PongFlow): PhysicsSwitch {
  const { session, announcer } = b;
  const { loop } = flow;
  const panel = createDebugPanel(
    {
      guiHost: byId('gui'),
      bugList: byId('bug-list'),
      model: byId('model'),
      numbers: byId('numbers'),
    },
    {
      setBugs: (bugs) => {
        session.setBugs(bugs);
        flow.syncDebug();
      },
      showDemo: (name) => announcer.say(flow.showDemo(name)),
      showEngineDemo: (name) => {
        loop.pause('step');
        void physics.showDemo(name).then((text) => {
          flow.syncDebug();
          flow.syncScreens();
          announcer.say(text);
        });
      },
      fastBall: () => session.fastBall(),
      allOff: () => {
        session.setBugs(NO_BUGS);
        flow.syncDebug();
      },
      step: () => loop.step(1),
      setTimeScale: (v) => {
        loop.timeScale = v;
      },
    },
  );
  const physics = attachPhysicsSwitch({
    session,
    select: byId<HTMLSelectElement>('physics'),
    note: byId('physics-note'),
    notice: b.warn,
    changed: (p) => {
      announcer.say(physicsSentence(p));
      flow.syncDebug();
    },
  });
  flow.onDebugSync(() => {
    physics.sync();
    if (flow.debugOpen) {
      panel.sync(session.game, session.bugs, demoNote(session.demo), loop.paused, session.physics);
    }
  });
  let lastNumbers = 0;
  flow.onFrame((paused) => {
    const now = performance.now();
    if (flow.debugOpen && (now - lastNumbers > NUMBERS_EVERY_MS || paused)) {
      lastNumbers = now;
      panel.numbers(session.game, session.bugs, paused);
    }
  });
  return physics;
}
