/**
 * The lab page's "more balls" experiment: the gas scenes of src/lab/scaling.ts
 * (planScaling, measureScalingCase, called in the workers) for every method at the chosen sizes,
 * run on the page's worker pool with progress and a cancel, drawn as cost against n (log–log, one line per
 * method; the chart loads on demand) and listed in a table (the same numbers, without Chart.js).
 */
import { BUILT_IN_METHODS, METHOD_NAMES, type MethodName } from '../../lab/names';
import type { ScalingRow } from '../../lab/scaling';
import { el } from '../dom';
import { fmt, timeLabel } from './format';
import { LazyScalingChart } from './lazyCharts';
import type { RunEnd, WorkerPool } from './workerPool';

/** The sizes offered: quick, medium, and the full set (n = 5000 takes minutes). */
export const SCALING_SIZES: Readonly<Record<string, readonly number[]>> = {
  small: [16, 100],
  medium: [16, 100, 1000],
  all: [16, 100, 1000, 5000],
};

export type ScalingElements = Readonly<{
  sizes: HTMLSelectElement;
  run: HTMLButtonElement;
  cancel: HTMLButtonElement;
  progress: HTMLProgressElement;
  text: HTMLElement;
  canvas: HTMLCanvasElement;
  caption: HTMLElement;
  status: HTMLElement;
  table: HTMLTableSectionElement;
}>;

export class ScalingPanel {
  readonly chart: LazyScalingChart;
  private rows: ScalingRow[] = [];
  private linked: readonly number[] | null = null;
  state: 'idle' | 'running' | 'done' | 'cancelled' | 'failed' = 'idle';

  constructor(
    private readonly els: ScalingElements,
    private readonly pool: WorkerPool,
    /** Called with true when a run starts and false when it ends (the grid controls wait). */
    private readonly onBusy: (busy: boolean) => void,
    private readonly onError: (message: string) => void,
    /** The methods to run (the page's engine choice). */
    private readonly methods: () => readonly MethodName[] = () => BUILT_IN_METHODS,
  ) {
    this.chart = new LazyScalingChart(els.canvas, els.caption, els.status);
    els.run.addEventListener('click', () => this.start());
    els.cancel.addEventListener('click', () => {
      els.text.textContent = 'Cancelling…';
      pool.cancel();
    });
    this.setState('idle');
  }

  /** Rows measured so far (all sizes, all methods). */
  get results(): readonly ScalingRow[] {
    return this.rows;
  }

  /** Enables or disables Run (another run holds the workers). */
  setAvailable(available: boolean): void {
    this.els.run.disabled = !available || this.state === 'running';
  }

  /** Offers `ns` (from the page's `scaling=` parameter) as the chosen sizes. */
  offerSizes(ns: readonly number[]): void {
    this.linked = [...new Set(ns)].sort((a, b) => a - b);
    const opt = new Option(`n = ${this.linked.join(', ')} (from the link)`, 'link', true, true);
    this.els.sizes.add(opt, 0);
    this.els.sizes.value = 'link';
  }

  /** Draws rows that did not come from a run here (the page hook's showScaling). */
  show(rows: readonly ScalingRow[]): void {
    this.rows = [...rows];
    this.redraw();
  }

  private start(): void {
    if (this.pool.running) return;
    const ns =
      this.els.sizes.value === 'link' && this.linked
        ? this.linked
        : (SCALING_SIZES[this.els.sizes.value] ?? SCALING_SIZES.small!);
    this.rows = this.rows.filter((r) => !ns.includes(r.n));
    this.setState('running');
    this.onBusy(true);
    this.els.progress.value = 0;
    const methods = this.methods();
    this.els.progress.max = ns.length * methods.length;
    this.els.text.textContent = `Starting ${this.pool.size} worker${this.pool.size === 1 ? '' : 's'}…`;
    this.pool.runScaling(ns, methods, {
      onRow: (row, done, total) => {
        this.rows.push(row);
        this.els.progress.value = done;
        this.els.text.textContent = `${done} / ${total} cases (n = ${row.n}, ${row.method})`;
        this.redraw();
      },
      onEnd: (end: RunEnd) => {
        if (end.message) this.onError(end.message);
        this.els.text.textContent =
          end.state === 'done'
            ? `Done: ${end.count} cases.`
            : end.state === 'cancelled'
              ? `Cancelled after ${end.count} cases; they stay on the chart.`
              : 'Stopped by an error.';
        this.setState(end.state);
        this.onBusy(false);
        this.redraw();
      },
    });
  }

  private setState(state: ScalingPanel['state']): void {
    this.state = state;
    document.body.dataset.scalingState = state;
    this.els.run.disabled = state === 'running';
    this.els.cancel.disabled = state !== 'running';
    this.els.sizes.disabled = state === 'running';
  }

  private redraw(): void {
    const order = (m: string) => METHOD_NAMES.indexOf(m as (typeof METHOD_NAMES)[number]);
    const rows = this.rows.slice().sort((a, b) => order(a.method) - order(b.method) || a.n - b.n);
    this.chart.draw(rows);
    this.els.table.replaceChildren(
      ...rows.map((r) =>
        el('tr', {}, [
          el('td', { text: r.method }),
          el('td', { text: String(r.n) }),
          el('td', { text: r.error ? `error: ${r.error}` : timeLabel(r.nsPerSimSecond) }),
          el('td', { text: r.contacts > 0 ? fmt(r.contactsPerSecond) : '—' }),
          el('td', { text: r.maxOverlap > 1e-9 ? fmt(r.maxOverlap) : 'none' }),
          el('td', { text: String(r.escapes) }),
          el('td', { text: fmt(r.energyDrift) }),
        ]),
      ),
    );
  }
}
