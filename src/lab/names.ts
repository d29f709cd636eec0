/**
 * The lab's names, in one leaf module that imports nothing: the methods it compares (in the order
 * of the tables and charts) and the bounce cap it gives `swept` and `auto`. plans.ts, methods.ts,
 * engines.ts and the page all read them from here, so there is no import cycle between them.
 */

/** Every method, in the order of the tables and charts. */
export const METHOD_NAMES = [
  'discrete',
  'pushout',
  'substep-2',
  'substep-4',
  'substep-8',
  'substep-16',
  'swept',
  'auto',
  'matter-js',
  'matter-js-substep',
  'planck',
  'planck-bullet',
  'rapier',
  'rapier-ccd',
  'box2d',
  'box2d-bullet',
] as const;

/** One of the lab's methods. */
export type MethodName = (typeof METHOD_NAMES)[number];

/** True when `name` is one of METHOD_NAMES. */
export function isMethodName(name: unknown): name is MethodName {
  return typeof name === 'string' && (METHOD_NAMES as readonly string[]).includes(name);
}

/**
 * The engines compiled to WebAssembly, downloaded only when one of their methods is chosen
 * (src/lab/engineLoad.ts): their methods, by engine.
 */
export const ON_DEMAND_ENGINES = {
  rapier: ['rapier', 'rapier-ccd'],
  box2d: ['box2d', 'box2d-bullet'],
} as const satisfies Readonly<Record<string, readonly MethodName[]>>;

/** An engine that loads on demand. */
export type OnDemandEngine = keyof typeof ON_DEMAND_ENGINES;

/** The on-demand engine a method needs, or null (Ricochet's own, matter-js, planck). */
export function onDemandEngineOf(method: MethodName): OnDemandEngine | null {
  for (const [engine, methods] of Object.entries(ON_DEMAND_ENGINES)) {
    if ((methods as readonly string[]).includes(method)) return engine as OnDemandEngine;
  }
  return null;
}

/** The methods that run without an on-demand engine: the lab's default set. */
export const BUILT_IN_METHODS: readonly MethodName[] = METHOD_NAMES.filter(
  (m) => onDemandEngineOf(m) === null,
);

/**
 * The lab's `swept` raises advanceBall's bounce cap from 32 to 256: the cap is a guard against
 * endless loops, and at 2000 radii per step in a 30-radius room a step holds ~70 bounces, so at
 * 32 the ball would stop short and lose time. (A step that still reaches it is reported as
 * `capped`, its own failure kind.)
 */
export const LAB_MAX_BOUNCES = 256;
