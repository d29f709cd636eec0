/**
 * What one Pong step leaves behind in the session: the new state (and the one before it, to
 * draw between steps), the debugger's step traces (the last few of the rally) and the sentences
 * to announce. The same bookkeeping for a step run here and one run by the code worker.
 */
import type { PongEvent, PongState, Side, StepTrace } from '../../sim/pong';
import { eventSentences } from './announcer';
import type { Mode } from './paddleInputs';

export type TickResult = Readonly<{
  events: readonly PongEvent[];
  /** Sentences for the screen reader's live region, in order. */
  announcements: readonly string[];
  /** False when nothing ran (the attract game held still). */
  stepped: boolean;
}>;

/** The part of the session a step writes. */
export type StepRecord = { mode: Mode; game: PongState; prev: PongState; traces: StepTrace[] };

export function recordStep(
  s: StepRecord,
  out: Readonly<{ state: PongState; events: readonly PongEvent[] }>,
  how: Readonly<{ restart: boolean; traceKeep: number; nameOf: (side: Side) => string }>,
): TickResult {
  s.prev = s.game;
  s.game = out.state;
  if (s.game.trace) {
    s.traces.push(s.game.trace);
    if (s.traces.length > how.traceKeep) s.traces.splice(0, s.traces.length - how.traceKeep);
  }
  // A new rally starts with no traces of the last one.
  if (out.events.some((e) => e.type === 'score' || e.type === 'serve')) s.traces = [];
  const announcements: string[] = [];
  if (s.mode !== 'demo') {
    if (how.restart) announcements.push(`New game: first to ${s.game.config.targetScore}.`);
    announcements.push(...eventSentences(out.events, s.mode, how.nameOf));
  }
  return { events: out.events, announcements, stepped: true };
}
