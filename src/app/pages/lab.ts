/**
 * lab.html: wiring only. The experiments (src/lab) run on a pool of Web Workers; the parts under
 * src/app/lab draw what comes back: the cost-against-error chart (Chart.js, loaded when there is
 * something to draw), one stability map per method, the targets in plain words, the scaling
 * experiment, and the method glossary. When a pointer, a finger or the keyboard first comes to
 * the experiment's controls it starts the workers and times the probe in them (src/lab/probe.ts),
 * whose figures the grids' options show (src/app/lab/estimates.ts); until then they say the time
 * is measured then. When the page is idle it times a short calibration on its own thread
 * (src/lab/calibrate.ts), whose figure stands in only where the probe fails.
 *
 * URL parameters: `scene` (a scene id), `grid` (scene, quick, maps, full), `jobs` (workers, 1–16;
 * default: the browser's core count), `scaling` (gas sizes for the scaling experiment, e.g.
 * `scaling=8,16`: 1 to 6 whole numbers from 1 to 5000), `engines` (the engines compiled to
 * WebAssembly to run too, e.g. `engines=rapier,box2d`; none by default). `window.ricochetLab` gives tests and curious students the
 * rows measured so far.
 */
import { calibrate } from '../../lab/calibrate';
import { SCENE_IDS, buildScene, type SceneId } from '../../lab/scenes';
import type { Row } from '../../lab/run';
import { jobKey } from '../lab/estimates';
import { glossaryElement } from '../lab/glossary';
import type { LabHook } from '../lab/hook';
import { byId, el, revealBuilt } from '../dom';
import { workerCount } from '../lab/jobs';
import { LazyCostChart } from '../lab/lazyCharts';
import { EngineChoice, ENGINE_IDS, isEngineId } from '../lab/engineChoice';
import { caseHref, drawMaps, failureLegend } from '../lab/maps';
import { GRID_KINDS, planFor, RunPanel } from '../lab/runPanel';
import { ScalingPanel } from '../lab/scalingPanel';
import { drawTargets } from '../lab/targets';
import { WorkerPool } from '../lab/workerPool';
import { mountYourCode } from '../lab/yourCode';
import { installGlobalErrorHandler, showNotice } from '../notice';
import { ParamReader, parseNumber } from '../params';
import { offerOffline } from '../offline';
import { keepScrollersReachable } from '../scrollRegions';

offerOffline();

installGlobalErrorHandler();
keepScrollersReachable();

const params = new ParamReader(location.search);
const firstScene = params.oneOf('scene', SCENE_IDS, 'pong');
const firstGrid = params.oneOf('grid', GRID_KINDS, 'scene');
const jobs = params.number('jobs', 0, { min: 1, max: 16, integer: true });
const sizes = params.list(
  'scaling',
  (t) => {
    const n = parseNumber(t, { min: 1, max: 5000, integer: true });
    return typeof n === 'number' ? n : undefined;
  },
  [],
  { minItems: 1, maxItems: 6, describe: 'ball counts from 1 to 5000' },
);
const firstEngines = params.list('engines', (t) => (isEngineId(t) ? t : undefined), [], {
  maxItems: ENGINE_IDS.length,
  describe: `engines (${ENGINE_IDS.join(', ')})`,
});
params.reportUnknown();
for (const p of params.problems) showNotice(p, { kind: 'warning' });

const sceneSelect = byId<HTMLSelectElement>('scene');
const gridSelect = byId<HTMLSelectElement>('grid');
const runButton = byId<HTMLButtonElement>('run');
const cancelButton = byId<HTMLButtonElement>('cancel');

for (const id of SCENE_IDS) {
  const s = buildScene(id, 0);
  sceneSelect.add(new Option(s.title, id));
  byId('scenes').append(
    el('tr', {}, [
      el('th', { text: s.title, attrs: { scope: 'row' } }),
      el('td', { text: s.models }),
      el('td', { text: s.notModelled }),
    ]),
  );
}
sceneSelect.value = firstScene;
gridSelect.value = firstGrid;
byId('glossary').replaceChildren(glossaryElement());
failureLegend(byId('legend'));

const cores = jobs > 0 ? jobs : workerCount(navigator.hardwareConcurrency, 64);
const panel = new RunPanel(
  gridSelect,
  byId('progress'),
  byId('progress-text'),
  cores,
  byId('estimate'),
);
if (panel.notice) showNotice(panel.notice, { kind: 'info' });
const engines = new EngineChoice(
  Array.from(byId('engines').querySelectorAll('input')),
  firstEngines,
  () => {
    panel.methods = engines.methods();
    panel.label(scene());
  },
);
panel.methods = engines.methods();
const chart = new LazyCostChart({
  canvas: byId('chart'),
  legend: byId('chart-legend'),
  tip: byId('chart-tip'),
  table: byId<HTMLTableElement>('chart-table').tBodies[0]!,
  empty: byId('chart-empty'),
  details: byId<HTMLElement>('chart-table').closest('details'),
});
const pool = new WorkerPool(
  () => new Worker(new URL('../../lab/worker.ts', import.meta.url), { type: 'module' }),
  cores,
);

const rows = new Map<string, Row>();
const keyOf = (r: Row) => `${r.scene}|${r.method}|${r.speed}|${r.dt}`;
// Your code: the student's IsCollidingWith and response as a lab method, measured in
// the code worker, beside the lab's rows (src/app/lab/yourCode.ts).
const scene = (): SceneId => sceneSelect.value as SceneId;
const yourCode = mountYourCode(byId('chart').closest('section')!, {
  builtIn: () => [...rows.values()],
  changed: () => redraw(),
  show: (id) => {
    sceneSelect.value = id;
    redraw();
    byId('chart').closest('section')!.scrollIntoView({ block: 'start' });
  },
});

function redraw(): void {
  const s = buildScene(scene(), 0);
  byId('scene-about').textContent = `${s.title}. Models: ${s.models} Leaves out: ${s.notModelled}`;
  const mine = [...rows.values()].filter((r) => r.scene === scene());
  chart.draw([...mine.map((r) => ({ ...r, href: caseHref(r) })), ...yourCode.pointRows(scene())]);
  drawMaps(byId('maps'), mine);
  drawTargets(byId('targets'), [...rows.values()]);
  panel.label(scene());
  yourCode.redraw();
}

let redrawTimer: ReturnType<typeof setTimeout> | null = null;
function scheduleRedraw(): void {
  redrawTimer ??= setTimeout(() => {
    redrawTimer = null;
    redraw();
  }, 250);
}

const scaling = new ScalingPanel(
  {
    sizes: byId('scaling-sizes'),
    run: byId('scaling-run'),
    cancel: byId('scaling-cancel'),
    progress: byId('scaling-progress'),
    text: byId('scaling-progress-text'),
    canvas: byId('scaling-chart'),
    caption: byId('scaling-caption'),
    status: byId('scaling-status'),
    table: byId<HTMLTableElement>('scaling-table').tBodies[0]!,
  },
  pool,
  (busy) => {
    runButton.disabled = busy;
    engines.setDisabled(busy);
  },
  (message) => showNotice(message, { kind: 'error' }),
  () => engines.methods(),
);

if (sizes.length > 0) scaling.offerSizes(sizes);

function setState(state: 'idle' | 'running' | 'done' | 'cancelled' | 'failed'): void {
  document.body.dataset.labState = state;
  runButton.disabled = state === 'running';
  cancelButton.disabled = state !== 'running';
  gridSelect.disabled = state === 'running';
  engines.setDisabled(state === 'running');
  scaling.setAvailable(state !== 'running');
}

// The calibration: on the page's thread in short chunks once the page is idle, stopped by the
// probe (which it would slow) or by Run; its figure is shown only should the probe fail.
const calibration = new AbortController();
let calibrated: Awaited<ReturnType<typeof calibrate>> | null = null;
setTimeout(() => {
  calibrate(() => performance.now(), {
    // Chunks of 1000 steps: a few ms each once optimised, under 50 ms even before, so the timing
    // never blocks the page (5000-step chunks ran 190 ms each, unoptimised, on a busy machine).
    chunkSteps: 1000,
    budgetMs: 200,
    signal: calibration.signal,
    pause: () => new Promise((resolve) => setTimeout(resolve, 0)),
  }).then(
    (c) => {
      calibrated = c;
      panel.setCalibration(c);
    },
    // Stopped for the probe, or failed: no stand-in then, and the options say so if the probe
    // fails too ("time unknown").
    () => undefined,
  );
}, 300);

// The probe: the workers start when a pointer, a finger or the keyboard first comes to the
// experiment's controls, not at load, so the first download stays small
// (tests/e2e/weight.test.ts) and a visit that only reads or follows a link fetches no worker;
// a run asked for first waits for the probe in each worker.
let probing: Promise<unknown> | null = null;
function startProbe(): void {
  if (probing) return;
  calibration.abort();
  panel.setProbing();
  panel.label(scene());
  probing = pool.probe().then(
    (p) => {
      probed = p;
      panel.setProbe(p);
      panel.label(scene());
    },
    (err: unknown) => {
      // The estimates keep the calibration's figure, if it came; a run reports a worker that
      // fails again.
      const message = err instanceof Error ? err.message : String(err);
      console.warn(`The lab's probe failed: ${message}`);
      panel.setProbeFailed();
      panel.label(scene());
    },
  );
}
let probed: Awaited<ReturnType<WorkerPool['probe']>> | null = null;
const controls = gridSelect.closest('section') ?? document.body;
for (const type of ['pointerover', 'pointerdown', 'touchstart', 'focusin']) {
  controls.addEventListener(type, startProbe, { once: true, passive: true });
}

runButton.addEventListener('click', () => {
  if (pool.running) return;
  startProbe();
  const plan = planFor(panel.kind, scene(), engines.methods());
  const runScene = scene();
  setState('running');
  panel.start(
    plan.scenes.length * plan.speeds.length * plan.dts.length * plan.methods.length,
    runScene,
  );
  pool.run(plan, {
    onRow(row, done, total) {
      rows.set(keyOf(row), row);
      panel.step(done, total, `${row.scene}, ${row.method}`, jobKey(row.scene, row.speed));
      scheduleRedraw();
    },
    onEnd(end) {
      if (end.message) showNotice(end.message, { kind: 'error' });
      panel.end(end.state, end.count, runScene);
      setState(end.state);
      redraw();
    },
  });
});

cancelButton.addEventListener('click', () => {
  byId('progress-text').textContent = 'Cancelling…';
  pool.cancel();
});

sceneSelect.addEventListener('change', redraw);
gridSelect.addEventListener('change', () => panel.label(scene()));

const hook: LabHook = {
  rows: () => [...rows.values()],
  workers: cores,
  busyWorkers: () => pool.busy,
  chart,
  showScaling: (r) => scaling.show(r),
  scaling: () => scaling.results,
  scalingChart: () => scaling.chart.pointsPerMethod(),
  calibration: () => calibrated,
  probed: () => probed,
};
window.ricochetLab = hook;
setState('idle');
redraw();
// The sections lab.html marks `data-building` are shown now that they are filled, all at once,
// so nothing under the intro moves while the page is built (tests/e2e/calm.test.ts).
revealBuilt();
