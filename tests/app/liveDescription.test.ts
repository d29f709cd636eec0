/**
 * The canvas's live description writes at most once per `everyMs`, and an offer that came too
 * soon is written when it falls due: a loop that sleeps once its scene is at rest makes no more
 * offers, and the words must still say the scene is at rest, not "moving".
 */
import { describe, expect, it } from 'vitest';
import { attachLiveDescription } from '../../src/app/liveDescription';

/** Just enough of a canvas and its document: attributes, `after`, getElementById. */
function fakeCanvas() {
  const els: Record<string, { id: string; textContent: string }> = {};
  const attrs: Record<string, string> = {};
  const doc = {
    getElementById: (id: string) => els[id] ?? null,
    createElement: () => ({
      id: '',
      className: '',
      textContent: '',
      setAttribute() {},
    }),
  };
  const canvas = {
    id: 'scene',
    ownerDocument: doc,
    getAttribute: (k: string) => attrs[k] ?? null,
    setAttribute: (k: string, v: string) => void (attrs[k] = v),
    after: (el: { id: string; textContent: string }) => void (els[el.id] = el),
  };
  return { canvas: canvas as unknown as HTMLElement, attrs };
}

function setup() {
  let t = 0;
  const timers: Array<{ at: number; fn: () => void }> = [];
  const { canvas, attrs } = fakeCanvas();
  const live = attachLiveDescription(canvas, {
    everyMs: 1000,
    clock: () => t,
    later: (fn, ms) => void timers.push({ at: t + ms, fn }),
  });
  const advance = (ms: number): void => {
    t += ms;
    for (const timer of timers.splice(0)) {
      if (timer.at <= t) timer.fn();
      else timers.push(timer);
    }
  };
  return { live, advance, timers, attrs };
}

describe('attachLiveDescription', () => {
  it('names the paragraph from the canvas and writes the first offer at once', () => {
    const s = setup();
    expect(s.attrs['aria-describedby']).toBe('scene-description');
    s.live.offer(() => 'moving');
    expect(s.live.element.textContent).toBe('moving');
    expect(s.timers).toHaveLength(0);
  });

  it('writes the last offer when it falls due, though no offer follows it', () => {
    const s = setup();
    s.live.offer(() => 'moving');
    s.advance(300);
    s.live.offer(() => 'still moving');
    s.advance(300);
    s.live.offer(() => 'at rest'); // the scene's last frame: the loop sleeps after it
    expect(s.live.element.textContent).toBe('moving');
    expect(s.timers).toHaveLength(1); // one timer for the burst, not one per offer
    s.advance(399);
    expect(s.live.element.textContent).toBe('moving');
    s.advance(1);
    expect(s.live.element.textContent).toBe('at rest');
  });

  it('builds the words only when they are written, and once per write', () => {
    const s = setup();
    let made = 0;
    const make = (): string => `frame ${++made}`;
    s.live.offer(make);
    for (let i = 0; i < 50; i++) {
      s.advance(10);
      s.live.offer(make);
    }
    expect(made).toBe(1);
    s.advance(1000);
    expect(made).toBe(2);
    expect(s.live.element.textContent).toBe('frame 2');
  });

  it('a write made now (a user action) drops the offer waiting, and restarts the wait', () => {
    const s = setup();
    s.live.offer(() => 'a');
    s.advance(100);
    s.live.offer(() => 'stale');
    s.live.now(() => 'dragged');
    s.advance(900); // the timer fires with nothing pending
    expect(s.live.element.textContent).toBe('dragged');
    s.live.offer(() => 'soon'); // 900 ms after the write: not due yet
    expect(s.live.element.textContent).toBe('dragged');
    s.advance(100);
    expect(s.live.element.textContent).toBe('soon');
  });
});
