/**
 * What the debugger remembers of a scene's events: the balls' trails, the contact marks that fade
 * out, and the contact log. No DOM and no clock of its own: the controllers feed it events and
 * positions, the side panel and the renderer read it; unit tests drive it directly.
 */
import type { Vec2 } from '../../physics';
import type { PoolEvent } from '../../sim/pool';
import type { WorksheetEvent } from '../../sim/worksheet';
import { fmt, fmtVec } from '../../render/overlays/draw';

export type LogLine = Readonly<{ text: string; energy: boolean }>;
export type ContactRecord = Readonly<{ point: Vec2; normal: Vec2; time: number }>;

export type HistoryLimits = Readonly<{ trailPoints: number; logLines: number; marks: number }>;

export class History {
  readonly trails = new Map<number, Vec2[]>();
  marks: ContactRecord[] = [];
  log: LogLine[] = [];
  /** Bumped whenever the log changes, so the panel redraws it only then. */
  logVersion = 0;
  /** Object balls potted since the last shot (the table's settle line reports it). */
  pottedThisShot = 0;

  constructor(readonly limits: HistoryLimits) {}

  /** Adds `p` to ball `id`'s trail (repeats of the last point are skipped). */
  trail(id: number, p: Vec2): void {
    let t = this.trails.get(id);
    if (!t) {
      t = [];
      this.trails.set(id, t);
    }
    const last = t[t.length - 1];
    if (last && last.x === p.x && last.y === p.y) return;
    t.push(p);
    if (t.length > this.limits.trailPoints) t.splice(0, t.length - this.limits.trailPoints);
  }

  contact(point: Vec2, normal: Vec2, time: number): void {
    this.marks.push({ point, normal, time });
    if (this.marks.length > this.limits.marks)
      this.marks.splice(0, this.marks.length - this.limits.marks);
  }

  write(text: string, energy = false): void {
    this.log.push({ text, energy });
    if (this.log.length > this.limits.logLines)
      this.log.splice(0, this.log.length - this.limits.logLines);
    this.logVersion++;
  }

  clearTrails(): void {
    this.trails.clear();
  }

  /** Forgets everything (a scene switch or a new rack). */
  clear(): void {
    this.trails.clear();
    this.marks = [];
    this.log = [];
    this.pottedThisShot = 0;
    this.logVersion++;
  }

  /** True when every contact mark's age (fading's) is 1 or more: none is drawn. */
  faded(now: number, life: number): boolean {
    return this.marks.every((m) => markAge(m.time, now, life) >= 1);
  }

  /** The contact marks with their age as a fraction of `life` seconds of scene time. */
  fading(now: number, life: number): Array<{ point: Vec2; normal: Vec2; age: number }> {
    return this.marks.map((m) => ({
      point: m.point,
      normal: m.normal,
      age: markAge(m.time, now, life),
    }));
  }
}

/** A contact mark's age at scene time `now`, as a fraction of `life` seconds (0 when new). */
const markAge = (time: number, now: number, life: number): number => Math.max(0, now - time) / life;

const energyNote = (adds: boolean): string => (adds ? ' · ⚠ adds energy' : '');

/** The worksheet's events into `h`. Returns the reasons of refused actions (for a notice). */
export function recordWorksheetEvents(h: History, events: readonly WorksheetEvent[]): string[] {
  const refused: string[] = [];
  for (const e of events) {
    if (e.type === 'contact') {
      h.contact(e.point, e.normal, e.time);
      h.write(
        `t ${fmt(e.time, 3)} s · wall ${e.wallIndex} · n ${fmtVec(e.normal)} · in ${fmt(e.speedIn)} → out ${fmt(e.speedOut)} · e ${fmt(e.restitution)}${energyNote(e.addsEnergy)}`,
        e.addsEnergy,
      );
    } else if (e.type === 'reset') {
      h.clearTrails();
      h.write(e.reason);
    } else if (e.type === 'shot') {
      h.clearTrails();
    } else if (e.type === 'refused') {
      refused.push(e.reason);
    }
  }
  return refused;
}

/**
 * The table's events into `h`. The settle line counts the object balls potted since the shot
 * from the pocket events themselves: it once said "potted 0 this shot" after a break that potted
 * two balls, because only the settling step's pockets were counted.
 */
export function recordPoolEvents(
  h: History,
  events: readonly PoolEvent[],
  names: Readonly<{ pocket(index: number): string; method: string }>,
): string[] {
  const refused: string[] = [];
  for (const e of events) {
    if (e.type === 'contact') {
      h.contact(e.point, e.normal, e.time);
      const other = e.kind === 'ball' ? `ball ${e.b}` : `cushion ${e.b}`;
      h.write(
        `t ${fmt(e.time, 3)} s · ball ${e.a}–${other} · n ${fmtVec(e.normal)} · in ${fmt(e.speedIn)} → out ${fmt(e.speedOut)} · e ${fmt(e.restitution)}${energyNote(e.addsEnergy)}`,
        e.addsEnergy,
      );
    } else if (e.type === 'shot') {
      h.pottedThisShot = 0;
      h.clearTrails();
    } else if (e.type === 'pocket') {
      if (e.id !== 0) h.pottedThisShot++;
      h.write(`t ${fmt(e.time, 3)} s · ball ${e.id} potted (${names.pocket(e.pocket)})`);
      h.trails.delete(e.id);
    } else if (e.type === 'escape') {
      h.write(
        `t ${fmt(e.time, 3)} s · ball ${e.id} ESCAPED through a cushion (${names.method})`,
        true,
      );
    } else if (e.type === 'settled') {
      h.write(
        e.scratch
          ? `scratch: ball in hand · potted ${h.pottedThisShot} this shot`
          : `settled · potted ${h.pottedThisShot} this shot`,
      );
    } else if (e.type === 'capped') {
      h.write(`t ${fmt(e.time, 3)} s · too many impacts in one step: balls waited`, true);
    } else if (e.type === 'refused') {
      refused.push(e.reason);
    }
  }
  return refused;
}
