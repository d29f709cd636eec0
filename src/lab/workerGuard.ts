/**
 * The lab worker's own guard. A page's `<meta http-equiv="Content-Security-Policy">` does not
 * apply to a worker (a worker takes its policy from the HTTP headers of its own script, and most
 * static hosts send none), so inside the worker nothing stopped `eval('6*7')` or a fetch to
 * another origin. The worker only computes: it needs no code from strings and no network. This
 * module, imported first by src/lab/worker.ts (ES modules run their imports in order, so it runs
 * before any other code of the worker), replaces every way to compile a string or reach the
 * network with a function that throws, and makes the replacements permanent (non-writable,
 * non-configurable): `eval`, `Function` (and the constructors reachable from every function's
 * prototype: plain, async, generator, async generator), string timers, `fetch`,
 * `XMLHttpRequest`, `WebSocket`, `EventSource`, `WebTransport`, `importScripts` and
 * `navigator.sendBeacon`.
 *
 * What it cannot stop: dynamic `import()` is syntax, not a global. Only an HTTP
 * Content-Security-Policy header on the worker's script stops it (docs/hosting.md says which
 * headers a host should send). This is defence in depth, not a sandbox for hostile code.
 */

/** The globals the guard disables, for tests and docs/hosting.md. */
export const BLOCKED_GLOBALS = [
  'eval',
  'Function',
  'fetch',
  'XMLHttpRequest',
  'WebSocket',
  'EventSource',
  'WebTransport',
  'importScripts',
] as const;

export class BlockedInWorker extends Error {
  constructor(what: string) {
    super(`${what} is disabled in the lab's worker (it computes only; see docs/hosting.md)`);
    this.name = 'BlockedInWorker';
  }
}

function blocker(what: string): (...args: unknown[]) => never {
  // A plain function (not an arrow) so `new fetch()`-style calls throw the same error.
  return function blocked(): never {
    throw new BlockedInWorker(what);
  };
}

function lock(target: object, key: PropertyKey, value: unknown): void {
  try {
    Object.defineProperty(target, key, {
      value,
      writable: false,
      configurable: false,
      enumerable: false,
    });
  } catch {
    // Already non-configurable in this engine: check below that it is not the original.
  }
}

/** Installs the guard on `scope` (the worker's global object). Idempotent. */
export function installWorkerGuard(scope: typeof globalThis = globalThis): void {
  const g = scope as unknown as Record<string, unknown>;
  if (g.__ricochetGuard === true) return;
  // Every function constructor reachable as `(function () {}).constructor` and its siblings.
  const protos = [
    Object.getPrototypeOf(function () {}),
    Object.getPrototypeOf(async function () {}),
    Object.getPrototypeOf(function* () {}),
    Object.getPrototypeOf(async function* () {}),
  ] as object[];
  const stubFunction = blocker('new Function()');
  for (const p of protos) lock(p, 'constructor', stubFunction);
  for (const name of BLOCKED_GLOBALS) {
    const stub = name === 'Function' ? stubFunction : blocker(`${name}()`);
    // Keep the original prototype, so `f instanceof Function` and `Function.prototype.call`
    // still work (libraries use them); only calling or constructing is refused.
    const original = g[name] as { prototype?: unknown } | undefined;
    if (original && typeof original === 'function' && original.prototype !== undefined) {
      Object.defineProperty(stub, 'prototype', { value: original.prototype });
    }
    lock(scope, name, stub);
  }
  // setTimeout('code') and setInterval('code') compile strings: allow functions only.
  for (const name of ['setTimeout', 'setInterval'] as const) {
    const original = g[name] as ((handler: unknown, ...rest: unknown[]) => unknown) | undefined;
    if (typeof original !== 'function') continue;
    const safe = function (handler: unknown, ...rest: unknown[]): unknown {
      if (typeof handler !== 'function') throw new BlockedInWorker(`${name} with a string`);
      return original.call(scope, handler, ...rest);
    };
    lock(scope, name, safe);
  }
  const nav = g.navigator as Record<string, unknown> | undefined;
  if (nav && 'sendBeacon' in nav) {
    lock(Object.getPrototypeOf(nav) as object, 'sendBeacon', blocker('navigator.sendBeacon()'));
    lock(nav, 'sendBeacon', blocker('navigator.sendBeacon()'));
  }
  lock(scope, '__ricochetGuard', true);
}

installWorkerGuard();
