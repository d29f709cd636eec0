/** A moving ball and the four collision methods every stepping function offers. */
import type { Vec2 } from './vec2';

/** A moving ball: centre position, velocity (world units per second) and radius. */
export type Ball = Readonly<{ position: Vec2; velocity: Vec2; radius: number }>;
/** The four collision methods (see advanceBall). */
export type Method = 'discrete' | 'pushout' | 'substep' | 'swept';
/** Every method, in order from cheapest and least safe to continuous. */
export const METHODS: readonly Method[] = ['discrete', 'pushout', 'substep', 'swept'];
/** Default number of sub-steps for 'substep'. */
export const DEFAULT_SUBSTEPS = 4;
