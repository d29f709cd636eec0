/**
 * The pool page's saved settings: a schema for src/app/settings.ts (per-field validators, so
 * one bad field falls back alone). URL parameters are never saved through it.
 */
import { ALL_WORKSHEET_LAYERS, type WorksheetLayers } from '../../render/pool/worksheetRender';
import { TIME_SCALES } from '../loop';
import { type Settings, type SettingsSchema, openSettings } from '../settings';
import { type SafeStorage, pageStorage, settingsKey } from '../storage';

export type PoolSettings = {
  muted: boolean;
  layers: WorksheetLayers;
  aim: boolean;
  timeScale: number;
  worksheetMaxSpeed: number;
  /** Projector mode: larger type and controls. */
  projector: boolean;
};

export const POOL_SETTINGS_KEY = settingsKey('pool');

const bool = (raw: unknown): boolean | undefined => (typeof raw === 'boolean' ? raw : undefined);

export const POOL_SETTINGS_SCHEMA: SettingsSchema<PoolSettings> = {
  version: 1,
  defaults: {
    muted: false,
    layers: { ...ALL_WORKSHEET_LAYERS },
    aim: true,
    timeScale: 1,
    worksheetMaxSpeed: 20,
    projector: false,
  },
  fields: {
    muted: bool,
    aim: bool,
    projector: bool,
    timeScale: (raw: unknown) =>
      typeof raw === 'number' && (TIME_SCALES as readonly number[]).includes(raw) ? raw : undefined,
    worksheetMaxSpeed: (raw: unknown) =>
      typeof raw === 'number' && Number.isFinite(raw) && raw >= 5 && raw <= 400 ? raw : undefined,
    layers: (raw: unknown): WorksheetLayers | undefined => {
      if (typeof raw !== 'object' || raw === null) return undefined;
      const r = raw as Record<string, unknown>;
      const out = { ...ALL_WORKSHEET_LAYERS };
      for (const k of Object.keys(out) as Array<keyof WorksheetLayers>) {
        if (typeof r[k] === 'boolean') out[k] = r[k] as boolean;
      }
      return out;
    },
  },
};

/** Opens the pool page's settings (corrupt or newer saved data: defaults and a notice). */
export function openPoolSettings(storage: SafeStorage = pageStorage()): Settings<PoolSettings> {
  return openSettings(storage, 'pool', POOL_SETTINGS_SCHEMA);
}
