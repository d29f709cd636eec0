/**
 * Runs a grid of experiments (scene × method × speed × dt) and measures each case: first one
 * run with every metric recorded, then the cost — the median of `repeats` timed batches of runs,
 * each batch long enough to span many ticks of the clock (timeRuns). Shared by the bench
 * (node) and the lab page's worker; time comes from an injected `now()` in milliseconds.
 */
import type { Ball } from '../physics/index';
import {
  classifyFailure,
  ENERGY_TOLERANCE,
  MetricsRecorder,
  type CaseMetrics,
  type Failure,
} from './metrics';
import { loadEngines } from './engineLoad';
import { methodSpec } from './methods';
import type { MethodName } from './names';
import { kineticEnergy, solveReference, truthReference, type Reference } from './reference';
import type { GridPlan } from './plans';
import { buildScene, type LabScene, type SceneId } from './scenes';
import { clockResolution, minSpanFor, timeRuns } from './timing';

export type { GridPlan } from './plans';
export { ALL_METHODS, FULL_PLAN, mapsPlan, QUICK_PLAN } from './plans';

/** The measured numbers of one case: CaseMetrics' counts, without its run-internal fields. */
type MeasuredMetrics = Omit<CaseMetrics, 'nonFinite' | 'firstFailure'>;

export type Row = MeasuredMetrics &
  Readonly<{
    scene: SceneId;
    method: MethodName;
    speed: number;
    dt: number;
    nsPerSimSecond: number;
    /** metrics.ts's worst failure, or `error` when the method threw. */
    failure: Failure | 'error';
    /**
     * The same with capped steps as their own kind (classifyRow): `capped` when a step stopped
     * at the bounce cap and waited (losing `timeLeft` seconds) and nothing geometric failed.
     * The page's failure map can switch from `failure` to this once it draws `capped`.
     * Optional, like the two below: rows saved before they existed lack them.
     */
    outcome?: RowFailure;
    /** Steps that stopped at the bounce cap, and the simulated seconds they lost in all. */
    cappedSteps?: number;
    timeLeft?: number;
    /** Method counters (auto: discreteSteps, sweptSteps). */
    stats: Readonly<Record<string, number>>;
    /**
     * The balls just before the first failing step (measureCase: a tunnel, escape or stick, or
     * for an energy-only failure the first step past the energy tolerance), so the case can be
     * opened at that moment; the step's index (the balls are those after `failureStep` steps).
     */
    failureBalls: readonly Ball[] | null;
    failureStep: number | null;
    /** The balls after the failing step (optional: rows saved before it existed lack it). */
    failureAfter?: readonly Ball[] | null;
    /**
     * How ill-conditioned the case is: the exact solution started 1e-12 radii away ends up
     * `sensitivity` × 1e-12 radii away (max over the step times). Where this is huge (a chaotic
     * break) no method can track the reference beyond round-off × sensitivity.
     */
    sensitivity: number;
    /** The most contacts the exact solution makes within one step (from 256, swept's cap binds). */
    maxContactsPerStep: number;
    /** Set when the method threw: the message. */
    error?: string;
  }>;

/** A row's failure kind: metrics.ts's, a capped step, or an error. */
export type RowFailure = Failure | 'capped' | 'error';

/**
 * The row's failure: a geometric failure (tunnel, escape, sticking) first, then a capped step,
 * then metrics.ts's energy / fine. A capped step is its own kind because it is neither exact nor
 * a geometric failure: the balls stopped for the rest of the step.
 */
export function classifyRow(
  m: Parameters<typeof classifyFailure>[0],
  cappedSteps: number,
): RowFailure {
  const f = classifyFailure(m);
  if (cappedSteps > 0 && (f === 'energy' || f === 'fine')) return 'capped';
  return f;
}

export type Progress = Readonly<{ done: number; total: number; row: Row }>;

export type RunOptions = Readonly<{
  /** Milliseconds from a monotonic clock (performance.now in node and in the worker). */
  now: () => number;
  onProgress?: (p: Progress) => void;
  signal?: AbortSignal;
  /** Lets pending messages (a cancel) in; called between cases every ~50 ms. */
  yieldToEvents?: () => Promise<void>;
  /** The clock's resolution in ms, when known; otherwise clockResolution(now) measures it. */
  clockResolutionMs?: number;
}>;

export type GridResult = Readonly<{ rows: Row[]; cancelled: boolean }>;

/** The cases of a plan, in order: scene, speed, dt, method (so a reference is reused). */
export function planCases(
  plan: GridPlan,
): { scene: SceneId; speed: number; dt: number; method: MethodName }[] {
  const out: { scene: SceneId; speed: number; dt: number; method: MethodName }[] = [];
  for (const scene of plan.scenes)
    for (const speed of plan.speeds)
      for (const dt of plan.dts)
        for (const method of plan.methods) out.push({ scene, speed, dt, method });
  return out;
}

/**
 * Every metric of one run of the case, and the moment it first failed: the step (k − 1 → k) and
 * the balls before and after it. That is metrics.ts's first geometric failure (tunnel, escape,
 * stick) or, for a run whose only failure is energy, the first step whose energy error against
 * the reference passed ENERGY_TOLERANCE (the maps' threshold), so every failing cell can open
 * its case at the step before it failed.
 */
export function measureCase(
  method: MethodName,
  scene: LabScene,
  reference: Reference,
  dt: number,
): {
  metrics: CaseMetrics;
  stats: Readonly<Record<string, number>>;
  failure: FirstFailure | null;
} {
  const steps = Math.max(1, Math.round(scene.duration / dt));
  const sim = methodSpec(method).create(scene, { recordPaths: true });
  try {
    const rec = new MetricsRecorder(scene, reference, dt);
    // Every step's balls (each sim.balls() is a fresh array; metrics.ts keeps them too).
    const seen: (readonly Ball[])[] = [sim.balls()];
    rec.observe(seen[0]!);
    let energyStep: number | null = null;
    const e0 = reference.energy0;
    for (let k = 1; k <= steps; k++) {
      sim.step(dt);
      const balls = sim.balls();
      seen.push(balls);
      rec.observe(balls, sim.paths());
      if (energyStep === null && e0 > 0) {
        const drift = Math.abs(kineticEnergy(balls) - reference.energyAt(k * dt)) / e0;
        if (!(drift <= ENERGY_TOLERANCE)) energyStep = k - 1;
      }
    }
    const metrics = rec.result();
    const step = metrics.firstFailure?.step ?? energyStep;
    const failure =
      step === null ? null : { step, before: seen[step]!, after: seen[step + 1] ?? seen[step]! };
    return { metrics, stats: sim.stats(), failure };
  } finally {
    sim.dispose();
  }
}

/** The step a case first failed at (k → k + 1) and the balls before and after it. */
export type FirstFailure = Readonly<{
  step: number;
  before: readonly Ball[];
  after: readonly Ball[];
}>;

/** The median cost of the case in ns per simulated second (timeRuns; warm-up included). */
export function timeCase(
  method: MethodName,
  scene: LabScene,
  dt: number,
  plan: Pick<GridPlan, 'repeats' | 'minRepeatMs'>,
  now: () => number,
  resolutionMs = clockResolution(now),
): number {
  const steps = Math.max(1, Math.round(scene.duration / dt));
  const spec = methodSpec(method);
  const { msPerRun } = timeRuns(
    () => spec.create(scene),
    steps,
    dt,
    plan.repeats,
    minSpanFor(plan, resolutionMs),
    now,
  );
  return (msPerRun * 1e6) / (steps * dt);
}

/** Runs every case of the plan; stops early (cancelled: true) when the signal aborts. */
export async function runGrid(plan: GridPlan, options: RunOptions): Promise<GridResult> {
  const cases = planCases(plan);
  const rows: Row[] = [];
  const refs = new Map<
    string,
    { scene: LabScene; ref: Reference | Error; nudged: Reference | null }
  >();
  // The engines compiled to WebAssembly the plan needs; one that fails to load fails its cases
  // (their rows carry the reason as the error), not the run.
  await loadEngines(plan.methods);
  const resolution = options.clockResolutionMs ?? clockResolution(options.now);
  warmUp(plan, options.now);
  let lastYield = options.now();
  for (let c = 0; c < cases.length; c++) {
    if (options.signal?.aborted) return { rows, cancelled: true };
    const { scene: id, speed, dt, method } = cases[c]!;
    const key = `${id}@${speed}`;
    let entry = refs.get(key);
    if (!entry) {
      refs.clear(); // cases come grouped by scene and speed: one reference at a time
      const built = buildScene(id, speed);
      const scene = { ...built, duration: built.duration * (plan.durationScale ?? 1) };
      let ref: Reference | Error;
      let nudged: Reference | null = null;
      try {
        ref = truthReference(scene); // the independent truth (lab/truth), cached
        nudged = solveReference(nudge(scene, PERTURBATION));
      } catch (err) {
        ref = err instanceof Error ? err : new Error(String(err));
      }
      entry = { scene, ref, nudged };
      refs.set(key, entry);
    }
    const row = runCase(
      method,
      entry.scene,
      entry.ref,
      speed,
      dt,
      plan,
      options.now,
      entry.nudged,
      resolution,
    );
    rows.push(row);
    options.onProgress?.({ done: c + 1, total: cases.length, row });
    if (options.yieldToEvents && options.now() - lastYield > 50) {
      await options.yieldToEvents();
      lastYield = options.now();
    }
  }
  return { rows, cancelled: options.signal?.aborted === true };
}

/** The size of the start nudge used to measure a case's sensitivity, in radii. */
export const PERTURBATION = 1e-12;

/** The scene with its first ball moved by `d` radii along x. */
function nudge(scene: LabScene, d: number): LabScene {
  const [first, ...rest] = scene.balls;
  if (!first) return scene;
  const moved = {
    ...first,
    position: { x: first.position.x + d * scene.radius, y: first.position.y },
  };
  return { ...scene, balls: [moved, ...rest] };
}

/** max over the step times of |nudged − ref| / r, divided by the nudge. */
function sensitivityOf(
  scene: LabScene,
  ref: Reference,
  nudged: Reference | null,
  dt: number,
): number {
  if (nudged === null) return NaN;
  const steps = Math.max(1, Math.round(scene.duration / dt));
  let worst = 0;
  for (let k = 0; k <= steps; k++) {
    const a = ref.sample(k * dt);
    const b = nudged.sample(k * dt);
    for (let i = 0; i < a.length; i++) {
      const d = Math.hypot(
        a[i]!.position.x - b[i]!.position.x,
        a[i]!.position.y - b[i]!.position.y,
      );
      if (d > worst) worst = d;
    }
  }
  return worst / scene.radius / PERTURBATION;
}

/** Runs every method of the plan once on a small case, untimed, so the first timings are not cold. */
function warmUp(plan: GridPlan, now: () => number): void {
  const scene = buildScene('pong', 600);
  for (const m of plan.methods) {
    try {
      timeRuns(() => methodSpec(m).create(scene), 60, 1 / 60, 1, 0, now);
    } catch {
      // An engine that could not load: its cases say so, one row each.
    }
  }
}

function runCase(
  method: MethodName,
  scene: LabScene,
  ref: Reference | Error,
  speed: number,
  dt: number,
  plan: GridPlan,
  now: () => number,
  nudged: Reference | null,
  resolutionMs: number,
): Row {
  const base = { scene: scene.id, method, speed, dt };
  try {
    if (ref instanceof Error) throw new Error(`reference failed: ${ref.message}`);
    const { metrics: m, stats, failure: first } = measureCase(method, scene, ref, dt);
    const ns = timeCase(method, scene, dt, plan, now, resolutionMs);
    return {
      ...base,
      nsPerSimSecond: ns,
      positionError: m.positionError,
      tunnels: m.tunnels,
      escapes: m.escapes,
      maxPenetration: m.maxPenetration,
      energyDrift: m.energyDrift,
      sticks: m.sticks,
      angleError: m.angleError,
      contacts: m.contacts,
      bounces: m.bounces,
      pathLength: m.pathLength,
      steps: m.steps,
      failure: classifyFailure(m),
      outcome: classifyRow(m, stats.cappedSteps ?? 0),
      cappedSteps: stats.cappedSteps ?? 0,
      timeLeft: stats.timeLeft ?? 0,
      stats,
      failureBalls: first?.before ?? null,
      failureStep: first?.step ?? null,
      failureAfter: first?.after ?? null,
      sensitivity: sensitivityOf(scene, ref.fast ?? ref, nudged, dt),
      maxContactsPerStep: ref.maxContactsPerStep(dt),
    };
  } catch (err) {
    return {
      ...base,
      nsPerSimSecond: NaN,
      positionError: NaN,
      tunnels: 0,
      escapes: 0,
      maxPenetration: NaN,
      energyDrift: NaN,
      sticks: 0,
      angleError: NaN,
      contacts: 0,
      bounces: 0,
      pathLength: 0,
      steps: 0,
      failure: 'error',
      outcome: 'error',
      cappedSteps: 0,
      timeLeft: 0,
      stats: {},
      failureBalls: null,
      failureStep: null,
      failureAfter: null,
      sensitivity: NaN,
      maxContactsPerStep: 0,
      error: err instanceof Error ? err.message : String(err),
    };
  }
}
