/**
 * lab.html: wiring only. The experiments (src/lab) run on a pool of Web Workers; the parts under
 * src/app/lab draw what comes back: the cost-against-error chart, one stability map per method,
 * the targets in plain words, the scaling chart, and the method glossary.
 *
 * URL parameters: `scene` (a scene id), `grid` (scene, quick, maps, full), `jobs` (workers, 1–16;
 * default: the browser's core count). `window.ricochetLab` gives tests and curious students the
 * rows measured so far.
 */
import { SCENE_IDS, buildScene, type SceneId } from '../../lab/scenes';
import type { Row } from '../../lab/run';
import { CostChart } from '../lab/costChart';
import { glossaryElement } from '../lab/glossary';
import type { LabHook } from '../lab/hook';
import { byId, el } from '../dom';
import { workerCount } from '../lab/jobs';
import { drawMaps, failureLegend } from '../lab/maps';
import { GRID_KINDS, planFor, RunPanel } from '../lab/runPanel';
import { ScalingChart, type ScalingRow } from '../lab/scalingChart';
import { drawTargets } from '../lab/targets';
import { WorkerPool } from '../lab/workerPool';
import { mountYourCode } from '../lab/yourCode';
import { installGlobalErrorHandler, showNotice } from '../notice';
import { ParamReader } from '../params';
import { offerOffline } from '../offline';

offerOffline();

installGlobalErrorHandler();

const params = new ParamReader(location.search);
const firstScene = params.oneOf('scene', SCENE_IDS, 'pong');
const firstGrid = params.oneOf('grid', GRID_KINDS, 'scene');
const jobs = params.number('jobs', 0, { min: 1, max: 16, integer: true });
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
const panel = new RunPanel(gridSelect, byId('progress'), byId('progress-text'), cores);
if (panel.notice) showNotice(panel.notice, { kind: 'info' });
const chart = new CostChart(
  byId('chart'),
  byId('chart-legend'),
  byId('chart-tip'),
  byId<HTMLTableElement>('chart-table').tBodies[0]!,
  byId('chart-empty'),
);
const scaling = new ScalingChart(byId('scaling-chart'), byId('scaling-caption'));
const pool = new WorkerPool(
  () => new Worker(new URL('../../lab/worker.ts', import.meta.url), { type: 'module' }),
  cores,
);

const rows = new Map<string, Row>();
const keyOf = (r: Row) => `${r.scene}|${r.method}|${r.speed}|${r.dt}`;
// Your code (issue 11): the student's IsCollidingWith and response as a lab method, measured in
// the code worker, beside the lab's rows (src/app/lab/yourCode.ts).
const yourCode = mountYourCode(byId('chart').closest('section')!, () => [...rows.values()]);
const scene = (): SceneId => sceneSelect.value as SceneId;

function redraw(): void {
  const s = buildScene(scene(), 0);
  byId('scene-about').textContent = `${s.title}. Models: ${s.models} Leaves out: ${s.notModelled}`;
  const mine = [...rows.values()].filter((r) => r.scene === scene());
  chart.draw(mine);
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

function setState(state: 'idle' | 'running' | 'done' | 'cancelled' | 'failed'): void {
  document.body.dataset.labState = state;
  runButton.disabled = state === 'running';
  cancelButton.disabled = state !== 'running';
  gridSelect.disabled = state === 'running';
}

runButton.addEventListener('click', () => {
  const plan = planFor(panel.kind, scene());
  const runScene = scene();
  setState('running');
  panel.start(plan.scenes.length * plan.speeds.length * plan.dts.length * plan.methods.length);
  pool.run(plan, {
    onRow(row, done, total) {
      rows.set(keyOf(row), row);
      panel.step(done, total, `${row.scene}, ${row.method}`);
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

function showScaling(r: readonly ScalingRow[]): void {
  byId('scaling').hidden = r.length === 0;
  scaling.draw(r);
}

const hook: LabHook = {
  rows: () => [...rows.values()],
  workers: cores,
  busyWorkers: () => pool.busy,
  chart,
  showScaling,
};
window.ricochetLab = hook;
setState('idle');
redraw();
