/**
 * lab.html: wiring only. The experiments (src/lab) run in a Web Worker; this file sends the plan,
 * shows progress, and draws what comes back: the cost-against-error chart (Chart.js), one
 * stability map per method, the targets, and the scenes' models.
 */
import {
  Chart,
  Legend,
  LinearScale,
  LineController,
  LineElement,
  LogarithmicScale,
  PointElement,
  ScatterController,
  Title,
  Tooltip,
  type ChartDataset,
  type PointStyle,
} from 'chart.js';
import { debuggerCase } from '../../lab/caseLink';
import type { MethodName } from '../../lab/methods';
import type { Failure } from '../../lab/metrics';
import { ALL_METHODS, FULL_PLAN, mapsPlan, QUICK_PLAN, type GridPlan } from '../../lab/plans';
import type { Row } from '../../lab/run';
import { buildScene, SCENE_IDS, type SceneId } from '../../lab/scenes';
import { summarise } from '../../lab/summary';
import type { WorkerReply, WorkerRequest } from '../../lab/worker';
import { showNotice } from '../notice';
import { encodeWorksheetUrl } from '../poolUrl';
import { offerOffline } from '../offline';
offerOffline();

Chart.register(
  ScatterController,
  LineController,
  LinearScale,
  LogarithmicScale,
  PointElement,
  LineElement,
  Legend,
  Tooltip,
  Title,
);

/** Colours and point shapes per method: shape and colour both differ, for colour-blind readers. */
const STYLE: Record<MethodName, { color: string; point: PointStyle }> = {
  discrete: { color: '#ef476f', point: 'circle' },
  pushout: { color: '#f78c6b', point: 'rect' },
  'substep-2': { color: '#d0bfff', point: 'triangle' },
  'substep-4': { color: '#b197fc', point: 'triangle' },
  'substep-8': { color: '#9775fa', point: 'triangle' },
  'substep-16': { color: '#7950f2', point: 'triangle' },
  swept: { color: '#06d6a0', point: 'star' },
  auto: { color: '#4cc9f0', point: 'rectRot' },
  'matter-js': { color: '#f1f3f5', point: 'cross' },
  'matter-js-substep': { color: '#adb5bd', point: 'crossRot' },
  planck: { color: '#ff922b', point: 'rectRounded' },
  'planck-bullet': { color: '#ffc078', point: 'rectRounded' },
};

/** Okabe–Ito colours (safe for colour-blind readers) plus a letter, so no cell relies on colour. */
const FAILURES: Record<Failure | 'error', { color: string; mark: string; label: string }> = {
  tunnel: { color: '#D55E00', mark: 'T', label: 'tunnel (crossed a wall)' },
  escape: { color: '#E69F00', mark: 'O', label: 'escape (left the table)' },
  sticking: { color: '#CC79A7', mark: 'S', label: 'sticking (same wall again)' },
  energy: { color: '#F0E442', mark: 'E', label: 'energy error (> 1e-6)' },
  fine: { color: '#009E73', mark: '✓', label: 'fine' },
  error: { color: '#6c757d', mark: '!', label: 'method threw' },
};

/** Errors of 0 cannot sit on a log axis: they are drawn at this floor. */
const ERROR_FLOOR = 1e-16;

function byId<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`lab.html is missing #${id}`);
  return el as T;
}

const gridSelect = byId<HTMLSelectElement>('grid');
const sceneSelect = byId<HTMLSelectElement>('scene');
const runButton = byId<HTMLButtonElement>('run');
const cancelButton = byId<HTMLButtonElement>('cancel');
const progress = byId<HTMLProgressElement>('progress');
const progressText = byId<HTMLSpanElement>('progress-text');
const sceneAbout = byId<HTMLParagraphElement>('scene-about');
const mapsBox = byId<HTMLDivElement>('maps');
const targetsList = byId<HTMLUListElement>('targets');

const rows = new Map<string, Row>();
const keyOf = (r: Pick<Row, 'scene' | 'method' | 'speed' | 'dt'>) =>
  `${r.scene}|${r.method}|${r.speed}|${r.dt}`;

function setState(state: 'idle' | 'running' | 'done' | 'cancelled' | 'failed'): void {
  document.body.dataset.labState = state;
  const running = state === 'running';
  runButton.disabled = running;
  cancelButton.disabled = !running;
  gridSelect.disabled = running;
}

function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-2 ? x.toExponential(1) : String(Number(x.toPrecision(3)));
}

function dtLabel(dt: number): string {
  const inv = 1 / dt;
  return Math.abs(inv - Math.round(inv)) < 1e-9 ? `1/${Math.round(inv)} s` : `${fmt(dt)} s`;
}

// --- scenes -----------------------------------------------------------------------------------

for (const id of SCENE_IDS) {
  const s = buildScene(id, 0);
  sceneSelect.add(new Option(s.title, id));
  const tr = document.createElement('tr');
  for (const text of [s.title, s.models, s.notModelled]) {
    const td = document.createElement(text === s.title ? 'th' : 'td');
    if (text === s.title) td.setAttribute('scope', 'row');
    td.textContent = text;
    tr.append(td);
  }
  byId<HTMLTableSectionElement>('scenes').append(tr);
}

function selectedScene(): SceneId {
  return sceneSelect.value as SceneId;
}

// --- legend -----------------------------------------------------------------------------------

for (const f of Object.values(FAILURES)) {
  const li = document.createElement('li');
  const sw = document.createElement('span');
  sw.className = 'cell';
  sw.style.background = f.color;
  sw.textContent = f.mark;
  sw.setAttribute('aria-hidden', 'true');
  li.append(sw, ` ${f.mark} = ${f.label}`);
  byId('legend').append(li);
}

// --- chart ------------------------------------------------------------------------------------

Chart.defaults.color = '#e8eef7';
Chart.defaults.font.size = 16;
Chart.defaults.borderColor = '#2c3d5e';

type Point = { x: number; y: number; row: Row };

/** Log-axis labels at powers of ten only, as 1e-12 … 1e6; other ticks stay unlabelled. */
function powerOfTen(value: number | string): string {
  const l = Math.log10(Number(value));
  return Math.abs(l - Math.round(l)) < 1e-9 ? `1e${Math.round(l)}` : '';
}

const chart = new Chart(byId<HTMLCanvasElement>('chart'), {
  type: 'scatter',
  data: { datasets: [] },
  options: {
    responsive: true,
    maintainAspectRatio: false,
    animation: false,
    scales: {
      x: {
        type: 'logarithmic',
        title: { display: true, text: 'max position error / radius (1e-16 = exact)' },
        ticks: { callback: powerOfTen, autoSkip: true, maxRotation: 0 },
      },
      y: {
        type: 'logarithmic',
        title: { display: true, text: 'ns per simulated second' },
        ticks: { callback: powerOfTen },
      },
    },
    plugins: {
      legend: { position: 'right', labels: { usePointStyle: true, boxWidth: 12, padding: 10 } },
      tooltip: {
        callbacks: {
          label: (ctx) => {
            const row = (ctx.raw as Point | undefined)?.row;
            if (!row) return ctx.dataset.label ?? '';
            return `${row.method} at ${fmt(row.speed)} r/s, dt ${dtLabel(row.dt)}: ${fmt(row.nsPerSimSecond)} ns/s, error ${fmt(row.positionError)} r, ${row.failure}`;
          },
        },
      },
    },
  },
});

/** The cases no other case beats on both cost and error, sorted by error. */
function paretoFront(points: readonly Point[]): Point[] {
  const sorted = points.slice().sort((a, b) => a.x - b.x || a.y - b.y);
  const front: Point[] = [];
  let best = Infinity;
  for (const p of sorted) {
    if (p.y < best) {
      front.push(p);
      best = p.y;
    }
  }
  return front;
}

function drawChart(scene: SceneId): void {
  const all: Point[] = [];
  const datasets: ChartDataset<'scatter' | 'line', Point[]>[] = [];
  for (const m of ALL_METHODS) {
    const pts: Point[] = [];
    for (const r of rows.values()) {
      if (r.scene !== scene || r.method !== m) continue;
      if (!(r.nsPerSimSecond > 0) || !Number.isFinite(r.positionError)) continue;
      pts.push({ x: Math.max(ERROR_FLOOR, r.positionError), y: r.nsPerSimSecond, row: r });
    }
    if (pts.length === 0) continue;
    all.push(...pts);
    const st = STYLE[m];
    datasets.push({
      type: 'scatter',
      label: m,
      data: pts,
      backgroundColor: st.color,
      borderColor: st.color,
      pointStyle: st.point,
      pointRadius: 7,
      pointHoverRadius: 10,
    });
  }
  if (all.length > 1) {
    datasets.push({
      type: 'line',
      label: 'Pareto front',
      data: paretoFront(all),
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
  chart.data.datasets = datasets as typeof chart.data.datasets;
  chart.update();
  byId<HTMLElement>('chart-empty').hidden = all.length > 0;
}

// --- maps -------------------------------------------------------------------------------------

function caseHref(row: Row): string {
  const c = debuggerCase(row);
  return `./pool.html${c.scene === 'pool' ? c.query : encodeWorksheetUrl(c.spec)}`;
}

function drawMaps(scene: SceneId): void {
  const mine = [...rows.values()].filter((r) => r.scene === scene);
  const speeds = [...new Set(mine.map((r) => r.speed))].sort((a, b) => a - b);
  const dts = [...new Set(mine.map((r) => r.dt))].sort((a, b) => b - a);
  mapsBox.replaceChildren();
  if (mine.length === 0) {
    const p = document.createElement('p');
    p.className = 'muted';
    p.textContent = 'No cases of this scene yet: press Run.';
    mapsBox.append(p);
    return;
  }
  for (const m of ALL_METHODS) {
    const table = document.createElement('table');
    table.className = 'map';
    table.dataset.method = m;
    const caption = table.createCaption();
    caption.textContent = m;
    const head = table.createTHead().insertRow();
    const corner = document.createElement('th');
    corner.textContent = 'r/s ╲ dt';
    head.append(corner);
    for (const dt of dts) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = dtLabel(dt);
      head.append(th);
    }
    const body = table.createTBody();
    for (const speed of speeds.slice().reverse()) {
      const tr = body.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = speed.toLocaleString('en-GB');
      tr.append(th);
      for (const dt of dts) {
        const td = tr.insertCell();
        const row = rows.get(keyOf({ scene, method: m, speed, dt }));
        if (!row) {
          td.textContent = '·';
          continue;
        }
        const f = FAILURES[row.failure];
        const a = document.createElement('a');
        a.className = 'cell';
        a.style.background = f.color;
        a.textContent = f.mark;
        a.href = caseHref(row);
        a.target = '_blank';
        a.rel = 'noopener';
        a.dataset.failure = row.failure;
        const perStep = fmt(row.speed * row.dt);
        a.title =
          `${m}, ${fmt(speed)} r/s, dt ${dtLabel(dt)} (${perStep} radii per step): ${f.label}. ` +
          `${row.tunnels} tunnels, ${row.escapes} escapes, ${row.sticks} sticks, energy ${fmt(row.energyDrift)}, ` +
          `error ${fmt(row.positionError)} r. Opens in the pool debugger.`;
        a.setAttribute('aria-label', a.title);
        td.append(a);
      }
    }
    mapsBox.append(table);
  }
}

// --- targets ----------------------------------------------------------------------------------

function drawTargets(): void {
  const s = summarise([...rows.values()]);
  targetsList.replaceChildren();
  if (s.targets.length === 0) {
    const li = document.createElement('li');
    li.className = 'muted';
    li.textContent = 'Run an experiment to check the targets.';
    targetsList.append(li);
    return;
  }
  for (const t of s.targets) {
    const li = document.createElement('li');
    li.dataset.holds = String(t.holds);
    const tag = document.createElement('strong');
    tag.textContent = t.holds ? '✓ holds' : '✗ fails';
    li.append(tag, ` ${t.name}: ${t.detail}`);
    targetsList.append(li);
  }
}

function drawScene(): void {
  const s = buildScene(selectedScene(), 0);
  sceneAbout.textContent = `${s.title}. Models: ${s.models} Leaves out: ${s.notModelled}`;
}

function redraw(): void {
  const scene = selectedScene();
  drawScene();
  drawChart(scene);
  drawMaps(scene);
  drawTargets();
}

// --- worker -----------------------------------------------------------------------------------

let worker: Worker | null = null;
let cancelTimer: ReturnType<typeof setTimeout> | null = null;
let pendingRedraw = false;

function post(msg: WorkerRequest): void {
  worker?.postMessage(msg);
}

function scheduleRedraw(): void {
  if (pendingRedraw) return;
  pendingRedraw = true;
  setTimeout(() => {
    pendingRedraw = false;
    redraw();
  }, 250);
}

function finish(state: 'done' | 'cancelled' | 'failed', text: string): void {
  if (cancelTimer) clearTimeout(cancelTimer);
  cancelTimer = null;
  progressText.textContent = text;
  setState(state);
  redraw();
}

function startWorker(): Worker {
  const w = new Worker(new URL('../../lab/worker.ts', import.meta.url), { type: 'module' });
  w.addEventListener('message', (e: MessageEvent<WorkerReply>) => {
    const msg = e.data;
    if (msg.type === 'progress') {
      rows.set(keyOf(msg.row), msg.row);
      progress.max = msg.total;
      progress.value = msg.done;
      progressText.textContent = `${msg.done} / ${msg.total} cases (${msg.row.scene}, ${msg.row.method})`;
      scheduleRedraw();
    } else if (msg.type === 'done') {
      finish(
        msg.cancelled ? 'cancelled' : 'done',
        msg.cancelled
          ? `Cancelled after ${msg.count} cases.`
          : `Done: ${msg.count} cases, timed in this browser.`,
      );
    } else {
      showNotice(`The experiment stopped with an error: ${msg.message}`, { kind: 'error' });
      finish('failed', 'Stopped by an error.');
    }
  });
  w.addEventListener('error', (e) => {
    showNotice(`The lab's worker failed: ${e.message || 'could not start'}`, { kind: 'error' });
    worker = null;
    finish('failed', 'The worker failed.');
  });
  return w;
}

function planFor(kind: string): GridPlan {
  if (kind === 'maps') return mapsPlan(selectedScene());
  if (kind === 'full') return FULL_PLAN;
  return QUICK_PLAN;
}

runButton.addEventListener('click', () => {
  const plan = planFor(gridSelect.value);
  worker ??= startWorker();
  progress.value = 0;
  progressText.textContent = 'Starting…';
  setState('running');
  post({ type: 'run', plan });
});

cancelButton.addEventListener('click', () => {
  post({ type: 'cancel' });
  progressText.textContent = 'Cancelling…';
  // A case in progress finishes first; if the worker does not answer within 3 s, stop it.
  cancelTimer = setTimeout(() => {
    worker?.terminate();
    worker = null;
    finish('cancelled', `Cancelled (stopped the worker); kept ${rows.size} cases.`);
  }, 3000);
});

sceneSelect.addEventListener('change', redraw);

setState('idle');
redraw();
