/**
 * The event loop's priority queue for one step's few events (a world's many go to a calendar,
 * calendarQueue.ts, which keeps one of these for the bucket in hand): a 4-ary min-heap of event
 * ids keyed by time, in two typed arrays (keys copied beside the ids, grown by doubling and kept
 * between steps), so a push or a pop allocates nothing and touches no object (Sedgewick &
 * Wayne, Algorithms 4th ed., §2.4, with four children a node: half the levels of a binary heap,
 * and a node's children in one cache line). Internal to src/physics.
 */
export class EventHeap {
  length = 0;
  private keys = new Float64Array(64);
  private ids = new Int32Array(64);

  /** Events are pushed by id; their keys are read from times.of[id] (the event loop's store). */
  constructor(private readonly times: { of: Float64Array }) {}

  clear(): void {
    this.length = 0;
  }

  /** The earliest key (the queue must not be empty). */
  peek(): number {
    return this.keys[0]!;
  }

  push(id: number): void {
    this.pushKey(id, this.times.of[id]!);
  }

  /** Pushes id with `key` (the calendar pours a bucket in with the keys it has). */
  pushKey(id: number, key: number): void {
    if (this.length === this.keys.length) this.grow();
    const keys = this.keys;
    const ids = this.ids;
    let pos = this.length++;
    while (pos > 0) {
      const parent = (pos - 1) >> 2;
      const pk = keys[parent]!;
      if (key >= pk) break;
      keys[pos] = pk;
      ids[pos] = ids[parent]!;
      pos = parent;
    }
    keys[pos] = key;
    ids[pos] = id;
  }

  /** Removes the earliest event and returns its id (the queue must not be empty). */
  pop(): number {
    const keys = this.keys;
    const ids = this.ids;
    const top = ids[0]!;
    const n = --this.length;
    if (n > 0) {
      const key = keys[n]!;
      const id = ids[n]!;
      let pos = 0;
      for (;;) {
        const first = 4 * pos + 1;
        if (first >= n) break;
        // The least of up to four children.
        let child = first;
        let ck = keys[first]!;
        const last = first + 3 < n ? first + 3 : n - 1;
        for (let c = first + 1; c <= last; c++) {
          const k = keys[c]!;
          if (k < ck) {
            ck = k;
            child = c;
          }
        }
        if (ck >= key) break;
        keys[pos] = ck;
        ids[pos] = ids[child]!;
        pos = child;
      }
      keys[pos] = key;
      ids[pos] = id;
    }
    return top;
  }

  private grow(): void {
    const keys = new Float64Array(this.keys.length * 2);
    keys.set(this.keys);
    this.keys = keys;
    const ids = new Int32Array(this.ids.length * 2);
    ids.set(this.ids);
    this.ids = ids;
  }
}
