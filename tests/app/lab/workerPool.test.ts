/**
 * The worker pool's probe (for the lab's time estimates): it starts every worker and times the
 * probe in each on the page's clock; a run asked for meanwhile waits for each worker's probe
 * before giving it a job (a worker never holds two at once); a failing worker rejects the probe
 * with its reason and does not leave a run hanging. Fake workers answer by hand; the clock is
 * injected, so nothing here is timed.
 */
import { describe, expect, it } from 'vitest';
import { WorkerPool } from '../../../src/app/lab/workerPool';
import { planFor } from '../../../src/app/lab/runPanel';
import type { WorkerReply, WorkerRequest } from '../../../src/lab/worker';

class FakeWorker {
  sent: WorkerRequest[] = [];
  terminated = false;
  private listeners: Record<string, ((e: unknown) => void)[]> = {};
  postMessage(msg: WorkerRequest): void {
    this.sent.push(msg);
  }
  addEventListener(type: string, fn: (e: unknown) => void): void {
    (this.listeners[type] ??= []).push(fn);
  }
  terminate(): void {
    this.terminated = true;
  }
  reply(data: WorkerReply): void {
    for (const fn of this.listeners.message ?? []) fn({ data });
  }
  crash(message: string): void {
    for (const fn of this.listeners.error ?? []) fn({ message, preventDefault() {} });
  }
}

function pool(size: number) {
  let t = 0;
  const workers: FakeWorker[] = [];
  const p = new WorkerPool(
    () => {
      const w = new FakeWorker();
      workers.push(w);
      return w as unknown as Worker;
    },
    size,
    3000,
    () => t,
  );
  return { p, workers, advance: (ms: number) => (t += ms) };
}

const probed = (compileMs: number[], timedMs: number[]): WorkerReply => ({
  type: 'probed',
  compileMs,
  timedMs,
});

describe('WorkerPool.probe', () => {
  it("starts every worker, asks each once, answers when the last one has, with each's start-up", async () => {
    const { p, workers, advance } = pool(2);
    const answer = p.probe();
    expect(p.probe()).toBe(answer); // one probe per page
    expect(workers).toHaveLength(2);
    for (const w of workers) expect(w.sent).toEqual([{ type: 'probe' }]);
    advance(700);
    workers[0]!.reply(probed([200, 90], [50, 52, 51]));
    let settled = false;
    void answer.then(() => (settled = true));
    await Promise.resolve();
    expect(settled).toBe(false); // the second worker has not answered
    advance(300);
    workers[1]!.reply(probed([250, 100], [60, 61, 59]));
    const r = await answer;
    expect(r.readyMs).toBe(1000); // from asking to the last answer, on the injected clock
    expect(r.workers).toBe(2);
    expect(r.compileMs).toEqual([
      [200, 90],
      [250, 100],
    ]);
    expect(r.timedMs).toEqual([
      [50, 52, 51],
      [60, 61, 59],
    ]);
    // Start-up: the time to each answer less that worker's runs (700 − 443, 1000 − 530).
    expect(r.startupMs).toEqual([257, 470]);
  });

  it('a run asked for during the probe gives each worker its job only after its probe', () => {
    const { p, workers } = pool(2);
    void p.probe();
    const rows: number[] = [];
    let end = '';
    p.run(planFor('scene', 'pong', ['swept']), {
      onRow: (_r, done) => rows.push(done),
      onEnd: (e) => (end = e.state),
    });
    // Both still probing: no job was sent (a second request would abort the probe's runGrid).
    for (const w of workers) expect(w.sent.map((m) => m.type)).toEqual(['probe']);
    workers[1]!.reply(probed([1], [1]));
    expect(workers[1]!.sent.map((m) => m.type)).toEqual(['probe', 'run']);
    expect(workers[0]!.sent.map((m) => m.type)).toEqual(['probe']);
    workers[0]!.reply(probed([1], [1]));
    expect(workers[0]!.sent.map((m) => m.type)).toEqual(['probe', 'run']);
    for (const w of workers) w.reply({ type: 'done', cancelled: false, count: 1 });
    expect(end).toBe('done');
  });

  it('a worker that fails rejects the probe with its reason, and the next run starts afresh', async () => {
    const { p, workers } = pool(2);
    const answer = p.probe();
    workers[0]!.crash('SyntaxError in the worker');
    await expect(answer).rejects.toThrow(/SyntaxError in the worker/);
    expect(workers.slice(0, 2).every((w) => w.terminated)).toBe(true);
    let end = '';
    p.run(planFor('scene', 'pong', ['swept']), { onRow: () => {}, onEnd: (e) => (end = e.state) });
    expect(workers).toHaveLength(4); // two fresh workers, not the failed ones
    expect(workers[2]!.sent.map((m) => m.type)).toEqual(['run']);
    for (const w of workers.slice(2)) w.reply({ type: 'done', cancelled: false, count: 1 });
    expect(end).toBe('done');
  });

  it('an error reply during the probe rejects it; a run in the same worker still goes on', async () => {
    const { p, workers } = pool(1);
    const answer = p.probe();
    let end = '';
    p.run(planFor('scene', 'pong', ['swept']), { onRow: () => {}, onEnd: (e) => (end = e.state) });
    workers[0]!.reply({ type: 'error', message: 'reference failed' });
    await expect(answer).rejects.toThrow(/probe failed: reference failed/);
    expect(workers[0]!.sent.map((m) => m.type)).toEqual(['probe', 'run']);
    workers[0]!.reply({ type: 'done', cancelled: false, count: 2 });
    workers[0]!.reply({ type: 'done', cancelled: false, count: 2 });
    expect(end).toBe('done');
  });

  it('is refused, not left hanging, while every worker is busy with a run', async () => {
    const { p } = pool(1);
    p.run(planFor('scene', 'pong', ['swept']), { onRow: () => {}, onEnd: () => {} });
    await expect(p.probe()).rejects.toThrow(/busy/);
  });

  it('terminating the pool rejects a probe in flight', async () => {
    const { p } = pool(2);
    const answer = p.probe();
    p.terminate();
    await expect(answer).rejects.toThrow(/stopped before the probe ended/);
  });
});
