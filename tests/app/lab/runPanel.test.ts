/**
 * The lab's run panel on an injected clock: which figure each grid shows (none, then the
 * page-thread calibration, then the probe from the page's own workers, then the last run here),
 * the visible line matching the chosen option, and the time left during a run from the work
 * done, so a slow job finished first does not promise a quick end. Stand-in elements, no DOM.
 */
import { describe, expect, it } from 'vitest';
import { gridSeconds, JOB_WORK, probeSpeed } from '../../../src/app/lab/estimates';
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
  it('shows no figure, then the calibration, then the probe, which replaces it', () => {
    const { p, options, line } = panel();
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('none');
    expect(line.textContent).toBe('This experiment: 24 cases, timing this machine….');
    p.setCalibration({ stepsPerSecond: 6e5, measuredMs: 200, chunks: 40 });
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('calibration');
    // 6e5 steps per second is one probe per second (PROBE_STEPS), and the run would wait for it.
    const plan = planFor('scene', 'paper-wall');
    const cold = gridSeconds('scene', plan, { unitMs: 1000, startMs: 1000 }, 2);
    expect(Number(options[0]!.dataset.estimate)).toBeCloseTo(cold, 9);
    p.setProbe(4000);
    p.label('paper-wall');
    expect(options[0]!.dataset.source).toBe('probe');
    const warm = gridSeconds('scene', plan, probeSpeed(4000)!, 2);
    expect(Number(options[0]!.dataset.estimate)).toBeCloseTo(warm, 9);
    // The option and the visible line say the same figure.
    expect(options[0]!.textContent).toMatch(/\(24 cases, \d+ s, from a test run here\)$/);
    expect(line.textContent).toBe(
      `This experiment: 24 cases, ${Math.round(warm)} s, from a test run here.`,
    );
  });

  it('a probe that gave no time keeps the figure there was', () => {
    const { p, options } = panel();
    p.setCalibration({ stepsPerSecond: 6e5, measuredMs: 200, chunks: 40 });
    p.setProbe(NaN);
    p.label('pong');
    expect(options[0]!.dataset.source).toBe('calibration');
    expect(Number.isFinite(Number(options[0]!.dataset.estimate))).toBe(true);
  });

  it('says the time left from the work done, weighing each case by its job', () => {
    const { p, text, advance } = panel();
    p.setProbe(1000);
    p.start(24, 'pool-break');
    const [slow, fast] = JOB_WORK['pool-break'];
    // The slow job's twelve cases arrive first, one a second.
    for (let k = 1; k <= 12; k++) {
      advance(1000);
      p.step(k, 24, 'pool-break, swept', 'pool-break@30');
    }
    // 12 s for `slow` work: the fast job's `fast` work is 12·fast/slow s more.
    const left = (12 / slow) * fast;
    expect(text.textContent).toBe(`12 / 24 cases (pool-break, swept), ${Math.round(left)} s left`);
    // Counting cases alone would have said 12 s.
    expect(Math.round(left)).not.toBe(12);
    advance(500);
    p.step(24, 24, 'pool-break, swept', 'pool-break@3000');
    expect(text.textContent).toMatch(/, under a second left$/);
  });

  it('says nothing of the time left before three cases are in', () => {
    const { p, text, advance } = panel();
    p.start(24, 'pong');
    advance(2000);
    p.step(2, 24, 'pong, discrete', 'pong@30');
    expect(text.textContent).toBe('2 / 24 cases (pong, discrete)');
  });
});
