/**
 * The guide on the pool page: a worksheet step loads its scene (the worksheet's table, the
 * step's ball, velocity and wall), pauses, shows only the step's overlays, and for Q5 runs the
 * shot to its bounce so the construction is there to step through.
 */
import { DEFAULT_TABLE, DEFAULT_WORKSHEET_SPEC, createWorksheet } from '../../sim/worksheet';
import { ALL_WORKSHEET_LAYERS, type WorksheetLayers } from '../../render/pool/worksheetRender';
import type { PoolPage } from '../pool/page';
import { el } from '../dom';
import type { GuideHost } from './host';
import { mountPredictForm } from './predictForm';
import type { GuideStep, PoolSetup } from './steps';

/** Most fixed steps run to reach a step's bounce (the set-up shots bounce within ~120). */
const MAX_STEPS_TO_BOUNCE = 3000;

/** Every overlay off but `on`. */
export function onlyLayers(on: readonly (keyof WorksheetLayers)[]): WorksheetLayers {
  const out = { ...ALL_WORKSHEET_LAYERS };
  for (const k of Object.keys(out) as (keyof WorksheetLayers)[]) out[k] = on.includes(k);
  return out;
}

/** Runs the worksheet scene until its next bounce (or the cap); true when it bounced. */
export function runToBounce(page: PoolPage): boolean {
  const w = page.worksheet;
  const before = w.state.lastBounce;
  for (let i = 0; i < MAX_STEPS_TO_BOUNCE; i++) {
    if (w.state.lastBounce !== before) return true;
    w.step(w.dt);
  }
  return w.state.lastBounce !== before;
}

export function poolGuideHost(page: PoolPage): GuideHost {
  let shown: WorksheetLayers | null = null;
  const show = (layers: WorksheetLayers | null): void => {
    shown = layers;
    page.setLayers(layers);
  };
  const load = (setup: PoolSetup): void => {
    if (page.scene() !== 'worksheet') page.setScene('worksheet');
    page.loop.pause('user');
    const s = page.worksheet.state;
    page.worksheet.load(
      createWorksheet({
        ...DEFAULT_WORKSHEET_SPEC,
        ...setup.spec,
        method: s.method,
        substeps: s.substeps,
        dt: s.dt,
        table: DEFAULT_TABLE,
      }),
    );
    page.worksheet.concealed = setup.predict;
    if (setup.toBounce) runToBounce(page);
    show(onlyLayers(setup.layers));
    page.changed();
  };
  return {
    page: 'pool',
    apply(step: GuideStep) {
      if (step.setup.page === 'pool') load(step.setup);
    },
    shown: (id) => page.setGuideStep(id),
    release() {
      page.worksheet.concealed = false;
      show(null);
      page.changed();
    },
    describe: () => ({
      layers: shown
        ? (Object.keys(shown) as (keyof WorksheetLayers)[]).filter((k) => shown![k])
        : null,
      concealed: page.worksheet.concealed,
    }),
    extras(step, into) {
      if (step.setup.page !== 'pool') return;
      into.append(
        el('p', {
          className: 'guide-note muted',
          text: 'While the guide is open it picks the overlays; Close gives yours back.',
        }),
      );
      if (!step.setup.predict) return;
      mountPredictForm(into, {
        state: () => page.worksheet.state,
        reveal() {
          page.worksheet.concealed = false;
          runToBounce(page);
          show(
            onlyLayers([
              'wallVec',
              'normal',
              'vi',
              'negVi',
              'projection',
              'twoP',
              'vf',
              'contacts',
            ]),
          );
          page.changed();
        },
      });
    },
  };
}
