/**
 * Cost against the number of balls, log–log, one line per method: how the gas scenes scale.
 * It takes rows of `{ method, n, nsPerSimSecond }` (src/lab/scaling.ts rows carry more
 * fields; only these three are read). A slope of 1 on this chart is cost ∝ n, a slope of 2 is
 * cost ∝ n²: the caption states each method's slope from its first to its last point.
 */
import {
  Chart,
  Legend,
  LinearScale,
  LineController,
  LineElement,
  LogarithmicScale,
  PointElement,
  Tooltip,
  type ChartDataset,
} from 'chart.js';
import { fmt, METHOD_STYLE, timeLabel } from './format';
import { costTick, logBounds, powerOfTen } from './chartData';

Chart.register(
  LineController,
  LineElement,
  PointElement,
  LinearScale,
  LogarithmicScale,
  Legend,
  Tooltip,
);
themeCharts();

/** The page's chart colours and type size (both charts; either may load first). */
export function themeCharts(): void {
  Chart.defaults.color = '#e8eef7';
  Chart.defaults.font.size = 16;
  Chart.defaults.borderColor = '#2c3d5e';
}

export type ScalingRow = Readonly<{ method: string; n: number; nsPerSimSecond: number }>;

export type Series = { method: string; points: { x: number; y: number }[] };

/** One series per method, points sorted by n; rows with a non-positive or non-finite cost are left out. */
export function scalingSeries(rows: readonly ScalingRow[]): Series[] {
  const by = new Map<string, { x: number; y: number }[]>();
  for (const r of rows) {
    if (!(r.n > 0) || !(r.nsPerSimSecond > 0) || !Number.isFinite(r.nsPerSimSecond)) continue;
    let pts = by.get(r.method);
    if (!pts) by.set(r.method, (pts = []));
    pts.push({ x: r.n, y: r.nsPerSimSecond });
  }
  return [...by.entries()].map(([method, points]) => ({
    method,
    points: points.sort((a, b) => a.x - b.x),
  }));
}

/** The slope of log(cost) against log(n) between the first and last points (2 = quadratic). */
export function growthExponent(points: readonly { x: number; y: number }[]): number {
  if (points.length < 2) return NaN;
  const a = points[0]!;
  const b = points[points.length - 1]!;
  return Math.log(b.y / a.y) / Math.log(b.x / a.x);
}

export class ScalingChart {
  private readonly chart: Chart<'line', { x: number; y: number }[]>;
  private drawn: Record<string, number> = {};

  /** Points drawn per method by the last draw. */
  pointsPerMethod(): Record<string, number> {
    return { ...this.drawn };
  }

  constructor(
    canvas: HTMLCanvasElement,
    private readonly caption: HTMLElement,
  ) {
    this.chart = new Chart(canvas, {
      type: 'line',
      data: { datasets: [] },
      options: {
        responsive: true,
        maintainAspectRatio: false,
        animation: false,
        layout: { padding: { top: 12, right: 16 } },
        scales: {
          x: {
            type: 'logarithmic',
            title: { display: true, text: 'number of balls n' },
            ticks: { callback: (v) => (powerOfTen(v) ? String(Number(v)) : '') },
          },
          y: {
            type: 'logarithmic',
            title: { display: true, text: 'computer time per second of play' },
            ticks: { callback: costTick },
          },
        },
        plugins: {
          legend: {
            position: 'bottom',
            labels: { usePointStyle: true, boxWidth: 12, padding: 14 },
          },
          tooltip: {
            callbacks: {
              label: (ctx) => {
                const p = ctx.raw as { x: number; y: number };
                return `${ctx.dataset.label}: n = ${p.x}, ${timeLabel(p.y)} per second of play`;
              },
            },
          },
        },
      },
    });
  }

  draw(rows: readonly ScalingRow[]): void {
    const series = scalingSeries(rows);
    const datasets: ChartDataset<'line', { x: number; y: number }[]>[] = series.map((s) => {
      const st = METHOD_STYLE[s.method as keyof typeof METHOD_STYLE] ?? {
        color: '#e8eef7',
        point: 'circle' as const,
      };
      return {
        label: s.method,
        data: s.points,
        borderColor: st.color,
        backgroundColor: st.color,
        pointStyle: st.point,
        pointRadius: 6,
        borderWidth: 2,
      };
    });
    const xb = logBounds(series.flatMap((s) => s.points.map((p) => p.x)));
    const yb = logBounds(series.flatMap((s) => s.points.map((p) => p.y)));
    Object.assign(this.chart.options.scales!.x!, xb ?? { min: undefined, max: undefined });
    Object.assign(this.chart.options.scales!.y!, yb ?? { min: undefined, max: undefined });
    this.chart.data.datasets = datasets;
    this.chart.update();
    this.drawn = Object.fromEntries(series.map((x) => [x.method, x.points.length]));
    this.caption.textContent =
      series.length === 0
        ? ''
        : 'How fast the cost grows (slope on this chart; 1 means twice the balls cost twice as much, 2 means four times): ' +
          series.map((s) => `${s.method} ${fmt(growthExponent(s.points))}`).join(', ') +
          '.';
  }
}
