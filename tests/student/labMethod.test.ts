/**
 * "Your code" as a lab method (src/student/labMethod.ts): the student's right answers, stepped in
 * the sandbox (harness.js `lab`, here in a vm realm) and measured on the page's side, measure as
 * the lab's own 'discrete' method does (the same failures, the same error to round-off), and a
 * wrong response shows up as the lab's failure kinds.
 */
import { describe, expect, it } from 'vitest';
import { measureCase } from '../../src/lab/run';
import { solveReference } from '../../src/lab/reference';
import { buildScene } from '../../src/lab/scenes';
import {
  type YourCodeScene,
  YOUR_CODE_DT,
  YOUR_CODE_DURATION_SCALE,
  YOUR_CODE_SCENES,
  labRequest,
  measureTrajectory,
  yourCodeScene,
} from '../../src/student/labMethod';
import { compileJavaScript } from '../../src/student/program';
import { startNodeSandbox } from '../app/student/realmNode';
import { SOLUTIONS } from './solutions';

const code = (e: 'isColliding' | 'response', source: string) => {
  const c = compileJavaScript(e, source);
  if (!c.ok) throw new Error(c.message);
  return { exercise: e, code: c.program.code };
};

function measureYourCode(
  id: YourCodeScene,
  speed: number,
  dt: number,
  response = SOLUTIONS.response,
) {
  const sb = startNodeSandbox([
    code('isColliding', SOLUTIONS.isColliding),
    code('response', response),
  ]);
  const reply = sb.send({
    t: 'lab',
    id: 1,
    ...labRequest(yourCodeScene(id, speed), dt),
    runs: 1,
    record: true,
  });
  if (reply?.t !== 'lab' || reply.fault) throw new Error(`no trajectory: ${JSON.stringify(reply)}`);
  return measureTrajectory(id, speed, dt, reply.trajectory!, reply.contacts);
}
const right = undefined;

describe('your code on the lab scenes', () => {
  for (const id of YOUR_CODE_SCENES) {
    it(`${id} at 30 r/s: right answers measure as the lab's discrete method`, () => {
      const mine = measureYourCode(id, 30, YOUR_CODE_DT, right);
      const built = buildScene(id, 30);
      const scene = { ...built, duration: built.duration * YOUR_CODE_DURATION_SCALE };
      const lab = measureCase('discrete', scene, solveReference(scene), YOUR_CODE_DT).metrics;
      expect(mine.tunnels).toBe(lab.tunnels);
      expect(mine.contacts).toBe(lab.contacts);
      expect(Math.abs(mine.positionError - lab.positionError)).toBeLessThanOrEqual(
        1e-9 * Math.max(1, lab.positionError),
      );
    });
  }

  it('the paper wall at 3000 r/s tunnels, as the worksheet’s discrete check does', () => {
    expect(measureYourCode('paper-wall', 3000, YOUR_CODE_DT, right).failure).toBe('tunnel');
  });

  it('a failing case keeps the ball before the failing step, as the lab keeps its own (to open it on Pool)', () => {
    const mine = measureYourCode('paper-wall', 3000, YOUR_CODE_DT, right);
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
    const fine = measureYourCode('paper-wall', 30, YOUR_CODE_DT, right);
    expect(fine.failure).toBe('fine');
    expect([fine.failureBall, fine.failureStep]).toEqual([null, null]);
  });

  it('a response that keeps vf = vi lets the ball out of the bounce house', () => {
    const same = 'function collisionResponse(vi) { return vi; }';
    const r = measureYourCode('bounce-house', 30, YOUR_CODE_DT, same);
    expect(['tunnel', 'escape']).toContain(r.failure);
  });
});
