/**
 * The balls' prediction-window ends for a BallWorld (world.ts), so a step finds the windows
 * that end within it without looking at every ball. Internal to src/physics.
 *
 * Every window a world hands out in one step ends at the same time (that step's start plus the
 * lookahead), so the ends are kept as groups: one end time and the balls given it, in the order
 * given. A step takes every group ending before its own end and keeps each ball whose current
 * window (`until`, which only grows within an epoch) is still that short: a ball that got a later
 * window since is in a later group too, and its entry here is stale. This is a calendar queue
 * (Brown, "Calendar queues", CACM 31(10), 1988) with one bucket per step: O(1) to add a ball,
 * O(entries) to take a step's groups, no heap. (A binary heap of (ball, end), tried first, cost
 * more than the scan of every ball it replaced: ~1300 pushes and pops a step at n = 5000 against
 * 5000 array reads.)
 *
 * The groups taken are returned in ball order, each ball once, so a world renews them in the
 * order its former scan over every ball did.
 */
export class WindowEnds {
  private ends: number[] = [];
  private lists: number[][] = [];
  /** Spare lists, reused (a world adds a list or two a step). */
  private spare: number[][] = [];
  private mark = new Int32Array(0);
  private stamp = 0;
  private out = new Int32Array(0);

  /** Empties it, for balls 0 … n − 1. */
  reset(n: number): void {
    for (const l of this.lists) this.release(l);
    this.ends.length = 0;
    this.lists.length = 0;
    if (this.mark.length < n) {
      this.mark = new Int32Array(n);
      this.out = new Int32Array(n);
      this.stamp = 0;
    }
  }

  private release(list: number[]): void {
    list.length = 0;
    this.spare.push(list);
  }

  /** Ball i's window now ends at `end`. */
  add(i: number, end: number): void {
    const g = this.ends.length - 1;
    if (g >= 0 && this.ends[g] === end) {
      this.lists[g]!.push(i);
      return;
    }
    const list = this.spare.pop() ?? [];
    list.push(i);
    this.ends.push(end);
    this.lists.push(list);
  }

  /**
   * Removes the groups ending before `end` and returns, sorted, each of their balls with
   * `live[i]` and `until[i] < end` once (a view, valid until the next call).
   */
  takeBefore(end: number, until: ArrayLike<number>, live: ArrayLike<number>): Int32Array {
    const s = ++this.stamp;
    const { mark, out, ends, lists } = this;
    let k = 0;
    let kept = 0;
    for (let g = 0; g < ends.length; g++) {
      const list = lists[g]!;
      if (!(ends[g]! < end)) {
        ends[kept] = ends[g]!;
        lists[kept++] = list;
        continue;
      }
      for (let e = 0; e < list.length; e++) {
        const i = list[e]!;
        if (mark[i] !== s && live[i] && until[i]! < end) {
          mark[i] = s;
          out[k++] = i;
        }
      }
      this.release(list);
    }
    ends.length = kept;
    lists.length = kept;
    return out.subarray(0, k).sort();
  }

  /** Entries held, stale ones included (bounded by the balls given windows in a lookahead). */
  get size(): number {
    let size = 0;
    for (const l of this.lists) size += l.length;
    return size;
  }
}
