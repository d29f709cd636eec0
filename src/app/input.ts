/**
 * Input sampled for the fixed-step rules, so scene rules never touch the DOM.
 *
 * Keyboard: events are collected between ticks; `sample()` returns a frozen snapshot with the keys
 * held (`down`), newly pressed this tick (`pressed`) and released this tick (`released`). A key
 * pressed and released between two samples still shows up as pressed (and released) once.
 * Keys are `KeyboardEvent.code` values ('ArrowUp', 'KeyW', 'Space', …), independent of layout.
 *
 * Pointer: `attachPointer` wires pointer events (mouse, pen and touch alike) with
 * `setPointerCapture`, `touch-action: none` and `pointercancel`, and reports positions in CSS
 * pixels relative to the element's top-left corner. `startGrab`/`dragTo` keep a grab offset so a
 * dragged object never jumps to the pointer.
 */

import type { Vec2 } from '../physics';

export type KeySnapshot = Readonly<{
  down: ReadonlySet<string>;
  pressed: ReadonlySet<string>;
  released: ReadonlySet<string>;
}>;

export type KeyboardOptions = Readonly<{
  /** Codes whose browser default (scrolling, for arrows and Space) is prevented. */
  preventDefault?: readonly string[];
}>;

export type Keyboard = {
  /** Returns this tick's snapshot and starts collecting the next one. */
  sample(): KeySnapshot;
  /** Forgets every held key (for example when the window loses focus). */
  releaseAll(): void;
  dispose(): void;
};

type KeyEventLike = Event & { code?: string; repeat?: boolean; target: EventTarget | null };

type ControlLike = {
  tagName?: unknown;
  type?: unknown;
  isContentEditable?: unknown;
  getAttribute?: (name: string) => string | null;
};

/** Input types whose keys are all typing (every key belongs to the field). */
const TEXT_INPUTS = new Set([
  'text',
  'number',
  'search',
  'email',
  'password',
  'tel',
  'url',
  'date',
  'datetime-local',
  'month',
  'time',
  'week',
]);
const RANGE_KEYS = new Set([
  'ArrowUp',
  'ArrowDown',
  'ArrowLeft',
  'ArrowRight',
  'Home',
  'End',
  'PageUp',
  'PageDown',
]);
const PRESS_KEYS = new Set(['Space', 'Enter', 'NumpadEnter']);
const CAPTURE = { capture: true } as const;

/**
 * True when the focused element `target` uses the key `code` itself, so the game must leave it
 * alone (not count it, not prevent its default):
 * - text fields, textareas, selects and contenteditable: every key (typing, choosing);
 * - a button (or link, summary, checkbox, radio, colour or file input): Space and Enter press it;
 * - a range slider and a radio group: the arrow, Home/End and Page keys move it.
 * Every other key goes to the game, so W, S, P or "." work after any click in a panel (ticking a
 * lil-gui checkbox must not take the keyboard away from the game).
 */
export function keyBelongsToControl(target: unknown, code: string): boolean {
  const el = target as ControlLike | null;
  if (!el || typeof el.tagName !== 'string') return false;
  if (el.isContentEditable === true) return true;
  const tag = el.tagName.toUpperCase();
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  if (tag === 'INPUT') {
    const type = typeof el.type === 'string' ? el.type.toLowerCase() : 'text';
    if (TEXT_INPUTS.has(type)) return true;
    if (type === 'range') return RANGE_KEYS.has(code);
    if (type === 'radio') return RANGE_KEYS.has(code) || code === 'Space';
    if (type === 'checkbox') return code === 'Space';
    return PRESS_KEYS.has(code); // button, submit, reset, color, file, …
  }
  const role = el.getAttribute?.('role') ?? null;
  if (
    tag === 'BUTTON' ||
    tag === 'SUMMARY' ||
    tag === 'A' ||
    role === 'button' ||
    role === 'link'
  ) {
    return PRESS_KEYS.has(code);
  }
  if (role === 'slider' || role === 'spinbutton') return RANGE_KEYS.has(code);
  if (role === 'textbox' || role === 'combobox' || role === 'listbox') return true;
  return false;
}

/**
 * Listens for keys on `target`: pass `document`, so keys from any focused element reach the game
 * (see keyBelongsToControl for the keys a focused control keeps). `blurTarget` (usually
 * `window`) releases all keys on blur.
 */
export function createKeyboard(
  target: EventTarget,
  options: KeyboardOptions = {},
  blurTarget: EventTarget | null = target,
): Keyboard {
  const prevent = new Set(options.preventDefault ?? []);
  const down = new Set<string>();
  let pressed = new Set<string>();
  let released = new Set<string>();

  const onDown = (e: Event): void => {
    const ev = e as KeyEventLike;
    if (!ev.code || keyBelongsToControl(ev.target, ev.code)) return;
    if (prevent.has(ev.code)) ev.preventDefault();
    if (ev.repeat || down.has(ev.code)) return;
    down.add(ev.code);
    pressed.add(ev.code);
  };
  const onUp = (e: Event): void => {
    const ev = e as KeyEventLike;
    if (!ev.code) return;
    // A button presses on Space's keyup: preventing that default swallowed the press.
    if (prevent.has(ev.code) && !keyBelongsToControl(ev.target, ev.code)) ev.preventDefault();
    if (!down.delete(ev.code)) return;
    released.add(ev.code);
  };
  const releaseAll = (): void => {
    for (const code of down) released.add(code);
    down.clear();
  };

  // Capture phase: lil-gui stops every key event inside its controllers from bubbling (so a
  // bubbling listener never heard W after a checkbox click); capturing at the document sees them
  // first, and keyBelongsToControl still leaves a control the keys it uses.
  target.addEventListener('keydown', onDown, CAPTURE);
  target.addEventListener('keyup', onUp, CAPTURE);
  blurTarget?.addEventListener('blur', releaseAll);

  return {
    sample() {
      const snap: KeySnapshot = Object.freeze({
        down: new Set(down),
        pressed,
        released,
      });
      pressed = new Set();
      released = new Set();
      return snap;
    },
    releaseAll,
    dispose() {
      target.removeEventListener('keydown', onDown, CAPTURE);
      target.removeEventListener('keyup', onUp, CAPTURE);
      blurTarget?.removeEventListener('blur', releaseAll);
    },
  };
}

export type PointerInfo = Readonly<{
  id: number;
  pointerType: string;
  /** `PointerEvent.button` of the press (0 main, 2 secondary). */
  button: number;
}>;

export type PointerCancelReason = 'pointercancel' | 'second-button' | 'lost-capture' | 'api';

export type PointerHandlers = Readonly<{
  /** A press; return false to ignore it (no capture, no drag). */
  down?(p: Vec2, info: PointerInfo): boolean | void;
  /** Movement of the captured pointer. */
  move?(p: Vec2, info: PointerInfo): void;
  /** Release of the captured pointer. */
  up?(p: Vec2, info: PointerInfo): void;
  /** The drag ended without a release: the browser took the pointer, or a second button. */
  cancel?(reason: PointerCancelReason): void;
  /** Movement with no drag (hover), e.g. to highlight a handle. */
  hover?(p: Vec2): void;
}>;

export type PointerControl = {
  /** True while a press is being dragged. */
  readonly active: boolean;
  /** Ends the current drag as cancelled (for Esc). */
  cancel(): void;
  dispose(): void;
};

type PointerLike = {
  pointerId: number;
  pointerType: string;
  button: number;
  clientX: number;
  clientY: number;
  isPrimary?: boolean;
  preventDefault(): void;
};

/** Position of a client-space point relative to `el`'s content box top-left, in CSS pixels. */
export function relativePoint(
  el: Pick<Element, 'getBoundingClientRect' | 'clientLeft' | 'clientTop'>,
  clientX: number,
  clientY: number,
): Vec2 {
  const r = el.getBoundingClientRect();
  return { x: clientX - r.left - el.clientLeft, y: clientY - r.top - el.clientTop };
}

/** Wires one-pointer dragging on `el`; returns a control to cancel or detach. */
export function attachPointer(el: HTMLElement, handlers: PointerHandlers): PointerControl {
  el.style.touchAction = 'none';
  let activeId: number | null = null;
  let info: PointerInfo | null = null;

  const at = (e: PointerLike): Vec2 => relativePoint(el, e.clientX, e.clientY);

  const end = (): void => {
    const id = activeId;
    activeId = null;
    info = null;
    if (id !== null && el.hasPointerCapture?.(id)) el.releasePointerCapture(id);
  };
  const cancelWith = (reason: PointerCancelReason): void => {
    if (activeId === null) return;
    end();
    handlers.cancel?.(reason);
  };

  const onDown = (ev: Event): void => {
    const e = ev as unknown as PointerLike;
    if (activeId !== null) {
      // A second button or second finger while dragging cancels the drag (docs/pool.md, "Pointer rules").
      e.preventDefault();
      cancelWith('second-button');
      return;
    }
    const i: PointerInfo = { id: e.pointerId, pointerType: e.pointerType, button: e.button };
    if (handlers.down?.(at(e), i) === false) return;
    e.preventDefault();
    activeId = e.pointerId;
    info = i;
    try {
      el.setPointerCapture(e.pointerId);
    } catch {
      // The pointer may already be gone (synthetic events); dragging still works inside el.
    }
  };
  const onMove = (ev: Event): void => {
    const e = ev as unknown as PointerLike;
    if (activeId === null) {
      handlers.hover?.(at(e));
      return;
    }
    if (e.pointerId !== activeId || !info) return;
    handlers.move?.(at(e), info);
  };
  const onUp = (ev: Event): void => {
    const e = ev as unknown as PointerLike;
    if (e.pointerId !== activeId || !info) return;
    const i = info;
    const p = at(e);
    end();
    handlers.up?.(p, i);
  };
  const onCancel = (ev: Event): void => {
    const e = ev as unknown as PointerLike;
    if (e.pointerId === activeId) cancelWith('pointercancel');
  };
  const onLost = (ev: Event): void => {
    const e = ev as unknown as PointerLike;
    if (e.pointerId === activeId) cancelWith('lost-capture');
  };
  const onContextMenu = (ev: Event): void => ev.preventDefault();

  el.addEventListener('pointerdown', onDown);
  el.addEventListener('pointermove', onMove);
  el.addEventListener('pointerup', onUp);
  el.addEventListener('pointercancel', onCancel);
  el.addEventListener('lostpointercapture', onLost);
  el.addEventListener('contextmenu', onContextMenu);

  return {
    get active() {
      return activeId !== null;
    },
    cancel() {
      cancelWith('api');
    },
    dispose() {
      end();
      el.removeEventListener('pointerdown', onDown);
      el.removeEventListener('pointermove', onMove);
      el.removeEventListener('pointerup', onUp);
      el.removeEventListener('pointercancel', onCancel);
      el.removeEventListener('lostpointercapture', onLost);
      el.removeEventListener('contextmenu', onContextMenu);
    },
  };
}

/** A grab of an object at `origin` by a pointer at `pointer` (same units, e.g. world). */
export type Grab = Readonly<{ offset: Vec2 }>;

/** Starts a grab: remembers where on the object the pointer took hold. */
export function startGrab(pointer: Vec2, origin: Vec2): Grab {
  return { offset: { x: origin.x - pointer.x, y: origin.y - pointer.y } };
}

/** Where the grabbed object goes when the pointer is at `pointer`: pointer + grab offset. */
export function dragTo(grab: Grab, pointer: Vec2): Vec2 {
  return { x: pointer.x + grab.offset.x, y: pointer.y + grab.offset.y };
}
