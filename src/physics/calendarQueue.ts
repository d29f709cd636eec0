/**
 * A world's priority queue of events: a calendar queue (Brown, "Calendar queues", CACM 31(10),
 * 1988; its use for event-driven molecular dynamics, with lazy deletion and a small heap for
 * the bucket in hand, in Paul, J. Comput. Phys. 221, 2007). Time from `base` is cut into NB
 * buckets of width `delta` (a "year"). An event due in the bucket in hand, or earlier, goes into
 * a small binary heap (EventHeap); a later one into its bucket's unsorted linked list (typed
 * arrays: a push is two writes); one beyond the year into an overflow list, spread into the
 * buckets when the year turns. When the heap runs dry the next non-empty bucket is poured into
 * it. With `delta` set so a bucket holds a couple of events the heap stays tiny, so a push and a
 * pop cost a few array accesses against the ~13 levels of one heap of thousands; and a bucket
 * that is full anyway (many balls at rest, due at the same time) costs a heap's log, never a
 * scan. `delta` follows the events: at each year's turn it is set so that the year just gone
 * would have put TARGET_PER_BUCKET events in a bucket.
 *
 * Stale events (events.ts invalidates them by counters) are popped and skipped as from a heap;
 * ties pop in a fixed order, so results stay deterministic. Internal to src/physics; the same
 * interface as EventHeap.
 */
import { EventHeap } from './eventHeap';
import { grownInt } from './grown';

/** Buckets in a year. */
const NB = 1 << 15;
/** Events a bucket should hold on average (a tiny heap, few empty buckets to walk past). */
const TARGET_PER_BUCKET = 2;

export class CalendarQueue {
  length = 0;
  private readonly hand: EventHeap;
  private head = new Int32Array(NB).fill(-1);
  private next = new Int32Array(64);

  /** Events are pushed by id; their keys are read from times.of[id] (the event loop's store). */
  constructor(private readonly times: { of: Float64Array }) {
    this.hand = new EventHeap(times);
  }
  private overflow = -1;
  private base = 0;
  private delta = 1;
  private inv = 1;
  /** The bucket in hand: every event due in it or before is in `hand`. */
  private cur = 0;
  /** Events pushed this year (to set delta at the turn). */
  private pushed = 0;

  /** Empties the queue; times start at `base`, buckets `delta` wide. */
  reset(base: number, delta: number): void {
    this.head.fill(-1);
    this.hand.clear();
    this.overflow = -1;
    this.length = 0;
    this.base = base;
    this.setDelta(delta);
    this.cur = 0;
    this.pushed = 0;
  }

  clear(): void {
    this.reset(0, this.delta);
  }

  private setDelta(delta: number): void {
    this.delta = delta > 0 && Number.isFinite(delta) ? delta : 1;
    this.inv = 1 / this.delta;
  }

  push(id: number): void {
    this.length++;
    this.pushed++;
    const key = this.times.of[id]!;
    const b = Math.floor((key - this.base) * this.inv);
    if (!(b > this.cur)) {
      this.hand.pushKey(id, key);
      return;
    }
    if (id >= this.next.length) this.next = grownInt(this.next, id + 1);
    if (b < NB) {
      this.next[id] = this.head[b]!;
      this.head[b] = id;
    } else {
      this.next[id] = this.overflow;
      this.overflow = id;
    }
  }

  /** The earliest key (the queue must not be empty). */
  peek(): number {
    if (this.hand.length === 0) this.fill();
    return this.hand.peek();
  }

  /** Removes the earliest event and returns its id (the queue must not be empty). */
  pop(): number {
    if (this.hand.length === 0) this.fill();
    this.length--;
    return this.hand.pop();
  }

  /** Walks to the next non-empty bucket (turning years as needed) and pours it into the heap. */
  private fill(): void {
    const head = this.head;
    for (;;) {
      if (++this.cur === NB) {
        this.turnYear();
        this.cur = 0;
      }
      const first = head[this.cur]!;
      if (first === -1) continue;
      head[this.cur] = -1;
      const keys = this.times.of;
      for (let e = first; e >= 0; e = this.next[e]!) this.hand.pushKey(e, keys[e]!);
      return;
    }
  }

  /**
   * The year is over: delta set from the events it had, the base moved on (to the earliest
   * overflow event, if the next year would be empty), the overflow spread into the buckets
   * (fill then walks on from bucket 0).
   */
  private turnYear(): void {
    const year = NB * this.delta;
    if (this.pushed > 0) this.setDelta((year * TARGET_PER_BUCKET) / this.pushed);
    this.pushed = 0;
    this.base += year;
    const keys = this.times.of;
    let earliest = Infinity;
    for (let e = this.overflow; e >= 0; e = this.next[e]!) {
      if (keys[e]! < earliest) earliest = keys[e]!;
    }
    if (earliest > this.base + NB * this.delta) this.base = earliest;
    let e = this.overflow;
    this.overflow = -1;
    while (e >= 0) {
      const after = this.next[e]!;
      const b = Math.floor((keys[e]! - this.base) * this.inv);
      const at = b > 0 ? b : 0;
      if (at < NB) {
        this.next[e] = this.head[at]!;
        this.head[at] = e;
      } else {
        this.next[e] = this.overflow;
        this.overflow = e;
      }
      e = after;
    }
  }
}
