/**
 * The event loop's store (events.ts): per ball its last event time tl, its stored position
 * being the one at tl, the end of its current window `until`, and its event counter; per event
 * its time, normal, point, balls and counters, in flat typed arrays indexed by event id, and the
 * priority queue of ids (eventHeap.ts for one step's few events, calendarQueue.ts for a world's
 * many). Popped ids are reused, so a persistent world's store stays the size of its queue.
 *
 * Doubles are written into the arrays by the callers of newEvent, never passed as arguments: a
 * call the engine does not inline boxes each double argument into a heap number, and typed
 * arrays hold doubles unboxed, so an event costs no allocation. Internal to src/physics.
 */
import { CalendarQueue } from './calendarQueue';
import { EventHeap } from './eventHeap';
import { grownFloat, grownInt } from './grown';
import { Resolver, type SweptScene } from './resolve';

/** Kinds of event, stored in `other`: ≥ 0 another ball; WALL; SENSOR; MOVER; CROSS. */
export const WALL = -1;
export const SENSOR = -2;
export const MOVER = -3;
export const CROSS = -4;

/** Doubles (besides its time) and integers an event takes in the store. */
export const EF = 4;
export const EI = 5;

export class EventStore extends Resolver {
  /** Each ball's last event time, and when its window ends (absolute times). */
  tl = new Float64Array(0);
  until = new Float64Array(0);
  count = new Int32Array(0);
  // Indexed by event id: its time (shared with the queue, which reads keys from it), four
  // doubles (normal, point) and five integers (ball, other, which: the wall, sensor, mover or
  // crossing side, and the two counters at prediction), each group side by side so an event is
  // read from few cache lines.
  readonly times = { of: new Float64Array(64) };
  protected evF = new Float64Array(64 * EF);
  protected evI = new Int32Array(64 * EI);
  private evCap = 64;
  /** Ids of popped events, reused by later pushes (a persistent queue would grow otherwise). */
  private free = new Int32Array(64);
  private freeTop = 0;
  private evCount = 0;
  /** The queue: a 4-ary heap for one step's few events, a calendar for a world's many. */
  readonly heap: EventHeap | CalendarQueue;

  constructor(calendar = false) {
    super();
    this.heap = calendar ? new CalendarQueue(this.times) : new EventHeap(this.times);
  }

  /**
   * Starts over with the balls in `this.b` (positions at time 0) among `scene`: empty queue and
   * hit log, every counter 0, no previous contact, no cells (layCells lays them).
   */
  reset(scene: SweptScene): void {
    this.scene = scene;
    const n = this.b.n;
    if (this.tl.length < n) {
      this.tl = grownFloat(this.tl, n);
      this.until = grownFloat(this.until, n);
      this.last = grownFloat(this.last, n);
      this.count = grownInt(this.count, n);
    }
    const { tl, until, last, count } = this;
    for (let i = 0; i < n; i++) {
      tl[i] = 0;
      until[i] = 0;
      last[i] = -Infinity;
      count[i] = 0;
    }
    this.heap.clear();
    this.freeTop = 0;
    this.evCount = 0;
    this.log.clear();
    if (this.captures.length > 0) this.captures.length = 0;
  }

  /**
   * A fresh epoch at time `now`: every live ball moved to `now`, then every time measured from
   * there (the TC model's last contacts kept, re-based), the queue emptied. The bodies and the
   * scene stay; the caller lays the cells and predicts every ball again.
   */
  rebase(now: number): void {
    const n = this.b.n;
    for (let i = 0; i < n; i++) {
      if (this.b.live[i]) this.moveTo(i, now);
      this.tl[i] = 0;
      this.until[i] = 0;
      this.last[i] = this.last[i]! - now;
    }
    this.heap.clear();
    this.freeTop = 0;
    this.evCount = 0;
  }

  /**
   * A new event of ball a with `other` (a ball, or WALL …) and `which`, its counters as they
   * are now; returns its id. The caller writes its time (times.of[id]) and its normal and point
   * (evF) and then queues it (heap.push(id)).
   */
  protected newEvent(a: number, other: number, which: number): number {
    let id: number;
    if (this.freeTop > 0) id = this.free[--this.freeTop]!;
    else {
      id = this.evCount++;
      if (id >= this.evCap) this.growEvents();
    }
    const e = this.evI;
    const m = id * EI;
    e[m] = a;
    e[m + 1] = other;
    e[m + 2] = which;
    e[m + 3] = this.count[a]!;
    e[m + 4] = other >= 0 ? this.count[other]! : 0;
    return id;
  }

  private growEvents(): void {
    this.evCap *= 2;
    const times = new Float64Array(this.evCap);
    times.set(this.times.of);
    this.times.of = times;
    const f = new Float64Array(this.evCap * EF);
    f.set(this.evF);
    this.evF = f;
    const e = new Int32Array(this.evCap * EI);
    e.set(this.evI);
    this.evI = e;
    this.free = grownInt(this.free, this.evCap);
  }

  /** Event `id` has been popped: its slot is free for a later event. */
  protected release(id: number): void {
    this.free[this.freeTop++] = id;
  }

  /** moveTo(i, at). */
  protected moveToAt(i: number): void {
    const b = this.b;
    const t = this.at;
    const h = t - this.tl[i]!;
    if (h !== 0) {
      b.px[i] = b.px[i]! + b.vx[i]! * h;
      b.py[i] = b.py[i]! + b.vy[i]! * h;
    }
    this.tl[i] = t;
  }

  /** Moves ball i to time t along its straight path (the loop is then at t). */
  moveTo(i: number, t: number): void {
    this.at = t;
    this.moveToAt(i);
  }

  /**
   * moveTo(i, t) for every live ball: one call, so t is boxed (a double argument of a call the
   * engine does not inline) once a step, not once a ball.
   */
  moveLiveTo(t: number): void {
    this.at = t;
    const live = this.b.live;
    for (let i = 0; i < this.b.n; i++) if (live[i]) this.moveToAt(i);
  }
}
