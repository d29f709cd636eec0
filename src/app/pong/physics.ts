/**
 * The physics switch: "hand-written" or "engine (Box2D)", the full name beside it. The engine's code
 * (src/sim/pong/engine.ts, which imports planck) is loaded on demand with a dynamic import the
 * first time it is wanted, so Pong's default download does not grow (tests/e2e/weight.test.ts).
 * If it cannot load, the page says so and stays hand-written (never a dead game).
 */
import { type BallMover, ENGINE_DEMO_INFO, type EngineDemoName, engineDemo } from '../../sim/pong';
import type { EnginePongOptions } from '../../sim/pong/engine';
import type { Physics, PongSession } from './session';

type EngineModule = typeof import('../../sim/pong/engine');

let loading: Promise<EngineModule> | null = null;

/** The engine module, loaded once (a failed load may be tried again). */
export function loadEngine(): Promise<EngineModule> {
  loading ??= import('../../sim/pong/engine').catch((e: unknown) => {
    loading = null;
    throw e;
  });
  return loading;
}

/** A fresh engine world's BallMover with `options`. */
export async function engineMover(options: EnginePongOptions = {}): Promise<BallMover> {
  const mod = await loadEngine();
  return mod.createEnginePong(options).move;
}

export type PhysicsSwitch = Readonly<{
  /** Switches the session (async: the engine may need loading). Resolves to what is in force. */
  set(physics: Physics): Promise<Physics>;
  /** Loads an engine "Show me" moment into the session; resolves to the sentence to announce. */
  showDemo(name: EngineDemoName): Promise<string>;
  /** Shows the session's physics on the control (after a demo, a bug switch, …). */
  sync(): void;
}>;

export type PhysicsHooks = Readonly<{
  session: PongSession;
  select: HTMLSelectElement;
  /** Where the full name of the physics in force is written (beside the select). */
  note?: HTMLElement;
  /** A problem to tell the player (the engine did not load). */
  notice(text: string): void;
  /** After each change of physics. */
  changed(physics: Physics): void;
}>;

/**
 * The full name of each physics, shown beside the select (its options are short, so they read
 * whole in a phone's header: "engine (Box2D)").
 */
export const PHYSICS_NOTE: Readonly<Record<Physics, string>> = {
  'hand-written': 'the worksheet’s maths, Part 2',
  engine: 'Box2D via planck.js, Part 1',
};

/** Wires the switch (a <select> of 'hand-written' / 'engine') to the session. */
export function attachPhysicsSwitch(h: PhysicsHooks): PhysicsSwitch {
  /** The latest request, and the request whose outcome is in force (they differ mid-load). */
  let want = 0;
  let settled = 0;
  const sync = (): void => {
    h.select.value = h.session.physics;
    h.select.disabled = false;
    if (h.note) h.note.textContent = PHYSICS_NOTE[h.session.physics];
  };
  const set = async (physics: Physics): Promise<Physics> => {
    // Asking for the physics in force, with no switch under way, changes nothing (the guide asks
    // for its step's physics every time, so this must not reset or announce anything).
    if (physics === h.session.physics && settled === want) return physics;
    const ticket = ++want;
    if (physics === 'hand-written') {
      h.session.setPhysics(null);
    } else {
      h.select.disabled = true;
      try {
        const mover = await engineMover();
        // A later choice wins over a load that finished after it: `?guide=q3c&physics=engine`
        // asked for hand-written while the engine was loading, and the load then switched the
        // page to the engine under a hand-written step (regression test: pong-engine.test.ts).
        if (ticket !== want) return h.session.physics;
        h.session.setPhysics(mover);
      } catch (e) {
        if (ticket !== want) return h.session.physics;
        h.notice(
          `The physics engine (planck.js) could not load (${e instanceof Error ? e.message : String(e)}); Pong stays on the hand-written physics.`,
        );
        h.session.setPhysics(null);
      }
    }
    settled = ticket;
    sync();
    // The address reproduces the choice (a copied link opens the same physics).
    history.replaceState(history.state, '', addressWithPhysics(location.href, h.session.physics));
    h.changed(h.session.physics);
    return h.session.physics;
  };
  h.select.addEventListener('change', () => {
    void set(h.select.value === 'engine' ? 'engine' : 'hand-written');
  });
  return {
    set,
    async showDemo(name) {
      const d = engineDemo(name, h.session.game.config);
      let mover: BallMover | null = null;
      try {
        mover = await engineMover(d.engine);
      } catch (e) {
        h.notice(
          `The physics engine (planck.js) could not load (${e instanceof Error ? e.message : String(e)}); the demo runs on the hand-written physics, which does not show it.`,
        );
      }
      const text = h.session.showEngineDemo(d, mover);
      sync();
      return `${text} Why: ${ENGINE_DEMO_INFO[name].why}`;
    },
    sync,
  };
}

/** The address with `physics` recorded (hand-written is the default, so it drops the parameter). */
export function addressWithPhysics(href: string, physics: Physics): string {
  const url = new URL(href);
  if (physics === 'engine') url.searchParams.set('physics', 'engine');
  else url.searchParams.delete('physics');
  return url.toString();
}

/** What the screen reader hears after a switch. */
export function physicsSentence(physics: Physics): string {
  return `Physics: ${physics === 'engine' ? 'engine, Box2D via planck.js' : 'hand-written'}`;
}

/** The "What goes wrong" note for a demo: an engine demo's why, then what to watch. */
export function demoNote(demo: Readonly<{ name: string; watch: string }> | null): string | null {
  if (demo === null) return null;
  const info = (ENGINE_DEMO_INFO as Readonly<Record<string, { label: string; why: string }>>)[
    demo.name
  ];
  return info ? `${info.label}: ${info.why} ${demo.watch}` : demo.watch;
}
