import { describe, expect, it } from 'vitest';
import { cancel, isChord, move, press, release } from '../../../src/app/pool/gestures';

const ball = { kind: 'ball' as const, id: 3 };

describe('gestures', () => {
  it('dragging a ball keeps the grab offset, and a cancel puts it back where it started', () => {
    const down = press({ x: 1.1, y: 2 }, { target: ball, origin: { x: 1, y: 2 } }, null);
    expect(down.effects).toEqual([{ type: 'move', target: ball, to: { x: 1, y: 2 } }]); // stops it
    const moved = move(down.gesture, { x: 5.1, y: 3 });
    expect(moved.effects).toEqual([{ type: 'move', target: ball, to: { x: 5, y: 3 } }]);
    expect(cancel(moved.gesture).effects).toEqual([
      { type: 'move', target: ball, to: { x: 1, y: 2 } },
    ]);
    expect(release(moved.gesture, { x: 6, y: 3 }).effects).toEqual([]); // a drag never shoots
  });

  it('a press on the cloth aims the cue; release shoots from the press and the pointer', () => {
    const down = press({ x: 0, y: 0 }, null, null);
    expect(down.gesture).toEqual({ kind: 'cue', press: { x: 0, y: 0 }, pointer: { x: 0, y: 0 } });
    const aimed = move(down.gesture, { x: -1, y: 0 });
    expect(aimed.effects).toEqual([]);
    expect(release(aimed.gesture, { x: -2, y: 0 }).effects).toEqual([
      { type: 'shoot', press: { x: 0, y: 0 }, pointer: { x: -2, y: 0 } },
    ]);
    expect(cancel(aimed.gesture).effects).toEqual([]); // a cancelled cue shoots nothing
  });

  it('refuses the cue while it cannot be used, and says why', () => {
    const r = press({ x: 0, y: 0 }, null, 'Wait until the balls stop, then shoot.');
    expect(r.gesture).toBeNull();
    expect(r.refused).toMatch(/Wait/);
  });

  // Chromium sends no second pointerdown for a chord: only pointermove with `buttons` changed.
  it('sees a second button in pointermove buttons (1 main, 2 right, 4 middle)', () => {
    expect(isChord(1)).toBe(false);
    expect(isChord(0)).toBe(false);
    expect(isChord(3)).toBe(true);
    expect(isChord(5)).toBe(true);
  });
});
