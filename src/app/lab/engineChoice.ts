/**
 * The lab page's choice of the engines compiled to WebAssembly (Rapier, Box2D): off unless
 * ticked (or named in the page's `engines=` parameter), because each is a download of its own
 * (src/lab/engineLoad.ts loads it in the workers only when a run includes its methods). The grid
 * runs and the "more balls" runs both take their methods from here.
 */
import {
  METHOD_NAMES,
  ON_DEMAND_ENGINES,
  onDemandEngineOf,
  type MethodName,
  type OnDemandEngine,
} from '../../lab/names';

/** The on-demand engines, in the order of the page's boxes. */
export const ENGINE_IDS = Object.keys(ON_DEMAND_ENGINES) as OnDemandEngine[];

/** True when `text` names an on-demand engine. */
export function isEngineId(text: string): text is OnDemandEngine {
  return (ENGINE_IDS as readonly string[]).includes(text);
}

/** The methods a run covers: every built-in one and the chosen engines', in table order. */
export function methodsWith(engines: readonly OnDemandEngine[]): MethodName[] {
  return METHOD_NAMES.filter((m) => {
    const e = onDemandEngineOf(m);
    return e === null || engines.includes(e);
  });
}

/** The page's engine boxes (one checkbox per engine, its value the engine's id). */
export class EngineChoice {
  constructor(
    private readonly boxes: readonly HTMLInputElement[],
    initial: readonly OnDemandEngine[],
    onChange: () => void,
  ) {
    for (const box of boxes) {
      box.checked = isEngineId(box.value) && initial.includes(box.value);
      box.addEventListener('change', onChange);
    }
  }

  /** The engines ticked now. */
  chosen(): OnDemandEngine[] {
    return this.boxes
      .filter((b) => b.checked && isEngineId(b.value))
      .map((b) => b.value as OnDemandEngine);
  }

  /** The methods a run covers now. */
  methods(): MethodName[] {
    return methodsWith(this.chosen());
  }

  /** Locks the boxes while a run holds the workers. */
  setDisabled(disabled: boolean): void {
    for (const b of this.boxes) b.disabled = disabled;
  }
}
