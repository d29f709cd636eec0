/**
 * The Pong guide host sets a step up in two moves: the step's physics (which may have to load the
 * engine) and then its scene. A student who picks another step while the engine is still loading
 * must end on the step they picked: the first step's scene must not land on top of it when its
 * slow physics switch finally settles.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { pongGuideHost } from '../../../src/app/guide/pongHost';
import { GUIDE_STEPS } from '../../../src/app/guide/steps';

const step = (id: string) => GUIDE_STEPS.find((s) => s.id === id)!;

type Hooked = { ricochet?: unknown };
const g = globalThis as unknown as { window?: Hooked };

afterEach(() => {
  delete g.window;
});

/**
 * A page whose setPhysics answers when the test says, one pending switch per call (the page's own
 * switch cancels an earlier one; here only the order of the answers matters).
 */
function page() {
  const pending: (() => void)[] = [];
  const did: string[] = [];
  g.window = {
    ricochet: {
      state: () => ({ physics: 'hand-written' }),
      setPhysics: (p: string) =>
        new Promise<void>((done) => pending.push(() => (did.push(`${p} answered`), done()))),
    },
  };
  const host = pongGuideHost({
    watch: () => did.push('watch'),
    debug: (open) => did.push(`debug ${open}`),
    showDemo: (name) => did.push(`demo ${name}`),
  });
  const settle = async (k: number) => {
    pending[k]!();
    await Promise.resolve();
    await Promise.resolve();
  };
  return { host, did, settle };
}

describe('pongGuideHost', () => {
  it('sets a step up once its physics is in: the debugger, then the demo', async () => {
    const { host, did, settle } = page();
    host.apply(step('q3b'));
    expect(did).toEqual([]);
    await settle(0);
    expect(did).toEqual(['hand-written answered', 'debug true', 'demo noPositionCorrection']);
  });

  it('a step picked while the last one is still loading the engine is the one set up', async () => {
    const { host, did, settle } = page();
    host.apply(step('part1')); // the engine: slow
    host.apply(step('q3b')); // picked before it arrived
    await settle(1);
    await settle(0); // the engine arrives last
    expect(did).toEqual([
      'hand-written answered',
      'debug true',
      'demo noPositionCorrection',
      'engine answered',
    ]);
    expect(did).not.toContain('watch');
  });

  it('a step of the other page picked meanwhile leaves the scene alone', async () => {
    const { host, did, settle } = page();
    host.apply(step('part1'));
    host.release();
    await settle(0);
    expect(did).toEqual(['engine answered']);
  });
});
