/* eslint-disable @typescript-eslint/no-unused-vars -- the file is one function, embedded as text (realm/script.ts) */
/**
 * The first code of every worker that runs a student's code (src/app/student/realm/script.ts
 * puts this text, verbatim, at the top of the worker's script; the bundler never touches it).
 * It runs before any student code exists and:
 *
 * - keeps for our own use what the rest of our code in the worker needs (postMessage, the message
 *   event's data getter, Reflect.apply, Object.create …), captured now, so a student who later
 *   replaces a built-in (Array.prototype.map, Math.abs, MessageEvent.prototype.data) changes
 *   only what their own code sees;
 * - takes away everything that reaches the network, other workers, the page, storage or another
 *   tab (fetch, importScripts, Worker, BroadcastChannel, indexedDB, caches, navigator.locks),
 *   and postMessage and close, on the global and on its prototypes, so the only way out of the
 *   worker is the captured postMessage;
 * - offers Vector2 and a console whose output is posted to the page (the "console" under the
 *   results; C#'s Debug.Log writes to it).
 *
 * Nothing of ours that judges is ever in this worker: the page sends arguments and reads back
 * plain copies of what the student's function returned (docs/student.md).
 */
function sealRealm(scope, Vector2) {
  'use strict';
  const apply = Reflect.apply;
  const defineProperty = Object.defineProperty;
  const getPrototypeOf = Object.getPrototypeOf;
  const getOwnPropertyDescriptor = Object.getOwnPropertyDescriptor;
  const create = Object.create;
  const keys = Object.keys;
  const isArray = Array.isArray;
  const stringify = JSON.stringify;
  const ErrorCtor = Error;
  const slice = String.prototype.slice;
  const split = String.prototype.split;
  const indexOf = String.prototype.indexOf;
  const exec = RegExp.prototype.exec;
  const PromiseProto = Promise.prototype;
  const post = apply(Function.prototype.bind, scope.postMessage, [scope]);
  const listen = apply(Function.prototype.bind, scope.addEventListener, [scope]);
  const Event = scope.MessageEvent;
  const dataGetter =
    Event && getOwnPropertyDescriptor(Event.prototype, 'data')
      ? getOwnPropertyDescriptor(Event.prototype, 'data').get
      : null;
  const href = scope.location ? String(scope.location.href) : '';

  const refuse = (name) =>
    function refused() {
      throw new ErrorCtor(
        `${name} is not available to your code: it runs in a sealed worker, away from the page and the network.`,
      );
    };
  const seal = (target, name, value) => {
    try {
      defineProperty(target, name, { value, writable: false, configurable: false });
    } catch {
      // Already sealed, or not configurable: the page's CSP (connect-src 'self') still holds.
    }
  };
  const CLOSED = [
    'fetch',
    'XMLHttpRequest',
    'WebSocket',
    'WebTransport',
    'EventSource',
    'importScripts',
    'Worker',
    'SharedWorker',
    'BroadcastChannel',
    'indexedDB',
    'caches',
    'postMessage',
    'close',
    'requestAnimationFrame',
  ];
  // The global and every prototype up its chain (WorkerGlobalScope.prototype holds fetch and
  // importScripts, DedicatedWorkerGlobalScope.prototype postMessage and close).
  for (let target = scope; target !== null && target !== Object.prototype;) {
    for (let i = 0; i < CLOSED.length; i++) {
      if (target === scope || getOwnPropertyDescriptor(target, CLOSED[i]) !== undefined) {
        seal(target, CLOSED[i], refuse(CLOSED[i]));
      }
    }
    target = getPrototypeOf(target);
  }
  const nav = scope.navigator;
  if (nav) {
    for (const name of ['locks', 'storage', 'serviceWorker', 'sendBeacon']) {
      for (let t = nav; t !== null && t !== Object.prototype; t = getPrototypeOf(t)) {
        if (getOwnPropertyDescriptor(t, name) !== undefined) seal(t, name, undefined);
      }
    }
  }
  for (const name of ['document', 'window']) {
    try {
      defineProperty(scope, name, {
        get() {
          throw new ReferenceError(
            `${name} does not exist here: your code runs in a worker, away from the page, so it cannot change the page.`,
          );
        },
        configurable: false,
      });
    } catch {
      // a test realm may already have one
    }
  }
  seal(scope, 'Vector2', Vector2);

  /** Text for the console, never throwing (a student's object may have hostile getters). */
  const show = (value) => {
    try {
      if (typeof value === 'string') return value;
      if (typeof value === 'object' && value !== null) {
        const s = stringify(value);
        if (typeof s === 'string') return s;
      }
      return String(value);
    } catch {
      return '(a value that could not be shown)';
    }
  };
  const MAX_LINES = 200;
  let lines = 0;
  const say = (level) =>
    function log(...args) {
      if (lines > MAX_LINES) return;
      lines++;
      let text = '';
      if (lines > MAX_LINES) text = `… more than ${MAX_LINES} lines: the rest is not shown.`;
      else for (let i = 0; i < args.length; i++) text += (i > 0 ? ' ' : '') + show(args[i]);
      post({ t: 'log', level, text: apply(slice, text, [0, 500]) });
    };
  const logger = create(null);
  for (const level of ['log', 'info', 'warn', 'error', 'debug']) logger[level] = say(level);
  seal(scope, 'console', logger);

  return {
    post,
    listen,
    /** A message event's data, read with the getter captured before any student code ran. */
    dataOf: (event) => (dataGetter ? apply(dataGetter, event, []) : event.data),
    href,
    apply,
    create,
    defineProperty,
    getPrototypeOf,
    keys,
    isArray,
    slice,
    split,
    indexOf,
    exec,
    PromiseProto,
    ErrorCtor,
    show,
  };
}
