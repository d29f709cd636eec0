/* eslint-disable @typescript-eslint/no-unused-vars -- the file is one function, embedded as text (realm/script.ts) */
/**
 * The sandbox's harness: the only code of ours in the worker that checks a student's function
 * (after seal.js). It loads each exercise's function from its factory, then answers the page:
 *
 *   { t: 'call', id, exercise, args }   → calls the function once on `args` (a fresh structured
 *                                        clone each message) and posts what it returned
 *   { t: 'lab', id, exercise: 'lab', ball, walls, dt, steps, runs, record }
 *                                      → steps a lab scene the worksheet's way (move, then for
 *                                        each wall isCollidingWith → collisionResponse) and posts
 *                                        the trajectory
 *
 * Replies (src/app/student/realm/messages.ts reads them on the page and refuses anything else):
 * 'loading', 'ready', 'returned' (a plain copy of the value: numbers, booleans, short strings and
 * objects reduced to the fields a check reads), 'threw', 'promise', 'unreadable' (reading the value
 * threw), 'lab', 'log'. There are no reference answers, hints or verdicts here: the page compares.
 * A student who breaks this harness (by replacing what it has not captured) only makes their own
 * answers unreadable, which fails; they cannot make an answer right.
 */
function sandboxHarness(realm, factories, setup) {
  'use strict';
  const { post, listen, dataOf, href, apply, create, keys, isArray } = realm;
  const { slice, split, indexOf, exec, defineProperty, getPrototypeOf, PromiseProto } = realm;
  const FIELDS = ['x', 'y', 'position', 'velocity'];
  const AT = /:(\d+):(\d+)\)?\s*$/;
  const finite = Number.isFinite;
  const abs = Math.abs;
  const F64 = Float64Array;

  /** Appends without Array.prototype (a student may have replaced push or set an index setter). */
  const append = (list, value) =>
    defineProperty(list, list.length, {
      value,
      writable: true,
      enumerable: true,
      configurable: true,
    });
  const text = (v, n) => (typeof v === 'string' ? apply(slice, v, [0, n]) : '');

  /** The exercise and line of the first stack frame in student code (line 1: their first line). */
  function locate(stack) {
    if (typeof stack !== 'string' || href === '') return null;
    const frames = apply(split, stack, ['\n']);
    for (let i = 0; i < frames.length; i++) {
      const at = apply(indexOf, frames[i], [href]);
      if (at < 0) continue;
      const m = apply(exec, AT, [apply(slice, frames[i], [at + href.length])]);
      if (m === null) continue;
      const line = +m[1];
      for (let r = 0; r < setup.ranges.length; r++) {
        const range = setup.ranges[r];
        if (line >= range.start && line < range.start + range.lines) {
          return { exercise: range.exercise, line: line - range.start + 1, column: +m[2] };
        }
      }
    }
    return null;
  }

  /** What was thrown, read defensively: a thrown object's getters are the student's. */
  function describeThrown(e) {
    try {
      if (e !== null && (typeof e === 'object' || typeof e === 'function')) {
        return {
          name: text(e.name, 80),
          message: text(e.message, 400),
          value: null,
          at: locate(e.stack),
        };
      }
      return { name: '', message: '', value: text(realm.show(e), 400), at: null };
    } catch {
      return { name: '', message: '', value: '(a value that could not be read)', at: null };
    }
  }

  /** A plain copy of a returned value: what the page's checks read, and a description. */
  function copy(v, depth) {
    const type = typeof v;
    if (v === null || type === 'undefined' || type === 'boolean' || type === 'number') return v;
    if (type === 'string') return v.length > 60 ? `${apply(slice, v, [0, 60])}…` : v;
    if (type !== 'object') return { $type: type };
    if (isArray(v)) return { $type: 'array', length: v.length };
    if (getPrototypeOf(v) === PromiseProto) return { $type: 'promise' };
    if (depth > 2) return { $type: 'object', keys: [], fields: null };
    const names = keys(v);
    const shown = [];
    for (let i = 0; i < names.length && i < 8; i++) append(shown, text(names[i], 40));
    const fields = create(null);
    for (let i = 0; i < FIELDS.length; i++) fields[FIELDS[i]] = copy(v[FIELDS[i]], depth + 1);
    return { $type: 'object', keys: shown, fields };
  }

  const isThenable = (v) =>
    v !== null &&
    (typeof v === 'object' || typeof v === 'function') &&
    (getPrototypeOf(v) === PromiseProto || typeof v.then === 'function');

  // The worksheet's FixedUpdate is given moveBall and handleBoundaryCollision (Part 2, Q3c).
  // These are the worksheet's: move by v·dt; the axis-aligned walls at bounds.min.y and max.y
  // (as src/student/reference.ts, which the page's checks compare with). Each call is recorded.
  let calls = null;
  const record = (entry) => {
    if (calls !== null && calls.length < 20) append(calls, entry);
  };
  const helpers = {
    moveBall(ball, dt) {
      record({ fn: 'moveBall', dt: typeof dt === 'number' ? dt : null });
      const p = ball.position;
      const v = ball.velocity;
      return {
        position: { x: p.x + v.x * dt, y: p.y + v.y * dt },
        velocity: { x: v.x, y: v.y },
        radius: ball.radius,
      };
    },
    handleBoundaryCollision(ball, bounds) {
      record({ fn: 'handleBoundaryCollision', dt: null });
      const r = ball.radius;
      let y = ball.position.y;
      let vy = ball.velocity.y;
      if (y + r >= bounds.max.y) {
        y = bounds.max.y - r;
        vy = -abs(vy);
      } else if (y - r <= bounds.min.y) {
        y = bounds.min.y + r;
        vy = abs(vy);
      }
      return {
        position: { x: ball.position.x, y },
        velocity: { x: ball.velocity.x, y: vy },
        radius: r,
      };
    },
  };
  const moveBall = helpers.moveBall;
  const handleBoundaryCollision = helpers.handleBoundaryCollision;

  // Listening first: a student's own message listener, added by their top-level code, comes
  // after ours (it cannot stop ours; it only ever sees the arguments it is about to be given).
  listen('message', (event) => {
    const msg = dataOf(event);
    if (msg === null || typeof msg !== 'object') return;
    if (msg.t === 'call') callOnce(msg);
    else if (msg.t === 'lab') lab(msg);
  });

  // Load: each factory runs the student's top-level code and returns their function (or not).
  const fns = create(null);
  const loaded = create(null);
  for (let i = 0; i < setup.exercises.length; i++) {
    const id = setup.exercises[i];
    post({ t: 'loading', exercise: id });
    try {
      const args = id === 'updateOrder' ? [moveBall, handleBoundaryCollision] : [];
      const fn = apply(factories[id], undefined, args);
      fns[id] = typeof fn === 'function' ? fn : null;
      loaded[id] = { ok: true, defined: typeof fn === 'function' };
    } catch (e) {
      fns[id] = null;
      loaded[id] = { ok: false, error: describeThrown(e) };
    }
  }
  post({ t: 'ready', loaded });

  function callOnce(msg) {
    const fn = fns[msg.exercise];
    if (typeof fn !== 'function') {
      post({ t: 'unreadable', id: msg.id, message: 'no function to call' });
      return;
    }
    calls = msg.exercise === 'updateOrder' ? [] : null;
    let raw;
    try {
      raw = apply(fn, undefined, msg.args);
    } catch (e) {
      calls = null;
      post({ t: 'threw', id: msg.id, error: describeThrown(e) });
      return;
    }
    const made = calls;
    calls = null;
    let value;
    try {
      if (isThenable(raw)) {
        post({ t: 'promise', id: msg.id });
        return;
      }
      value = copy(raw, 0);
    } catch (e) {
      const why = describeThrown(e);
      post({ t: 'unreadable', id: msg.id, message: why.message || why.value || why.name });
      return;
    }
    post({ t: 'returned', id: msg.id, value, calls: made });
  }

  /** One answer of the student's, checked as the lab's step needs it; a string says what is wrong. */
  function answer(exercise, args) {
    let raw;
    try {
      raw = apply(fns[exercise], undefined, args);
    } catch (e) {
      return { fault: 'threw', error: describeThrown(e) };
    }
    if (isThenable(raw)) return { fault: 'promise' };
    return { value: raw };
  }

  function lab(msg) {
    const hit = fns.isColliding;
    const respond = fns.response;
    const walls = msg.walls;
    const n = msg.steps;
    const trajectory = msg.record ? new F64(4 * (n + 1)) : null;
    const finals = new F64(4 * msg.runs);
    let contacts = 0;
    const fail = (step, exercise, kind, detail) =>
      post({
        t: 'lab',
        id: msg.id,
        trajectory,
        finals,
        contacts,
        fault: { step, exercise, kind, ...detail },
      });
    if (typeof hit !== 'function' || typeof respond !== 'function') {
      fail(0, typeof hit !== 'function' ? 'isColliding' : 'response', 'missing', {});
      return;
    }
    for (let run = 0; run < msg.runs; run++) {
      let px = msg.ball.position.x;
      let py = msg.ball.position.y;
      let vx = msg.ball.velocity.x;
      let vy = msg.ball.velocity.y;
      const r = msg.ball.radius;
      const keep = (k) => {
        if (trajectory === null || run > 0) return;
        trajectory[4 * k] = px;
        trajectory[4 * k + 1] = py;
        trajectory[4 * k + 2] = vx;
        trajectory[4 * k + 3] = vy;
      };
      keep(0);
      for (let k = 1; k <= n; k++) {
        px += vx * msg.dt;
        py += vy * msg.dt;
        for (let w = 0; w < walls.length; w++) {
          const wall = walls[w];
          const mkWall = () => ({
            a: { x: wall.a.x, y: wall.a.y },
            b: { x: wall.b.x, y: wall.b.y },
          });
          const ball = { position: { x: px, y: py }, velocity: { x: vx, y: vy }, radius: r };
          const c = answer('isColliding', [ball, mkWall()]);
          if (c.fault) return fail(k, 'isColliding', c.fault, { error: c.error ?? null });
          if (typeof c.value !== 'boolean') {
            return fail(k, 'isColliding', 'value', { value: copy(c.value, 0) });
          }
          if (!c.value) continue;
          const f = answer('response', [{ x: vx, y: vy }, mkWall()]);
          if (f.fault) return fail(k, 'response', f.fault, { error: f.error ?? null });
          const out = f.value;
          const x = out !== null && typeof out === 'object' ? out.x : undefined;
          const y = out !== null && typeof out === 'object' ? out.y : undefined;
          if (typeof x !== 'number' || typeof y !== 'number' || !finite(x) || !finite(y)) {
            return fail(k, 'response', 'value', { value: copy(out, 0) });
          }
          vx = x;
          vy = y;
          contacts++;
        }
        keep(k);
      }
      finals[4 * run] = px;
      finals[4 * run + 1] = py;
      finals[4 * run + 2] = vx;
      finals[4 * run + 3] = vy;
    }
    post({ t: 'lab', id: msg.id, trajectory, finals, contacts, fault: null });
  }
}
