/**
 * "Use my code" in the "Your code" panel: the scene plays on the student's checked functions,
 * or on the built-in code, and says which. Tabs not checked yet (or edited since) are checked
 * first, so the scene plays what was judged; a tab whose code did not load is not played (the
 * built-in answer stands in for it); code from a link plays only after Run. When the student's
 * code stops the game (a fault) or the watchdog stops it, the built-in code takes over and the
 * panel says why.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import type { Fault } from '../../student/protocol';
import { el } from '../dom';
import type { Checks } from './panelChecks';
import type { StudentHost } from './panelTypes';
import { faultText } from './playSwitch';
import type { CodeRunner } from './runner';

export type PlayHost = Readonly<{
  host: StudentHost;
  checks: Checks;
  runner: CodeRunner;
  /** The tabs showing code from a link that has not run yet. */
  fromLink: ReadonlySet<Exercise>;
  say(text: string): void;
  warn(text: string, actions?: HTMLElement[]): void;
  select(ex: Exercise): void;
  /** The switch shows whether the student's code plays. */
  synced(mine: boolean): void;
}>;

export type Play = Readonly<{
  /** The exercises whose code plays the scene now, or null (the built-in code). */
  inUse(): readonly Exercise[] | null;
  use(on: boolean): Promise<void>;
  fallBack(reason: string): Promise<void>;
  fault(f: Fault): void;
}>;

export function createPlay(p: PlayHost): Play {
  const { host, checks } = p;
  let using: readonly Exercise[] | null = null;
  const builtIn = (text: string): void => {
    using = null;
    p.synced(false);
    host.onUse(null);
    p.say(text);
  };
  async function use(on: boolean): Promise<void> {
    if (on && host.canPlay === false) {
      p.say(
        'This scene cannot be played on your code yet: the checks run, the built-in code plays.',
      );
      return;
    }
    if (!on) return builtIn('The built-in code runs the scene.');
    if (p.fromLink.size > 0) {
      p.say('The code from the link has not run yet: press Run first, then Use my code.');
      return;
    }
    const stale = host.exercises.filter((ex) => !checks.upToDate(ex));
    if (stale.length > 0) {
      const wasUsing = using !== null;
      await checks.run(stale);
      if (wasUsing) return; // the Run played the new code already
    }
    const ready = host.exercises.filter((ex) => checks.programs.get(ex));
    const problems =
      ready.length > 0 ? await p.runner.load(ready.map((ex) => checks.programs.get(ex)!)) : {};
    const inUse = ready.filter((ex) => problems[ex] === undefined);
    if (inUse.length === 0)
      return builtIn(
        'None of your functions could be loaded, so the built-in code runs the scene.',
      );
    using = inUse;
    p.synced(true);
    host.onUse({ exercises: inUse, runner: p.runner });
    p.say(`Playing with your ${inUse.map((ex) => EXERCISE_INFO[ex].fn).join(', ')}.`);
  }
  return {
    inUse: () => using,
    use,
    /** The watchdog stopped the student's code mid-play: the built-in code plays, and why. */
    async fallBack(reason) {
      await use(false);
      p.warn(
        `${reason} The built-in code plays the scene now. Fix your code, press Run, then Use my code.`,
      );
    },
    fault(f) {
      const text = faultText(f, checks.programs.get(f.exercise));
      host.pause(text);
      const button = el('button', { className: 'button primary', text: 'Use the built-in code' });
      button.addEventListener('click', () => void use(false));
      p.warn(`Your code stopped the game. ${text}`, [button]);
      p.select(f.exercise);
    },
  };
}
