import { describe, expect, it } from 'vitest';
import {
  attachPointer,
  createKeyboard,
  dragTo,
  keyBelongsToControl,
  startGrab,
} from '../../src/app/input';

function key(type: 'keydown' | 'keyup', code: string, extra: { repeat?: boolean } = {}) {
  return Object.assign(new Event(type, { cancelable: true }), { code, repeat: false, ...extra });
}

/** A key event as if it came from (bubbled up from) the focused element `from`. */
function keyFrom(type: 'keydown' | 'keyup', code: string, from: object) {
  const ev = key(type, code);
  Object.defineProperty(ev, 'target', { value: from });
  return ev;
}
const input = (type: string) => ({ tagName: 'INPUT', type });
const BUTTON = { tagName: 'BUTTON', getAttribute: () => null };

describe('keys at the document, form controls excepted', () => {
  // Issue 10 item 2: after ticking a lil-gui checkbox (focus stays on the <input>), W moved the
  // paddle 0.00 and P did not pause, because every key from an INPUT was dropped; and Space
  // never pressed a focused button, because the game prevented Space's default everywhere.
  it('game keys still count while a checkbox, a range or a button has focus', () => {
    const doc = new EventTarget();
    const kb = createKeyboard(doc, { preventDefault: ['Space', 'ArrowUp'] });
    doc.dispatchEvent(keyFrom('keydown', 'KeyW', input('checkbox')));
    doc.dispatchEvent(keyFrom('keydown', 'Period', BUTTON));
    doc.dispatchEvent(keyFrom('keydown', 'KeyS', input('range')));
    expect([...kb.sample().pressed].sort()).toEqual(['KeyS', 'KeyW', 'Period']);
  });

  it('Space and Enter on a focused button are the button’s: not counted, default not prevented', () => {
    const doc = new EventTarget();
    const kb = createKeyboard(doc, { preventDefault: ['Space', 'Enter'] });
    const space = keyFrom('keydown', 'Space', BUTTON);
    const spaceUp = keyFrom('keyup', 'Space', BUTTON); // a button presses on Space's keyup
    const enter = keyFrom('keydown', 'Enter', { tagName: 'DIV', getAttribute: () => 'button' });
    doc.dispatchEvent(space);
    doc.dispatchEvent(enter);
    doc.dispatchEvent(spaceUp);
    expect(space.defaultPrevented).toBe(false);
    expect(spaceUp.defaultPrevented).toBe(false);
    expect(enter.defaultPrevented).toBe(false);
    expect(kb.sample().pressed.size).toBe(0);
    // The same Space away from any control is the game's, and its scrolling is prevented.
    const free = keyFrom('keydown', 'Space', { tagName: 'CANVAS' });
    doc.dispatchEvent(free);
    expect(free.defaultPrevented).toBe(true);
    expect(kb.sample().pressed.has('Space')).toBe(true);
  });

  it('every key is typing in text fields, textareas, selects and contenteditable', () => {
    for (const from of [
      input('text'),
      input('number'),
      { tagName: 'TEXTAREA' },
      { tagName: 'SELECT' },
      { tagName: 'DIV', isContentEditable: true },
    ]) {
      for (const code of ['KeyW', 'KeyP', 'Space', 'ArrowUp', 'Period']) {
        expect(keyBelongsToControl(from, code), `${JSON.stringify(from)} ${code}`).toBe(true);
      }
    }
  });

  it('a slider keeps its arrows; a checkbox keeps only Space; a non-element target keeps nothing', () => {
    expect(keyBelongsToControl(input('range'), 'ArrowUp')).toBe(true);
    expect(keyBelongsToControl(input('range'), 'KeyW')).toBe(false);
    expect(keyBelongsToControl(input('checkbox'), 'Space')).toBe(true);
    expect(keyBelongsToControl(input('checkbox'), 'Enter')).toBe(false);
    expect(keyBelongsToControl(input('checkbox'), 'ArrowUp')).toBe(false);
    expect(keyBelongsToControl(null, 'Space')).toBe(false);
    expect(keyBelongsToControl(new EventTarget(), 'Space')).toBe(false);
  });

  it('a key held when focus moves into a text field is still released there', () => {
    const doc = new EventTarget();
    const kb = createKeyboard(doc);
    doc.dispatchEvent(keyFrom('keydown', 'KeyW', { tagName: 'CANVAS' }));
    kb.sample();
    doc.dispatchEvent(keyFrom('keyup', 'KeyW', input('text')));
    const s = kb.sample();
    expect(s.released.has('KeyW')).toBe(true);
    expect(s.down.size).toBe(0);
  });
});

describe('createKeyboard', () => {
  it('reports pressed, down and released per sample', () => {
    const win = new EventTarget();
    const kb = createKeyboard(win);
    win.dispatchEvent(key('keydown', 'KeyW'));
    let s = kb.sample();
    expect([...s.pressed]).toEqual(['KeyW']);
    expect(s.down.has('KeyW')).toBe(true);
    s = kb.sample();
    expect(s.pressed.size).toBe(0);
    expect(s.down.has('KeyW')).toBe(true);
    win.dispatchEvent(key('keyup', 'KeyW'));
    s = kb.sample();
    expect([...s.released]).toEqual(['KeyW']);
    expect(s.down.size).toBe(0);
  });

  it('keeps a tap that starts and ends between two samples', () => {
    const win = new EventTarget();
    const kb = createKeyboard(win);
    win.dispatchEvent(key('keydown', 'Space'));
    win.dispatchEvent(key('keyup', 'Space'));
    const s = kb.sample();
    expect(s.pressed.has('Space')).toBe(true);
    expect(s.released.has('Space')).toBe(true);
    expect(s.down.has('Space')).toBe(false);
  });

  it('ignores auto-repeat and earlier snapshots are not changed later', () => {
    const win = new EventTarget();
    const kb = createKeyboard(win);
    win.dispatchEvent(key('keydown', 'ArrowUp'));
    const first = kb.sample();
    win.dispatchEvent(key('keydown', 'ArrowUp', { repeat: true }));
    win.dispatchEvent(key('keyup', 'ArrowUp'));
    expect(kb.sample().pressed.size).toBe(0);
    expect(first.down.has('ArrowUp')).toBe(true);
    expect(first.released.size).toBe(0);
  });

  it('prevents the default only for listed codes', () => {
    const win = new EventTarget();
    createKeyboard(win, { preventDefault: ['ArrowDown'] });
    const a = key('keydown', 'ArrowDown');
    const b = key('keydown', 'KeyQ');
    win.dispatchEvent(a);
    win.dispatchEvent(b);
    expect(a.defaultPrevented).toBe(true);
    expect(b.defaultPrevented).toBe(false);
  });

  it('releases every key on blur and stops listening after dispose', () => {
    const win = new EventTarget();
    const kb = createKeyboard(win);
    win.dispatchEvent(key('keydown', 'KeyS'));
    kb.sample();
    win.dispatchEvent(new Event('blur'));
    const s = kb.sample();
    expect(s.released.has('KeyS')).toBe(true);
    expect(s.down.size).toBe(0);
    kb.dispose();
    win.dispatchEvent(key('keydown', 'KeyS'));
    expect(kb.sample().pressed.size).toBe(0);
  });
});

/** Enough of an HTMLElement for attachPointer: events, a rect at (100, 50), pointer capture. */
function fakeElement() {
  const el = new EventTarget() as EventTarget & Record<string, unknown>;
  const captured = new Set<number>();
  Object.assign(el, {
    style: {} as Record<string, string>,
    clientLeft: 2,
    clientTop: 3,
    getBoundingClientRect: () => ({ left: 100, top: 50, width: 400, height: 300 }),
    setPointerCapture: (id: number) => captured.add(id),
    releasePointerCapture: (id: number) => {
      captured.delete(id);
      el.dispatchEvent(pointer('lostpointercapture', id, 0, 0));
    },
    hasPointerCapture: (id: number) => captured.has(id),
  });
  return { el: el as unknown as HTMLElement, captured };
}

function pointer(type: string, pointerId: number, clientX: number, clientY: number, button = 0) {
  return Object.assign(new Event(type, { cancelable: true }), {
    pointerId,
    clientX,
    clientY,
    button,
    pointerType: 'touch',
  });
}

describe('attachPointer', () => {
  it('sets touch-action none, captures the pointer and reports CSS pixels relative to the element', () => {
    const { el, captured } = fakeElement();
    const log: string[] = [];
    attachPointer(el, {
      down: (p) => void log.push(`down ${p.x},${p.y}`),
      move: (p) => void log.push(`move ${p.x},${p.y}`),
      up: (p) => void log.push(`up ${p.x},${p.y}`),
    });
    expect(el.style.touchAction).toBe('none');
    el.dispatchEvent(pointer('pointerdown', 7, 112, 63));
    expect(captured.has(7)).toBe(true);
    el.dispatchEvent(pointer('pointermove', 7, 152, 83));
    el.dispatchEvent(pointer('pointerup', 7, 162, 93));
    expect(captured.has(7)).toBe(false);
    expect(log).toEqual(['down 10,10', 'move 50,30', 'up 60,40']);
  });

  it('treats pointercancel as a cancel, not a release', () => {
    const { el } = fakeElement();
    const log: string[] = [];
    const ctl = attachPointer(el, {
      up: () => void log.push('up'),
      cancel: (r) => void log.push(`cancel ${r}`),
    });
    el.dispatchEvent(pointer('pointerdown', 1, 0, 0));
    expect(ctl.active).toBe(true);
    el.dispatchEvent(pointer('pointercancel', 1, 0, 0));
    el.dispatchEvent(pointer('pointerup', 1, 0, 0));
    expect(log).toEqual(['cancel pointercancel']);
    expect(ctl.active).toBe(false);
  });

  it('a second button during a drag cancels it; cancel() does too', () => {
    const { el } = fakeElement();
    const log: string[] = [];
    const ctl = attachPointer(el, { cancel: (r) => void log.push(r) });
    el.dispatchEvent(pointer('pointerdown', 1, 0, 0));
    el.dispatchEvent(pointer('pointerdown', 2, 0, 0, 2));
    expect(ctl.active).toBe(false);
    el.dispatchEvent(pointer('pointerdown', 1, 0, 0));
    ctl.cancel();
    expect(log).toEqual(['second-button', 'api']);
  });

  it('ignores a press when down() returns false and reports hover without a drag', () => {
    const { el, captured } = fakeElement();
    const hovers: number[] = [];
    const moves: number[] = [];
    const ctl = attachPointer(el, {
      down: () => false,
      move: (p) => void moves.push(p.x),
      hover: (p) => void hovers.push(p.x),
    });
    el.dispatchEvent(pointer('pointerdown', 1, 150, 60));
    expect(ctl.active).toBe(false);
    expect(captured.size).toBe(0);
    el.dispatchEvent(pointer('pointermove', 1, 150, 60));
    expect(hovers).toEqual([48]);
    expect(moves).toEqual([]);
  });
});

describe('grab helpers', () => {
  it('keep the grab offset so the object does not jump to the pointer', () => {
    const grab = startGrab({ x: 10, y: 10 }, { x: 12, y: 7 });
    expect(dragTo(grab, { x: 10, y: 10 })).toEqual({ x: 12, y: 7 });
    expect(dragTo(grab, { x: 20, y: -5 })).toEqual({ x: 22, y: -8 });
  });
});
