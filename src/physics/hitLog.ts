/**
 * The swept solver's record of the contacts it resolved in a step: flat typed arrays written in
 * place (no object per contact while the step runs), grown by doubling and reused step after
 * step, and turned into objects only by the caller that returns them (advanceBall's StepHit,
 * advanceBalls' and a world's BallHit). Internal to src/physics.
 */
import type { BallHit } from './ballsTypes';

/** What a contact was with. */
export const HIT_WALL = 0;
export const HIT_BALL = 1;
export const HIT_MOVER = 2;

/** Doubles per contact, in this order (the other ball's three vectors are 0 for a wall). */
const F = 20;
const TIME = 0;
const POINT = 1;
const NORMAL = 3;
const POSITION = 5;
const BEFORE = 7;
const AFTER = 9;
const OTHER_POSITION = 11;
const OTHER_BEFORE = 13;
const OTHER_AFTER = 15;
/** Integers per contact: the ball, the kind, the index (wall, other ball or mover). */
const I = 3;

export class HitLog {
  length = 0;
  /**
   * False for a caller that reads only how many contacts there were (a world asked for no
   * hits): add then counts the contact and returns −1, and nothing of it is written (160 bytes
   * a contact the caller would never read).
   */
  keep = true;
  private f = new Float64Array(F * 16);
  private i = new Int32Array(I * 16);

  clear(): void {
    this.length = 0;
  }

  private grow(): void {
    const f = new Float64Array(this.f.length * 2);
    f.set(this.f);
    this.f = f;
    const i = new Int32Array(this.i.length * 2);
    i.set(this.i);
    this.i = i;
  }

  /**
   * Appends a contact and returns its slot; the caller writes the vectors with `set`. Only the
   * time, the ball, the kind and the index are written here. Not keeping: counts it, returns −1.
   */
  add(time: number, ball: number, kind: number, index: number): number {
    if (!this.keep) {
      this.length++;
      return -1;
    }
    if ((this.length + 1) * F > this.f.length) this.grow();
    const h = this.length++;
    this.f[h * F + TIME] = time;
    this.i[h * I] = ball;
    this.i[h * I + 1] = kind;
    this.i[h * I + 2] = index;
    return h;
  }

  /** Writes vector `field` (POINT … OTHER_AFTER, as exported below) of contact h. */
  set(h: number, field: number, x: number, y: number): void {
    this.f[h * F + field] = x;
    this.f[h * F + field + 1] = y;
  }

  time(h: number): number {
    return this.f[h * F + TIME]!;
  }

  ball(h: number): number {
    return this.i[h * I]!;
  }

  kind(h: number): number {
    return this.i[h * I + 1]!;
  }

  index(h: number): number {
    return this.i[h * I + 2]!;
  }

  x(h: number, field: number): number {
    return this.f[h * F + field]!;
  }

  y(h: number, field: number): number {
    return this.f[h * F + field + 1]!;
  }

  private vec(h: number, field: number): { x: number; y: number } {
    return { x: this.f[h * F + field]!, y: this.f[h * F + field + 1]! };
  }

  /** The contacts as advanceBalls' BallHit objects, times measured from `start`. */
  ballHits(start: number): BallHit[] {
    const out: BallHit[] = [];
    for (let h = 0; h < this.length; h++) {
      const ball = this.kind(h) === HIT_BALL;
      out.push({
        time: this.time(h) - start,
        ball: this.ball(h),
        kind: ball ? 'ball' : 'wall',
        index: this.index(h),
        point: this.vec(h, POINT),
        normal: this.vec(h, NORMAL),
        position: this.vec(h, POSITION),
        before: this.vec(h, BEFORE),
        after: this.vec(h, AFTER),
        otherPosition: ball ? this.vec(h, OTHER_POSITION) : null,
        otherBefore: ball ? this.vec(h, OTHER_BEFORE) : null,
        otherAfter: ball ? this.vec(h, OTHER_AFTER) : null,
      });
    }
    return out;
  }
}

export const LOG_POINT = POINT;
export const LOG_NORMAL = NORMAL;
export const LOG_POSITION = POSITION;
export const LOG_BEFORE = BEFORE;
export const LOG_AFTER = AFTER;
export const LOG_OTHER_POSITION = OTHER_POSITION;
export const LOG_OTHER_BEFORE = OTHER_BEFORE;
export const LOG_OTHER_AFTER = OTHER_AFTER;
