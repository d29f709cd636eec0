/**
 * The lab's run panel on an injected clock: which figure each grid shows (none, then the
 * page-thread calibration, then the probe from the page's own workers, then the last run here),
 * the visible line matching the chosen option, and the time left during a run from the work
 * done, so a slow job finished first does not promise a quick end. Stand-in elements, no DOM.
 */
import { describe, expect, it } from 'vitest';
import {
  gridSeconds,
  JOB_WORK,
  PROBE_STEPS,
  PROBE_WAIT_UNITS,
} from '../../../src/app/lab/estimates';
import { planFor, RunPanel } from '../../../src/app/lab/runPanel';

type Opt = { value: string; selected: boolean; textContent: string; dataset: DOMStringMap };

function panel(kind = 'scene') {
  let t = 0;
  const options: Opt[] = ['scene', 'quick', 'maps', 'full'].map((value) => ({
    value,
    selected: value === kind,
    textContent: '',
    dataset: {},
  }));
  const select = { value: kind, options } as unknown as HTMLSelectElement;
  const progress = { value: 0, max: 1 } as HTMLProgressElement;
  const text = { textContent: '' } as HTMLElement;
  const line = { textContent: '' } as HTMLElement;
  const p = new RunPanel(select, progress, text, 2, line, () => t);
  return { p, options, text, line, advance: (ms: number) => (t += ms) };
}

describe('RunPanel estimates', () => {
  it('shows no figure before the probe, whatever the calibration says, then the probe', () => {
    // The page-thread calibration ran 1.7-3.7x high on a quiet machine and spread tenfold on a
    // busy one, so the options wait for the probe rather than show its figure.
    const { p, options, line } = panel();
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('none');
    expect(line.textContent).toBe('This experiment: 24 cases, timed when you use the controls.');
    p.setCalibration({ stepsPerSecond: PROBE_STEPS, measuredMs: 200, chunks: 40 });
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('none');
    expect(options[0]!.dataset.estimate).toBe('');
    p.setProbing();
    p.label('paper-wall');
    expect(line.textContent).toBe('This experiment: 24 cases, timing this machine….');
    p.setProbe({ compileMs: [[6000], [6200]], timedMs: [[4000], [4200]] });
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('probe');
    const plan = planFor('scene', 'paper-wall');
    const warm = gridSeconds('scene', plan, { unitMs: 5100, startMs: 0 }, 2);
    expect(Number(options[0]!.dataset.estimate)).toBeCloseTo(warm, 9);
    // The option and the visible line say the same figure.
    expect(options[0]!.textContent).toMatch(/\(24 cases, \d+ s, from a test run here\)$/);
    expect(line.textContent).toBe(
      `This experiment: 24 cases, ${Math.round(warm)} s, from a test run here.`,
    );
  });

  it('a probe that failed lets the calibration stand in, a run waiting for the probe first', () => {
    const { p, options } = panel();
    p.setCalibration({ stepsPerSecond: PROBE_STEPS, measuredMs: 200, chunks: 40 });
    p.setProbing();
    p.setProbeFailed();
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('calibration');
    // PROBE_STEPS steps per second is a probe unit a second, and a run would wait for the whole
    // probe (PROBE_WAIT_UNITS).
    const plan = planFor('scene', 'paper-wall');
    const cold = gridSeconds('scene', plan, { unitMs: 1000, startMs: 1000 * PROBE_WAIT_UNITS }, 2);
    expect(Number(options[0]!.dataset.estimate)).toBeCloseTo(cold, 9);
    // With no calibration either, the options say so.
    const bare = panel();
    bare.p.setProbeFailed();
    bare.p.label('paper-wall');
    expect(bare.line.textContent).toBe('This experiment: 24 cases, time unknown.');
  });

  it('a probe that gave no time keeps the figure there was', () => {
    const { p, options } = panel();
    p.setCalibration({ stepsPerSecond: 6e5, measuredMs: 200, chunks: 40 });
    const broken = [
      { compileMs: [], timedMs: [] },
      { compileMs: [[NaN]], timedMs: [[-1]] },
      { compileMs: [[Infinity]], timedMs: [['x']] },
      NaN,
      null,
    ];
    for (const bad of broken) {
      p.setProbe(bad as never);
      p.label('pong');
      expect(options[0]!.dataset.source).toBe('calibration');
      expect(Number.isFinite(Number(options[0]!.dataset.estimate))).toBe(true);
    }
    // A good probe, then a broken one: the good one stays.
    p.setProbe({ compileMs: [[500]], timedMs: [[500]] });
    p.setProbe({ compileMs: [[NaN]], timedMs: [[NaN]] });
    p.label('pong');
    expect(options[0]!.dataset.source).toBe('probe');
  });

  it("says the time left from the run's own jobs: their work left on the workers", () => {
    const { p, text, advance } = panel();
    p.setProbe({ compileMs: [[1000]], timedMs: [[1000]] });
    p.start(24, 'pool-break');
    const [slow, fast] = JOB_WORK['pool-break'];
    // Both workers busy for 12 s: the slow job's twelve cases come one a second, the fast
    // job's first six one every two seconds.
    let done = 0;
    for (let k = 1; k <= 12; k++) {
      advance(1000);
      p.step(++done, 24, 'pool-break, swept', 'pool-break@30');
      if (k % 2 === 0) p.step(++done, 24, 'pool-break, swept', 'pool-break@3000');
    }
    // 24 busy worker-seconds for slow + fast/2 units; the fast job's last half runs alone.
    const left = (fast / 2) * (24 / (slow + fast / 2));
    expect(text.textContent).toBe(`18 / 24 cases (pool-break, swept), ${Math.round(left)} s left`);
    // The work left over both workers (the lone last job shared) would have said half of it.
    expect(Math.round(left / 2)).not.toBe(Math.round(left));
    advance(500);
    p.step(24, 24, 'pool-break, swept', 'pool-break@3000');
    expect(text.textContent).toMatch(/, under a second left$/);
  });

  it('a case of a job the grid does not have, or past its count, moves no figure to NaN', () => {
    const { p, text, advance } = panel();
    p.start(24, 'pong');
    for (let k = 1; k <= 20; k++) {
      advance(100);
      p.step(k, 24, 'pong, discrete', k % 2 ? 'nowhere@1' : 'pong@30');
    }
    expect(text.textContent).toMatch(
      /^20 \/ 24 cases \(pong, discrete\)(, (\d+ s|under a second) left)?$/,
    );
  });

  it('says nothing of the time left before three cases are in', () => {
    const { p, text, advance } = panel();
    p.start(24, 'pong');
    advance(2000);
    p.step(2, 24, 'pong, discrete', 'pong@30');
    expect(text.textContent).toBe('2 / 24 cases (pong, discrete)');
  });
});
