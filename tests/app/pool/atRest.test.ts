/**
 * A pool scene is "at rest" (SceneController `atRest`, and its loop sleeps: src/app/pool/runner.ts)
 * only when another step would change nothing drawn. Each way a resting picture can still
 * change must keep it awake: a moving ball, a contact mark still fading, the student's code
 * taking the steps (it may set a resting ball moving), a table still rolling.
 */
import { describe, expect, it } from 'vitest';
import { createWorksheet } from '../../../src/sim/worksheet';
import { isSettled, rackBreak } from '../../../src/sim/pool';
import { createWorksheetController } from '../../../src/app/pool/worksheetController';
import { createTableController } from '../../../src/app/pool/tableController';

const deps = {
  play: () => {},
  notify: () => {},
  limits: { trailPoints: 40, logLines: 40, marks: 30 },
};

describe('the worksheet at rest', () => {
  it('rests before a shot, wakes on a shot, and rests again only once the marks have faded', () => {
    const c = createWorksheetController(createWorksheet(), deps, { maxSpeed: 20 });
    expect(c.atRest()).toBe(true);
    c.shoot({ x: 8, y: 2 });
    expect(c.atRest()).toBe(false);
    let steps = 0;
    while (c.history.marks.length === 0 && steps++ < 2000) c.step(c.dt);
    expect(c.history.marks.length).toBeGreaterThan(0); // it bounced
    c.reset(); // the ball home and still; the bounce's mark still fading
    expect(c.state.ball.velocity).toEqual({ x: 0, y: 0 });
    expect(c.atRest()).toBe(false);
    const fadedAt = c.history.marks[c.history.marks.length - 1]!.time + 2; // MARK_LIFE 2 s
    while (c.state.time < fadedAt - 1e-9) {
      expect(c.atRest()).toBe(false);
      c.step(c.dt);
    }
    expect(c.atRest()).toBe(true);
  });

  it("never rests while the student's functions or another stepper take the steps", () => {
    const c = createWorksheetController(createWorksheet(), deps, { maxSpeed: 20 });
    c.hooks = {};
    expect(c.atRest()).toBe(false);
    c.hooks = undefined;
    expect(c.atRest()).toBe(true);
    c.setStepper(() => true);
    expect(c.atRest()).toBe(false);
    c.setStepper(null);
    expect(c.atRest()).toBe(true);
  });
});

describe('the table at rest', () => {
  it('rests racked, not while rolling, and again once every ball stopped and the marks faded', () => {
    const c = createTableController(rackBreak({ seed: 3 }), deps);
    expect(c.atRest()).toBe(true);
    c.shoot({ x: 9, y: 0.2 });
    expect(c.atRest()).toBe(false);
    let steps = 0;
    while (!c.atRest() && steps++ < 120 * 60) {
      c.step(c.dt);
      // Never at rest while a ball on the table moves.
      if (c.atRest()) expect(isSettled(c.state)).toBe(true);
    }
    expect(c.atRest()).toBe(true);
    expect(c.state.phase).not.toBe('rolling');
    const lastMark = Math.max(...c.history.marks.map((m) => m.time));
    expect(c.state.time - lastMark).toBeGreaterThanOrEqual(0.6); // MARK_LIFE on the table
  });
});
