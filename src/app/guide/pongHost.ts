/**
 * The guide on the Pong page: Part 1 and Q3 a–c. A step opens the debugger and either starts
 * computer vs computer or loads its "Show me" demo (which pauses on the moment to step through).
 * The page passes the few things it already does for its own buttons (src/app/pages/pong.ts).
 */
import type { BugName } from '../../sim/pong';
import { el } from '../dom';
import type { GuideHost } from './host';
import { type GuideStep, stepHref } from './steps';

export type PongGuideActions = Readonly<{
  /** Starts computer vs computer (the menu's "Watch"). */
  watch(): void;
  /** Opens or closes the debugger (key D) when it is not already so. */
  debug(open: boolean): unknown;
  /** Loads a "Show me" demo and pauses on it. */
  showDemo(name: BugName): unknown;
}>;

/** The physics running: `window.ricochet.state().physics` ('engine' or 'hand-written'). */
function physicsNow(): string {
  const s = window.ricochet?.state() as { physics?: unknown } | undefined;
  return typeof s?.physics === 'string' ? s.physics : 'hand-written';
}

export function pongGuideHost(actions: PongGuideActions): GuideHost {
  // The last step asked for: a step whose physics switch settles after a later step was picked
  // (the engine still loading) sets nothing up.
  let latest = 0;
  return {
    page: 'pong',
    apply(step: GuideStep) {
      const s = step.setup;
      if (s.page !== 'pong') return;
      const asked = ++latest;
      const go = (): void => {
        if (asked !== latest) return;
        actions.debug(s.debug);
        if (s.demo) actions.showDemo(s.demo);
        else actions.watch();
      };
      // The step's physics first (the page's `setPhysics`, when it has one), then its scene.
      const set = (window.ricochet as unknown as { setPhysics?: unknown } | undefined)?.setPhysics;
      // Asked every time, not only when it differs: with `?physics=engine` the engine may still
      // be loading (the page reads hand-written), and only a request cancels that switch.
      if (typeof set === 'function')
        void Promise.resolve((set as (p: string) => unknown)(s.physics)).then(go, go);
      else go();
    },
    release() {
      latest++; // a step of the other page: nothing pending here sets up
    },
    extras(step, into) {
      const s = step.setup;
      if (s.page !== 'pong') return;
      // Shown while the page runs the other physics (it may still be switching): a link that
      // opens the step on the physics it is about.
      const note = el('p', { className: 'guide-elsewhere', attrs: { hidden: '' } }, [
        s.physics === 'engine'
          ? 'This step is about Pong on the engine: '
          : 'This step is about the hand-written physics: ',
        el('a', {
          text: s.physics === 'engine' ? 'open Pong on the engine' : 'open the hand-written Pong',
          attrs: { href: `./${stepHref(step)}` },
        }),
        '.',
      ]);
      into.append(note);
      const sync = (): void => void (note.hidden = physicsNow() === s.physics);
      sync();
      const timer = setInterval(() => (note.isConnected ? sync() : clearInterval(timer)), 500);
    },
  };
}
