/**
 * "Your code" as a lab method (src/student/labMethod.ts): the student's right answers step a lab
 * scene as the lab's own 'discrete' method does (the same failures, the same error to round-off),
 * and a wrong response shows up as the lab's failure kinds.
 */
import { describe, expect, it } from 'vitest';
import { measureCase } from '../../src/lab/run';
import { solveReference } from '../../src/lab/reference';
import { buildScene } from '../../src/lab/scenes';
import {
  YOUR_CODE_DT,
  YOUR_CODE_DURATION_SCALE,
  YOUR_CODE_SCENES,
  measureYourCode,
} from '../../src/student/labMethod';
import { studentHooks } from '../../src/student/worksheetPlay';
import { SOLUTIONS, load } from './solutions';

const use = ['isColliding', 'response'] as const;
const right = studentHooks(
  {
    isColliding: load('isColliding', SOLUTIONS.isColliding),
    response: load('response', SOLUTIONS.response),
  },
  use,
  () => null,
);

describe('your code on the lab scenes', () => {
  for (const id of YOUR_CODE_SCENES) {
    it(`${id} at 30 r/s: right answers measure as the lab's discrete method`, () => {
      const mine = measureYourCode(id, 30, YOUR_CODE_DT, right, () => performance.now());
      const built = buildScene(id, 30);
      const scene = { ...built, duration: built.duration * YOUR_CODE_DURATION_SCALE };
      const lab = measureCase('discrete', scene, solveReference(scene), YOUR_CODE_DT).metrics;
      expect(mine.tunnels).toBe(lab.tunnels);
      expect(mine.contacts).toBe(lab.contacts);
      expect(Math.abs(mine.positionError - lab.positionError)).toBeLessThanOrEqual(
        1e-9 * Math.max(1, lab.positionError),
      );
      expect(mine.nsPerSimSecond).toBeGreaterThan(0);
    });
  }

  it('the paper wall at 3000 r/s tunnels, as the worksheet’s discrete check does', () => {
    expect(
      measureYourCode('paper-wall', 3000, YOUR_CODE_DT, right, () => performance.now()).failure,
    ).toBe('tunnel');
  });

  it('a failing case keeps the ball before the failing step, as the lab keeps its own (to open it on Pool)', () => {
    const mine = measureYourCode('paper-wall', 3000, YOUR_CODE_DT, right, () => performance.now());
    const built = buildScene('paper-wall', 3000);
    const scene = { ...built, duration: built.duration * YOUR_CODE_DURATION_SCALE };
    const lab = measureCase('discrete', scene, solveReference(scene), YOUR_CODE_DT).failure!;
    expect(mine.failureStep).toBe(lab.step);
    expect(mine.failureBall).toEqual(lab.before[0]);
    // One worksheet step from that ball (move by v·dt) crosses the wall: the tunnel is that step.
    const b = mine.failureBall!;
    const wall = scene.walls.find((w) => w.a.x === w.b.x)!;
    const side = (x: number) => Math.sign(x - wall.a.x);
    expect(side(b.position.x + b.velocity.x * YOUR_CODE_DT)).toBe(-side(b.position.x));
    // A case that does not fail has none.
    const fine = measureYourCode('paper-wall', 30, YOUR_CODE_DT, right, () => performance.now());
    expect(fine.failure).toBe('fine');
    expect([fine.failureBall, fine.failureStep]).toEqual([null, null]);
  });

  it('a response that keeps vf = vi lets the ball out of the bounce house', () => {
    const same = studentHooks(
      { isColliding: load('isColliding', SOLUTIONS.isColliding), response: (vi: unknown) => vi },
      use,
      () => null,
    );
    const r = measureYourCode('bounce-house', 30, YOUR_CODE_DT, same, () => performance.now());
    expect(['tunnel', 'escape']).toContain(r.failure);
  });
});
