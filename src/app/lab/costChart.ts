/**
 * The cost-against-error chart (Chart.js, log–log): one series per method and one for "your
 * code" (the student's functions, drawn on top as ▼), failed cases hollow, the Pareto front as a
 * dashed line, a legend of buttons outside the canvas (so no point ever sits under it, and it
 * wraps on a phone), and an HTML tooltip that says each point's speed, step and failure. The
 * axes are fitted to the data with a margin, so no point is clipped at an edge. The same points
 * as a table, for keyboard and screen-reader users, are drawn without Chart.js (chartData.ts):
 * this module is loaded on demand (src/app/lab/lazyCharts.ts).
 */
import {
  Chart,
  LinearScale,
  LineController,
  LineElement,
  LogarithmicScale,
  PointElement,
  ScatterController,
  Tooltip,
  type ChartDataset,
  type TooltipModel,
} from 'chart.js';
import { ALL_METHODS } from '../../lab/plans';
import {
  chartPoints,
  costTick,
  describePoint,
  errorTick,
  failureOf,
  logBounds,
  paretoFront,
  type ChartPoint,
  type PointRow,
} from './chartData';
import { type Series, SERIES_STYLE, YOUR_CODE } from './format';
import { themeCharts } from './scalingChart';
import { el } from '../dom';

Chart.register(
  ScatterController,
  LineController,
  LinearScale,
  LogarithmicScale,
  PointElement,
  LineElement,
  Tooltip,
);
themeCharts();

const POINT_RADIUS = 7;
/** A failed case's fill: none (the point's outline keeps its series' colour). */
const HOLLOW = 'rgba(0, 0, 0, 0)';

/** The legend's text symbol for a series' point style (▼ for a triangle turned over). */
function shapeText(st: { point: unknown; rotation?: number }): string {
  if (st.point === 'triangle' && st.rotation === 180) return '▼';
  if (st.point === 'triangle' && st.rotation === 90) return '▶';
  if (st.point === 'rectRounded' && st.rotation === 45) return '◈';
  return SHAPE_TEXT[String(st.point)] ?? '●';
}

const SHAPE_TEXT: Record<string, string> = {
  circle: '●',
  rect: '■',
  triangle: '▲',
  star: '★',
  rectRot: '◆',
  cross: '✚',
  crossRot: '✖',
  rectRounded: '▣',
};

export class CostChart {
  private readonly chart: Chart<'scatter' | 'line', ChartPoint[]>;
  private readonly hidden = new Set<string>();
  private points: ChartPoint[] = [];

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly legend: HTMLElement,
    private readonly tip: HTMLElement,
  ) {
    this.chart = new Chart(canvas, {
      type: 'scatter',
      data: { datasets: [] },
      options: {
        responsive: true,
        maintainAspectRatio: false,
        animation: false,
        layout: { padding: { top: 12, right: 16 } },
        // Right and low is good: the error axis runs from large (left) to exact (right).
        scales: {
          x: {
            type: 'logarithmic',
            reverse: true,
            title: { display: true, text: 'how far off the ball ends, in radii  (more exact →)' },
            ticks: { callback: errorTick, autoSkip: true, maxRotation: 0 },
          },
          y: {
            type: 'logarithmic',
            title: { display: true, text: 'computer time per second of play' },
            ticks: { callback: costTick },
          },
        },
        // A point opens its case on the Pool page, as a map cell does.
        onClick: (_e, found) => {
          const href = this.rowAt(found[0])?.href;
          if (href) window.location.assign(href);
        },
        onHover: (_e, found) => {
          this.canvas.style.cursor = this.rowAt(found[0])?.href ? 'pointer' : '';
        },
        plugins: {
          // The legend is the list of buttons above the canvas (src/app/lab/costChart.ts drawLegend).
          legend: { display: false },
          tooltip: {
            enabled: false,
            external: (ctx) => this.showTip(ctx.tooltip),
          },
        },
      },
    });
  }

  /**
   * Draws the points of `rows` (one scene's cases: the lab's rows, and "your code" rows as
   * yourCodePointRow makes them). A case that failed is drawn hollow: its error is then the
   * failure's, and the maps below the chart say which failure it was.
   */
  draw(rows: readonly PointRow[]): void {
    const all: ChartPoint[] = [];
    const datasets: ChartDataset<'scatter' | 'line', ChartPoint[]>[] = [];
    const bySeries = chartPoints(rows);
    for (const m of [...ALL_METHODS, YOUR_CODE] as const) {
      const pts = bySeries.get(m) ?? [];
      if (pts.length === 0) continue;
      all.push(...pts);
      const st = SERIES_STYLE[m];
      const mine = m === YOUR_CODE;
      datasets.push({
        type: 'scatter',
        label: m,
        data: pts,
        hidden: this.hidden.has(m),
        backgroundColor: st.color,
        pointBackgroundColor: pts.map((p) => (failureOf(p.row) === 'fine' ? st.color : HOLLOW)),
        borderColor: st.color,
        pointBorderWidth: 2,
        pointStyle: st.point,
        pointRotation: st.rotation ?? 0,
        pointRadius: mine ? POINT_RADIUS + 2 : POINT_RADIUS,
        pointHoverRadius: mine ? 12 : 10,
        // Chart.js draws a lower `order` later, so the student's points are never under others.
        order: mine ? -1 : 0,
      });
    }
    if (all.length > 1) {
      datasets.push({
        type: 'line',
        label: 'Pareto front',
        data: paretoFront(all),
        hidden: this.hidden.has('Pareto front'),
        borderColor: '#ffd166',
        backgroundColor: 'rgba(255, 209, 102, 0)',
        borderDash: [8, 6],
        borderWidth: 3,
        // A ring around each front case, so a front of one point still shows.
        pointRadius: 13,
        pointHoverRadius: 15,
        pointBorderWidth: 3,
        pointStyle: 'circle',
      });
    }
    this.points = all;
    const xb = logBounds(all.map((p) => p.x));
    const yb = logBounds(all.map((p) => p.y));
    const scales = this.chart.options.scales!;
    Object.assign(scales.x!, xb ?? { min: undefined, max: undefined });
    Object.assign(scales.y!, yb ?? { min: undefined, max: undefined });
    this.chart.data.datasets = datasets;
    this.chart.update();
    this.tip.hidden = true;
    this.drawLegend(datasets);
  }

  /** Every drawn point's centre in canvas CSS pixels and the plot area (for tests). */
  layout(): {
    area: { left: number; right: number; top: number; bottom: number };
    points: { x: number; y: number; method: string; href: string | null }[];
    radius: number;
  } {
    const a = this.chart.chartArea;
    const points: { x: number; y: number; method: string; href: string | null }[] = [];
    this.chart.data.datasets.forEach((ds, i) => {
      if (ds.type === 'line' || !this.chart.isDatasetVisible(i)) return;
      this.chart.getDatasetMeta(i).data.forEach((e, k) => {
        const href = this.rowAt({ datasetIndex: i, index: k })?.href ?? null;
        points.push({ x: e.x, y: e.y, method: ds.label ?? '', href });
      });
    });
    return {
      area: { left: a.left, right: a.right, top: a.top, bottom: a.bottom },
      points,
      radius: POINT_RADIUS,
    };
  }

  /** The case under a chart element (a point of a method, or of the front), if any. */
  private rowAt(found: { datasetIndex: number; index: number } | undefined): PointRow | null {
    if (!found) return null;
    const data = this.chart.data.datasets[found.datasetIndex]?.data;
    return data?.[found.index]?.row ?? null;
  }

  /** Shows the tooltip of the `index`-th drawn point (as a hover would; for keyboard and tests). */
  hoverPoint(index: number): boolean {
    let k = index;
    for (let i = 0; i < this.chart.data.datasets.length; i++) {
      const ds = this.chart.data.datasets[i]!;
      if (ds.type === 'line' || !this.chart.isDatasetVisible(i)) continue;
      const n = this.chart.getDatasetMeta(i).data.length;
      if (k < n) {
        const e = this.chart.getDatasetMeta(i).data[k]!;
        this.chart.tooltip?.setActiveElements([{ datasetIndex: i, index: k }], { x: e.x, y: e.y });
        this.chart.update();
        return true;
      }
      k -= n;
    }
    return false;
  }

  private showTip(tooltip: TooltipModel<'scatter' | 'line'>): void {
    const dp = tooltip.dataPoints?.[0];
    const row = (dp?.raw as ChartPoint | undefined)?.row;
    if (tooltip.opacity === 0 || !row) {
      this.tip.hidden = true;
      return;
    }
    const d = describePoint(row);
    this.tip.replaceChildren(
      el('strong', {
        text: dp?.dataset.label === 'Pareto front' ? `${d.title} (on the front)` : d.title,
      }),
      ...d.lines.map((line) => el('span', { text: line })),
    );
    this.tip.dataset.failure = failureOf(row);
    this.tip.hidden = false;
    // Keep the box inside the chart: flip it to the left of the point near the right edge.
    const box = this.canvas.parentElement!.getBoundingClientRect();
    const w = this.tip.offsetWidth;
    const h = this.tip.offsetHeight;
    const left =
      tooltip.caretX + 16 + w > box.width ? tooltip.caretX - 16 - w : tooltip.caretX + 16;
    const top = Math.min(Math.max(0, tooltip.caretY - h / 2), Math.max(0, box.height - h));
    this.tip.style.left = `${Math.max(0, left)}px`;
    this.tip.style.top = `${top}px`;
  }

  private drawLegend(datasets: ChartDataset<'scatter' | 'line', ChartPoint[]>[]): void {
    this.legend.replaceChildren();
    datasets.forEach((ds, i) => {
      const label = ds.label ?? '';
      const isFront = ds.type === 'line';
      const st = isFront ? { color: '#ffd166', point: 'circle' } : SERIES_STYLE[label as Series];
      const shown = !this.hidden.has(label);
      const swatch = el('span', {
        className: 'swatch',
        text: isFront ? '◌' : shapeText(st),
        attrs: { 'aria-hidden': 'true' },
      });
      swatch.style.color = st.color;
      const button = el('button', { attrs: { type: 'button', 'aria-pressed': String(shown) } }, [
        swatch,
        isFront ? 'Pareto front' : label,
      ]);
      button.title = shown ? `Hide ${label}` : `Show ${label}`;
      button.addEventListener('click', () => {
        if (this.hidden.has(label)) this.hidden.delete(label);
        else this.hidden.add(label);
        this.chart.setDatasetVisibility(i, !this.hidden.has(label));
        this.chart.update();
        button.setAttribute('aria-pressed', String(!this.hidden.has(label)));
        button.title = this.hidden.has(label) ? `Show ${label}` : `Hide ${label}`;
      });
      this.legend.append(el('li', {}, [button]));
    });
  }

  get pointCount(): number {
    return this.points.length;
  }
}
