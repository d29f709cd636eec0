/**
 * The event loop's queues (src/physics/eventHeap.ts, calendarQueue.ts) and cells (cellGrid.ts),
 * on their own: every event comes out in time order whatever the mix of times (ties, events
 * due now, events far beyond a calendar year, a year with nothing in it), and a ball is always
 * listed in exactly one cell, the walls near a cell among its walls.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CalendarQueue } from '../../src/physics/calendarQueue';
import { CellGrid } from '../../src/physics/cellGrid';
import { EventHeap } from '../../src/physics/eventHeap';
import type { Segment } from '../../src/physics/shapes';

/** A step of an event loop: pop k events, then push some at or after the time popped last. */
const script = fc.array(
  fc.record({
    pops: fc.nat({ max: 4 }),
    pushes: fc.array(
      fc.oneof(
        fc.constant(0), // due now (a tie with the event just popped)
        fc.double({ min: 0, max: 1e-3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 1e3, max: 2 ** 20, noNaN: true }), // far beyond a year
      ),
      { maxLength: 6 },
    ),
  }),
  { minLength: 1, maxLength: 80 },
);

function drive(
  make: (times: { of: Float64Array }) => EventHeap | CalendarQueue,
  steps: typeof script extends fc.Arbitrary<infer T> ? T : never,
) {
  const times = { of: new Float64Array(4096) };
  const q = make(times);
  if (q instanceof CalendarQueue) q.reset(0, 1e-3);
  let now = 0;
  let next = 0;
  const pending: number[] = [];
  const popped: number[] = [];
  for (const { pops, pushes } of steps) {
    for (let k = 0; k < pops && q.length > 0; k++) {
      expect(q.peek()).toBe(Math.min(...pending.map((id) => times.of[id]!)));
      const id = q.pop();
      const t = times.of[id]!;
      expect(t).toBeGreaterThanOrEqual(now);
      now = t;
      pending.splice(pending.indexOf(id), 1);
      popped.push(id);
    }
    for (const d of pushes) {
      const id = next++;
      times.of[id] = now + d;
      pending.push(id);
      q.push(id);
    }
  }
  while (q.length > 0) {
    const id = q.pop();
    expect(times.of[id]!).toBeGreaterThanOrEqual(now);
    now = times.of[id]!;
    pending.splice(pending.indexOf(id), 1);
    popped.push(id);
  }
  expect(pending).toEqual([]);
  return popped;
}

describe('event queues', () => {
  it('the 4-ary heap pops in time order', () => {
    fc.assert(
      fc.property(script, (steps) => {
        drive((times) => new EventHeap(times), steps);
      }),
      { numRuns: 300, seed: 3 },
    );
  });

  it('the calendar pops every event in time order too, across year turns and empty years', () => {
    fc.assert(
      fc.property(script, (steps) => {
        const a = drive((times) => new CalendarQueue(times), steps);
        const b = drive((times) => new EventHeap(times), steps);
        expect(a.length).toBe(b.length); // every event pushed came out
      }),
      { numRuns: 300, seed: 4 },
    );
  });
});

describe('CellGrid', () => {
  const walls: Segment[] = [
    { a: { x: -10, y: -10 }, b: { x: 10, y: -10 } },
    { a: { x: 10, y: -10 }, b: { x: 10, y: 10 } },
    { a: { x: -7, y: 3 }, b: { x: 4, y: 9 } },
  ];

  it('lists each ball in exactly one cell as balls are placed, moved and taken out', () => {
    const g = new CellGrid();
    g.lay(-10, -10, 10, 10, 1, 50, walls);
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.nat({ max: 49 }),
            fc.double({ min: -30, max: 30, noNaN: true }),
            fc.double({ min: -30, max: 30, noNaN: true }),
            fc.boolean(),
          ),
          { maxLength: 200 },
        ),
        (ops) => {
          g.lay(-10, -10, 10, 10, 1, 50, walls);
          const where = new Map<number, number>();
          for (const [i, x, y, out] of ops) {
            if (out) {
              g.remove(i);
              where.delete(i);
            } else {
              g.place(i, x, y);
              where.set(i, g.row(y) * g.nx + g.col(x));
            }
          }
          const seen = new Map<number, number>();
          for (let c = 0; c < g.nx * g.ny; c++) {
            for (let i = g.head[c]!; i >= 0; i = g.next[i]!) {
              expect(seen.has(i)).toBe(false);
              seen.set(i, c);
            }
          }
          expect(seen).toEqual(where);
        },
      ),
      { numRuns: 200, seed: 5 },
    );
  });

  it("lists every wall within rmax of a cell among that cell's walls", () => {
    const g = new CellGrid();
    const rmax = 0.75;
    g.lay(-10, -10, 10, 10, rmax, 1, walls);
    const distance = (s: Segment, x: number, y: number) => {
      const dx = s.b.x - s.a.x;
      const dy = s.b.y - s.a.y;
      const u = Math.max(
        0,
        Math.min(1, ((x - s.a.x) * dx + (y - s.a.y) * dy) / (dx * dx + dy * dy)),
      );
      return Math.hypot(x - s.a.x - u * dx, y - s.a.y - u * dy);
    };
    // Points over the grid and past its edge (border cells reach out): a wall within rmax of
    // the point must be in the list of the point's cell.
    for (let x = -12; x <= 12; x += 0.37) {
      for (let y = -12; y <= 12; y += 0.41) {
        const c = g.row(y) * g.nx + g.col(x);
        const listed = Array.from(g.wallIds.subarray(g.wallStart[c]!, g.wallStart[c + 1]!));
        walls.forEach((s, k) => {
          if (distance(s, x, y) <= rmax) expect(listed, `wall ${k} near (${x}, ${y})`).toContain(k);
        });
      }
    }
    expect(g.nx).toBeGreaterThan(5);
  });
});
