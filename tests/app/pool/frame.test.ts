/**
 * One frame of the pool page derives the worksheet's overlay once: the canvas, the inset, the
 * side panel, the live description and the hook's snapshot read one view-model (drawFrame in
 * src/app/pool/pageFrame.ts, SceneController `frame`). The overlay is counted where the app
 * asks for it (the sim's index); the drawing is replaced by a recorder, so no canvas is needed.
 * The address is encoded only on a changed scene.
 */
import { beforeEach, describe, expect, it, vi } from 'vitest';
import * as sim from '../../../src/sim/worksheet';

const calls = vi.hoisted(() => ({ overlay: 0, drawn: [] as unknown[] }));
vi.mock('../../../src/sim/worksheet', async (importOriginal) => {
  const real = await importOriginal<typeof sim>();
  return {
    ...real,
    worksheetOverlay: (...args: Parameters<typeof real.worksheetOverlay>) => {
      calls.overlay++;
      return real.worksheetOverlay(...args);
    },
  };
});
vi.mock('../../../src/render/pool/worksheetRender', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../../src/render/pool/worksheetRender')>();
  return {
    ...real,
    drawWorksheet: (_ctx: unknown, f: { overlay: unknown }) => void calls.drawn.push(f.overlay),
    drawBounceInset: () => {},
  };
});

const { createWorksheet } = sim;
const { createWorksheetController } = await import('../../../src/app/pool/worksheetController');
const { drawFrame } = await import('../../../src/app/pool/pageFrame');
const { createPageView } = await import('../../../src/app/pool/pageView');
const { createSidePanel } = await import('../../../src/app/pool/sidePanel');
const { linkWriter } = await import('../../../src/app/pool/links');
const { ALL_WORKSHEET_LAYERS } = await import('../../../src/render/pool/worksheetRender');

/** Just enough of an element for the side panel: children, text, dataset. */
class FakeEl {
  children: unknown[] = [];
  dataset: Record<string, string> = {};
  hidden = false;
  textContent = '';
  className = '';
  setAttribute() {}
  append(...n: unknown[]) {
    this.children.push(...n);
  }
  replaceChildren(...n: unknown[]) {
    this.children = n;
  }
}

function page() {
  vi.stubGlobal('document', {
    createElement: () => new FakeEl(),
    createTextNode: (text: string) => ({ text }),
  });
  const c = createWorksheetController(
    createWorksheet(),
    { play: () => {}, notify: () => {}, limits: { trailPoints: 40, logLines: 40, marks: 30 } },
    { maxSpeed: 20 },
  );
  const size = { width: 1280, height: 720 };
  const canvas = { ctx: {} as CanvasRenderingContext2D, size, clear: () => {} };
  const sideEls = {
    status: new FakeEl(),
    numbers: new FakeEl(),
    note: new FakeEl(),
    log: new FakeEl(),
    model: new FakeEl(),
    help: new FakeEl(),
  };
  const side = createSidePanel(sideEls as unknown as Parameters<typeof createSidePanel>[0]);
  side.show(c);
  const written: string[] = [];
  let encoded = 0;
  let t = 0;
  const paused = true;
  const links = linkWriter(
    {
      key: () => [c.state, paused],
      search: () => {
        encoded++;
        return c.url(paused);
      },
    },
    { now: () => (t += 1000), later: () => {}, replace: (s) => void written.push(s) },
  );
  const descriptions: string[] = [];
  const parts = {
    active: () => c,
    paused: () => paused,
    canvas,
    inset: canvas,
    insetStage: { dataset: {} } as unknown as HTMLElement,
    view: createPageView(
      () => size,
      () => c,
      { mark: null, scene: 'worksheet' },
      () => false,
    ),
    pointer: { gesture: null, hover: null },
    layers: () => ({ ...ALL_WORKSHEET_LAYERS, aim: true }),
    side,
    // Every frame is a description that is due: the worst case for the count.
    live: { offer: (make: () => string) => void descriptions.push(make()) },
    links,
  };
  return {
    c,
    draw: () => drawFrame(parts),
    sideEls,
    written,
    descriptions,
    encoded: () => encoded,
  };
}

describe('a pool frame', () => {
  beforeEach(() => {
    calls.overlay = 0;
    calls.drawn = [];
  });

  it('derives the overlay once for the canvas, inset, side panel, description and snapshot', () => {
    const p = page();
    const frame = p.draw();
    expect(calls.overlay).toBe(1);
    // Each reader got its part from that one derivation.
    expect(p.sideEls.status.textContent).toBe('no collision');
    expect(p.sideEls.numbers.children.length).toBeGreaterThan(0);
    expect(p.descriptions).toHaveLength(1);
    expect(calls.drawn).toHaveLength(1);
    expect((frame.snapshot() as { overlay: unknown }).overlay).toBe(calls.drawn[0]);
    expect(calls.overlay).toBe(1);
  });

  it('derives it once more per frame while the ball moves, not once per reader', () => {
    const p = page();
    p.c.shoot({ x: 4, y: 1 });
    for (let i = 0; i < 5; i++) {
      p.c.step(p.c.dt);
      p.draw();
    }
    expect(calls.overlay).toBe(5);
    expect(calls.drawn).toHaveLength(5);
  });

  it('writes the address once, then not on unchanged frames, then once after a change', () => {
    const p = page();
    p.draw();
    expect(p.written).toHaveLength(1);
    expect(p.encoded()).toBe(1);
    for (let i = 0; i < 10; i++) p.draw();
    expect(p.written).toHaveLength(1);
    expect(p.encoded()).toBe(1); // an unchanged frame is not even encoded
    p.c.drag({ kind: 'ball', id: 0 }, { x: 1, y: 2 });
    p.draw();
    p.draw();
    expect(p.written).toHaveLength(2);
    expect(p.written[1]).toContain('ball=1,2');
    expect(p.encoded()).toBe(2);
  });
});
