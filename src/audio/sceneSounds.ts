/**
 * Scene events → sounds. Pure mappings (no audio calls) so they are unit-tested; the page passes
 * the cues to `playCues(bank, cues)`. Scenes never call audio: the page feeds their events here.
 */
import type { PongEvent } from '../sim/pong';
import type { PoolEvent } from '../sim/pool';
import type { WorksheetEvent } from '../sim/worksheet';
import {
  impactToPlayOptions,
  panForPosition,
  type PlayOptions,
  type SoundBank,
  type SoundName,
} from './soundBank';

/** One sound to play, with its options. */
export type SoundCue = Readonly<{ name: SoundName; options: PlayOptions }>;

/** What Pong's cues depend on: the field's width (centred on x = 0) and the speed cap. */
export type PongSoundField = Readonly<{ width: number; maxSpeed: number }>;

/** The Pong sound for an event, or null for events that make none (serve). */
export function pongEventSound(event: PongEvent, field: PongSoundField): SoundCue | null {
  const half = field.width / 2;
  switch (event.type) {
    case 'paddle':
    case 'wall':
      return {
        name: event.type,
        options: {
          ...impactToPlayOptions(event.speed, field.maxSpeed),
          pan: panForPosition(event.point.x, -half, half),
        },
      };
    case 'score':
      // Heard on the side that won the point.
      return { name: 'score', options: { pan: event.side === 'left' ? -0.4 : 0.4 } };
    case 'win':
      return { name: 'win', options: {} };
    default:
      return null;
  }
}

/** What pool's cues depend on: the table's x range, the speed that sounds loudest, a floor. */
export type PoolSoundTable = Readonly<{
  minX: number;
  maxX: number;
  refSpeed: number; // an impact this fast (m/s) plays at full volume, e.g. 6
  minSpeed?: number; // contacts slower than this are silent (resting balls); default refSpeed / 40
}>;

/** The pool sound for an event, or null (settled, refused, soft resting contacts, ...). */
export function poolEventSound(event: PoolEvent, table: PoolSoundTable): SoundCue | null {
  const minSpeed = table.minSpeed ?? table.refSpeed / 40;
  switch (event.type) {
    case 'contact': {
      if (!(Math.abs(event.speedIn) >= minSpeed)) return null; // also drops NaN
      return {
        name: event.kind === 'ball' ? 'ball' : 'cushion',
        options: {
          ...impactToPlayOptions(event.speedIn, table.refSpeed),
          pan: panForPosition(event.point.x, table.minX, table.maxX),
        },
      };
    }
    case 'shot':
      return {
        name: 'cue',
        options: impactToPlayOptions(
          Math.hypot(event.velocity.x, event.velocity.y),
          table.refSpeed,
        ),
      };
    case 'pocket':
      return { name: 'pocket', options: {} };
    default:
      return null;
  }
}

/** The worksheet scene's sounds depend on its table's x range (the pan) only. */
export type WorksheetSoundTable = Readonly<{ minX: number; maxX: number }>;

/** A worksheet impact this fast (world units / s) plays at full volume: the cue's default cap. */
const WORKSHEET_REF_SPEED = 20;

/** The worksheet sound for an event: the cue for a shot, the cushion for a contact, else null. */
export function worksheetEventSound(
  event: WorksheetEvent,
  table: WorksheetSoundTable,
): SoundCue | null {
  if (event.type === 'shot') {
    const speed = Math.hypot(event.velocity.x, event.velocity.y);
    return { name: 'cue', options: impactToPlayOptions(speed, WORKSHEET_REF_SPEED) };
  }
  if (event.type !== 'contact') return null;
  return {
    name: 'cushion',
    options: {
      ...impactToPlayOptions(event.speedIn, WORKSHEET_REF_SPEED),
      pan: panForPosition(event.point.x, table.minX, table.maxX),
    },
  };
}

/**
 * Plays at most `limit` cues (loudest first), so a break's dozens of contacts in one frame do
 * not pile up into noise. Nulls are skipped.
 */
export function playCues(bank: SoundBank, cues: readonly (SoundCue | null)[], limit = 4): void {
  const real = cues.filter((c): c is SoundCue => c !== null);
  const chosen =
    real.length <= limit
      ? real
      : [...real].sort((a, b) => (b.options.volume ?? 1) - (a.options.volume ?? 1)).slice(0, limit);
  for (const cue of chosen) bank.play(cue.name, cue.options);
}
