/**
 * "Measure your code" cell by cell (src/app/lab/yourCodeRun.ts) with a stand-in for the sandbox:
 * a cell whose run does not answer within CELL_MS is a "too slow" row and the next cell starts in
 * a fresh sandbox; the other cells are still measured. The real sandbox and its watchdog are
 * driven in Chromium by tests/e2e/student-lab-measure.test.ts.
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import type { LabCall } from '../../../src/student/sandboxProtocol';
import {
  YOUR_CODE_DT,
  YOUR_CODE_SCENES,
  YOUR_CODE_SPEEDS,
  type YourCodeRow,
} from '../../../src/student/protocol';

type Request = Omit<LabCall, 't' | 'id'>;
type Reply =
  | {
      t: 'lab';
      trajectory: Float64Array | null;
      finals: Float64Array;
      contacts: number;
      fault: null;
    }
  | { t: 'timeout' };

/** What the stand-in sandbox answers; `tooSlow` picks the runs that never answer in time. */
const fake = vi.hoisted(() => ({
  tooSlow: (_r: Omit<LabCall, 't' | 'id'>): boolean => false,
  started: 0,
  timeouts: [] as number[],
}));

vi.mock('../../../src/app/student/realm/sandbox', () => {
  class FakeSandbox {
    alive = true;
    /** The ball moving straight on, never meeting a wall (the trajectory the lab measures). */
    lab(req: Request, timeoutMs: number): Promise<Reply> {
      if (!this.alive) throw new Error('asked a stopped sandbox');
      if (req.steps > 0 && fake.tooSlow(req)) {
        fake.timeouts.push(timeoutMs);
        this.alive = false; // the real one ends its worker on a time-out
        return Promise.resolve({ t: 'timeout' });
      }
      const n = req.steps;
      const { position: p, velocity: v } = req.ball;
      const at = (k: number) => [p.x + v.x * req.dt * k, p.y + v.y * req.dt * k, v.x, v.y];
      const steps = (count: number, k: (i: number) => number) =>
        Float64Array.from(Array.from({ length: count }, (_, i) => at(k(i))).flat());
      return Promise.resolve({
        t: 'lab',
        trajectory: req.record ? steps(n + 1, (k) => k) : null,
        finals: steps(req.runs, () => n),
        contacts: 0,
        fault: null,
      });
    }
    stop(): void {
      this.alive = false;
    }
    static start() {
      fake.started++;
      return Promise.resolve({ ok: true, sandbox: new FakeSandbox(), loaded: {} });
    }
  }
  return { Sandbox: FakeSandbox, TIMEOUT_MS: 1000, START_MS: 20_000 };
});

const { CELL_MS, measureCells } = await import('../../../src/app/lab/yourCodeRun');

const CELLS = YOUR_CODE_SCENES.flatMap((scene) =>
  YOUR_CODE_SPEEDS.map((speed) => ({ scene, speed, dt: YOUR_CODE_DT })),
);
const PROGRAMS = [
  { exercise: 'isColliding', code: '', language: 'javascript' },
  { exercise: 'response', code: '', language: 'javascript' },
] as never[];

async function measure(): Promise<{ rows: YourCodeRow[]; status: string[] }> {
  const rows: YourCodeRow[] = [];
  const status: string[] = [];
  let t = 0;
  await measureCells(CELLS, {
    programs: PROGRAMS,
    onRow: (r) => rows.push(r),
    onStatus: (s) => status.push(s),
    now: () => (t += 1),
  });
  return { rows, status };
}

const speedOf = (r: Request) => Math.hypot(r.ball.velocity.x, r.ball.velocity.y);

beforeEach(() => {
  fake.started = 0;
  fake.timeouts = [];
});

describe('measureCells: a cell too slow', () => {
  it('every cell too slow: six "too slow" rows, each cell in a fresh sandbox, none measured', async () => {
    fake.tooSlow = () => true;
    const { rows, status } = await measure();
    expect(rows.map((r) => [r.scene, r.speed])).toEqual(CELLS.map((c) => [c.scene, c.speed]));
    for (const r of rows) {
      expect(r.problem?.kind).toBe('too-slow');
      expect(r.problem?.message).toMatch(
        /^Too slow: one run of this case \(\d+ steps\) took more than 2 s, so it was stopped\.$/,
      );
      expect(r.nsPerSimSecond).toBeNaN();
    }
    expect(fake.started).toBe(6);
    expect(fake.timeouts).toEqual(Array(6).fill(CELL_MS));
    expect(status).toHaveLength(6);
  });

  it('only the fast cells too slow: those rows say so, the others are measured with a cost', async () => {
    fake.tooSlow = (r) => speedOf(r) > 100;
    const { rows } = await measure();
    expect(rows).toHaveLength(6);
    for (const r of rows) {
      if (r.speed === 3000) {
        expect(r.problem?.kind, `${r.scene} ${r.speed}`).toBe('too-slow');
      } else {
        expect(r.problem, `${r.scene} ${r.speed}`).toBeNull();
        expect(r.nsPerSimSecond).toBeGreaterThan(0);
      }
    }
    // The first sandbox, and a fresh one after each time-out with a cell still to measure
    // (the cells go 30, 3000 per scene: after the first two scenes' 3000 r/s).
    expect(fake.started).toBe(3);
  });

  it('nothing too slow: one sandbox measures every cell', async () => {
    fake.tooSlow = () => false;
    const { rows } = await measure();
    expect(rows.every((r) => r.problem === null && r.nsPerSimSecond > 0)).toBe(true);
    expect(fake.started).toBe(1);
  });
});
