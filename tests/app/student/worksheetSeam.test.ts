/**
 * The worksheet controller's stepper seam (src/app/pool/worksheetController.ts `setStepper` /
 * `applyStep`): steps taken elsewhere (the student's code worker) must leave the scene exactly as
 * local steps would — state, sounds, log and trail — and a reply that arrives after the student
 * dragged, shot or reset must not undo what they did.
 */
import { describe, expect, it } from 'vitest';
import { type WorksheetState, createWorksheet, stepWorksheet } from '../../../src/sim/worksheet';
import {
  type SteppedElsewhere,
  createWorksheetController,
} from '../../../src/app/pool/worksheetController';

function make() {
  const sounds: unknown[] = [];
  const c = createWorksheetController(
    createWorksheet(),
    {
      play: (cues) => sounds.push(...cues.map((q) => q?.name ?? null)),
      notify: () => undefined,
      limits: { trailPoints: 1000, logLines: 100, marks: 30 },
    },
    { maxSpeed: 40 },
  );
  return { c, sounds };
}

/** Steps `n` times through the seam: the "worker" here is stepWorksheet run by hand, batched. */
function stepBatched(c: ReturnType<typeof make>['c'], n: number, batch: number): void {
  let pending: { from: WorksheetState; count: number; dt: number } | null = null;
  c.setStepper((dt, state) => {
    pending = pending ?? { from: state, count: 0, dt };
    pending.count++;
    return true;
  });
  for (let done = 0; done < n;) {
    const k = Math.min(batch, n - done);
    for (let i = 0; i < k; i++) c.step(c.dt);
    const p = pending as { from: WorksheetState; count: number; dt: number } | null;
    expect(p?.count).toBe(k);
    let s = p!.from;
    const steps: SteppedElsewhere[] = [];
    for (let i = 0; i < k; i++) {
      const r = stepWorksheet(s, p!.dt);
      s = r.state;
      const moving = s.ball.velocity.x !== 0 || s.ball.velocity.y !== 0;
      steps.push({ events: r.events, trail: moving ? s.ball.position : null });
    }
    pending = null;
    expect(c.applyStep(p!.from, s, steps)).toBe(true);
    done += k;
  }
  c.setStepper(null);
}

describe('the worksheet stepper seam', () => {
  it('a taken step leaves the state alone until its answer is applied', () => {
    const { c } = make();
    c.shoot({ x: 6, y: 1 });
    const before = c.state;
    c.setStepper(() => true);
    c.step(c.dt);
    expect(c.state).toBe(before);
    c.setStepper(() => false); // declined: the scene steps here
    c.step(c.dt);
    expect(c.state.steps).toBe(before.steps + 1);
  });

  it('batched steps applied through the seam equal local steps: state, sounds, log, trail', () => {
    const local = make();
    const seam = make();
    for (const m of [local, seam]) m.c.shoot({ x: 14, y: 3 });
    const n = 300; // long enough to reach the wall and bounce (checked below)
    for (let i = 0; i < n; i++) local.c.step(local.c.dt);
    stepBatched(seam.c, n, 7);
    expect(local.c.state.lastBounce).not.toBeNull();
    expect(seam.c.state).toEqual(local.c.state);
    expect(seam.sounds).toEqual(local.sounds);
    expect(seam.c.history.log.map((l) => l.text)).toEqual(local.c.history.log.map((l) => l.text));
    expect([...seam.c.history.trails.values()]).toEqual([...local.c.history.trails.values()]);
  });

  it('refuses an answer computed from a state the student has since changed (drag, shot, reset)', () => {
    for (const change of ['drag', 'shoot', 'reset'] as const) {
      const { c } = make();
      c.shoot({ x: 6, y: 1 });
      const from = c.state;
      const late = stepWorksheet(from, c.dt).state;
      if (change === 'drag') c.drag({ kind: 'ball', id: 0 }, { x: -2, y: 2 });
      else if (change === 'shoot') c.shoot({ x: -3, y: 0 });
      else c.reset();
      const now = c.state;
      expect(c.applyStep(from, late, [])).toBe(false);
      expect(c.state).toBe(now);
    }
  });
});
