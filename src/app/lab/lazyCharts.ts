/**
 * The lab's two charts, loaded on demand: Chart.js (about 200 KB before compression) is fetched
 * the first time a chart has something to draw, so the page meets the same weight budget as the
 * others before anyone presses Run (tests/e2e/weight.test.ts). Until it arrives the chart box
 * says so and the points table (chartData.ts, no Chart.js) already holds every result; if the
 * chunk cannot be loaded (offline on a first visit, a blocked file) the box says that, opens the
 * table, and the maps and goals work as before.
 */
import { el } from '../dom';
import { chartPoints, drawPointsTable, type PointRow } from './chartData';
import type { CostChart } from './costChart';
import type { ScalingChart, ScalingRow } from './scalingChart';

export type ChartState = 'idle' | 'loading' | 'ready' | 'failed';

export type CostChartElements = Readonly<{
  canvas: HTMLCanvasElement;
  legend: HTMLElement;
  tip: HTMLElement;
  table: HTMLTableSectionElement;
  /** The message over the empty chart (its text is replaced). */
  empty: HTMLElement;
  /** The points table's <details>, opened when the chart cannot load. */
  details: HTMLDetailsElement | null;
}>;

const NO_RESULTS = 'No results yet. Press Run to measure every method on this machine.';

function failText(err: unknown, where: string): string {
  const why = err instanceof Error ? err.message : String(err);
  return `The chart could not be loaded (${why.slice(0, 160)}). Every result is still ${where}; reload the page to try again.`;
}

/** The cost-against-error chart behind a dynamic import. */
export class LazyCostChart {
  state: ChartState = 'idle';
  private chart: CostChart | null = null;
  private rows: readonly PointRow[] = [];

  constructor(
    private readonly els: CostChartElements,
    private readonly load: () => Promise<typeof import('./costChart')> = () =>
      import('./costChart'),
  ) {
    this.message(NO_RESULTS);
  }

  /** Draws one scene's rows (the lab's and "your code"): the table at once, the chart once Chart.js is here. */
  draw(rows: readonly PointRow[]): void {
    this.rows = rows;
    const points = [...chartPoints(rows).values()].flat();
    drawPointsTable(this.els.table, points);
    if (this.state === 'failed') return;
    if (points.length === 0) {
      this.chart?.draw(rows);
      this.message(NO_RESULTS);
      return;
    }
    if (this.chart) {
      this.chart.draw(rows);
      this.message(null);
      return;
    }
    this.message('Loading the chart…');
    if (this.state === 'loading') return;
    this.state = 'loading';
    this.load().then(
      (m) => {
        const { canvas, legend, tip } = this.els;
        this.chart = new m.CostChart(canvas, legend, tip);
        this.state = 'ready';
        this.draw(this.rows);
      },
      (err: unknown) => {
        this.state = 'failed';
        this.message(failText(err, 'in the table below and in the maps'));
        this.els.empty.dataset.failed = 'true';
        if (this.els.details) this.els.details.open = true;
      },
    );
  }

  /** Points drawn on the canvas (0 until the chart has loaded). */
  get pointCount(): number {
    return this.chart?.pointCount ?? 0;
  }

  layout(): ReturnType<CostChart['layout']> | null {
    return this.chart?.layout() ?? null;
  }

  hoverPoint(index: number): boolean {
    return this.chart?.hoverPoint(index) ?? false;
  }

  private message(text: string | null): void {
    this.els.empty.hidden = text === null;
    if (text !== null) this.els.empty.replaceChildren(el('span', { text }));
  }
}

/** The cost-against-n chart behind the same dynamic import. */
export class LazyScalingChart {
  state: ChartState = 'idle';
  private chart: ScalingChart | null = null;
  private rows: readonly ScalingRow[] = [];

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly caption: HTMLElement,
    private readonly status: HTMLElement,
    private readonly load: () => Promise<typeof import('./scalingChart')> = () =>
      import('./scalingChart'),
  ) {}

  draw(rows: readonly ScalingRow[]): void {
    this.rows = rows;
    if (this.chart) {
      this.chart.draw(rows);
      this.status.hidden = true;
      return;
    }
    if (rows.length === 0 || this.state !== 'idle') return;
    this.state = 'loading';
    this.status.hidden = false;
    this.status.textContent = 'Loading the chart…';
    this.load().then(
      (m) => {
        this.chart = new m.ScalingChart(this.canvas, this.caption);
        this.state = 'ready';
        this.draw(this.rows);
      },
      (err: unknown) => {
        this.state = 'failed';
        this.status.textContent = failText(err, 'in the table below');
        this.status.dataset.failed = 'true';
      },
    );
  }

  /** Points drawn per method (for tests). */
  pointsPerMethod(): Record<string, number> {
    return this.chart?.pointsPerMethod() ?? {};
  }
}
