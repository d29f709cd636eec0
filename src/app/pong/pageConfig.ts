/**
 * Pong's saved settings and its address's parameters, kept apart: the settings are what the
 * player chose (saved with src/app/settings.ts), the parameters change this visit only and are
 * never saved.
 *
 * URL parameters: seed (whole number), debug (true/false), target (1–99), difficulty (a level),
 * physics (`hand-written` or `engine`: Box2D via planck.js; a bad value keeps hand-written).
 */
import { DIFFICULTIES, type Difficulty } from '../../sim/pong';
import { ParamReader } from '../params';
import { type Settings, field, openSettings } from '../settings';
import type { SafeStorage } from '../storage';
import type { Physics } from './session';

/** The physics a Pong address may ask for (`?physics=`). */
export const PHYSICS: readonly Physics[] = ['hand-written', 'engine'];

export type PongSettings = {
  muted: boolean;
  volume: number;
  music: boolean;
  difficulty: Difficulty;
  target: number;
  debug: boolean;
};

/** The scores the menu offers (a URL may ask for any whole number from 1 to 99). */
export const TARGETS: readonly number[] = [3, 5, 7, 11, 21];

export const PONG_SETTINGS = {
  version: 1,
  defaults: {
    muted: false,
    volume: 0.8,
    music: true,
    difficulty: 'medium',
    target: 11,
    debug: false,
  } as PongSettings,
  fields: {
    muted: field.boolean,
    volume: field.number(0, 1),
    music: field.boolean,
    difficulty: field.oneOf(DIFFICULTIES),
    target: field.oneOf(TARGETS),
    debug: field.boolean,
  },
};

export function openPongSettings(storage: SafeStorage): Settings<PongSettings> {
  return openSettings(storage, 'pong', PONG_SETTINGS);
}

export type PongParams = Readonly<{
  seed: number | null;
  /** Overrides for this visit; undefined when the address does not set them. */
  debug?: boolean;
  target?: number;
  difficulty?: Difficulty;
  /** The physics for this visit ('hand-written' unless the address asks for the engine). */
  physics: Physics;
  /** One notice text for every problem with the address, or null. */
  notice: string | null;
}>;

/**
 * Reads pong.html's parameters; a bad one is ignored (the saved choice stays) with a reason in
 * `notice`.
 */
export function readPongParams(search: string, saved: PongSettings): PongParams {
  const p = new ParamReader(search);
  const seed = p.has('seed') ? p.number('seed', 1, { min: 0, max: 2 ** 31, integer: true }) : null;
  const out: {
    seed: number | null;
    debug?: boolean;
    target?: number;
    difficulty?: Difficulty;
    physics: Physics;
    notice: string | null;
  } = { seed, physics: p.oneOf('physics', PHYSICS, 'hand-written'), notice: null };
  // Each reader records a problem and returns the saved value when the text is bad; only a
  // good value becomes an override.
  const before = (): number => p.problems.length;
  let n = before();
  const debug = p.has('debug') ? p.boolean('debug', saved.debug) : undefined;
  if (debug !== undefined && before() === n) out.debug = debug;
  n = before();
  const target = p.has('target')
    ? p.number('target', saved.target, { min: 1, max: 99, integer: true })
    : undefined;
  if (target !== undefined && before() === n) out.target = target;
  n = before();
  const level = p.has('difficulty')
    ? p.oneOf('difficulty', DIFFICULTIES, saved.difficulty)
    : undefined;
  if (level !== undefined && before() === n) out.difficulty = level;
  p.has('guide'); // read by src/app/guide/url.ts
  p.reportUnknown();
  out.notice = p.summary();
  return out;
}

/** The settings in force this visit: the saved ones with the address's overrides on top. */
export function effectiveSettings(saved: PongSettings, params: PongParams): PongSettings {
  return {
    ...saved,
    ...(params.debug !== undefined ? { debug: params.debug } : {}),
    ...(params.target !== undefined ? { target: params.target } : {}),
    ...(params.difficulty !== undefined ? { difficulty: params.difficulty } : {}),
  };
}
