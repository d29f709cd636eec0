/*
 * The rest of the part of Unity's API the worksheet's scripts use (Mathf, Debug.Log, Time,
 * Transform, MonoBehaviour) and the checks C# makes at run time (a null reference, an index out
 * of range, an integer divided by zero), in plain JavaScript. It follows vectors.js; compile.ts
 * joins the two inside one function, which returns UNITY as `$U`. Nothing here is ours to
 * protect: it is the student's UnityEngine, in their own realm, and if their code breaks it, it
 * breaks only their own answers. Mathf follows Unity's Mathf.cs (Sign(0) is 1; Approximately is
 * relative; Round takes halves to even, as .NET's Math.Round).
 */
/* global f, floatText, FLOAT_EPSILON, Vector2, Vector3, V2, V3 */
/* exported UNITY */
'use strict';
class NullReferenceException extends Error {
  constructor() {
    super('Object reference not set to an instance of an object');
    this.name = 'NullReferenceException';
  }
}
class IndexOutOfRangeException extends Error {
  constructor() {
    super('Index was outside the bounds of the array.');
    this.name = 'IndexOutOfRangeException';
  }
}
class DivideByZeroException extends Error {
  constructor() {
    super('Attempted to divide by zero.');
    this.name = 'DivideByZeroException';
  }
}

/** .NET's Math.Round: halves go to the even neighbour. */
function roundEven(x) {
  const r = Math.round(x);
  return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

const Mathf = {
  PI: f(Math.PI),
  Infinity: Infinity,
  NegativeInfinity: -Infinity,
  Epsilon: FLOAT_EPSILON,
  Deg2Rad: f(Math.PI / 180),
  Rad2Deg: f(180 / Math.PI),
  Abs: (x) => Math.abs(x),
  Sqrt: (x) => f(Math.sqrt(x)),
  Pow: (x, p) => f(Math.pow(x, p)),
  Exp: (x) => f(Math.exp(x)),
  Log: (x) => f(Math.log(x)),
  Sin: (x) => f(Math.sin(x)),
  Cos: (x) => f(Math.cos(x)),
  Tan: (x) => f(Math.tan(x)),
  Asin: (x) => f(Math.asin(x)),
  Acos: (x) => f(Math.acos(x)),
  Atan: (x) => f(Math.atan(x)),
  Atan2: (y, x) => f(Math.atan2(y, x)),
  Min: (a, b) => (a < b ? a : b),
  Max: (a, b) => (a > b ? a : b),
  /** Unity's Clamp: below min gives min, above max gives max (min is tested first). */
  Clamp: (x, lo, hi) => (x < lo ? lo : x > hi ? hi : x),
  Clamp01: (x) => (x < 0 ? 0 : x > 1 ? 1 : x),
  /** Unity's Sign: 1 for zero and above, −1 below (never 0). */
  Sign: (x) => (x >= 0 ? 1 : -1),
  /** |b − a| < max(1e-6 · max(|a|, |b|), Epsilon · 8). */
  Approximately: (a, b) =>
    Math.abs(f(b - a)) <
    Math.max(f(f(0.000001) * Math.max(Math.abs(a), Math.abs(b))), f(FLOAT_EPSILON * 8)),
  Round: (x) => f(roundEven(x)),
  Floor: (x) => f(Math.floor(x)),
  Ceil: (x) => f(Math.ceil(x)),
  RoundToInt: (x) => toInt(roundEven(x)),
  FloorToInt: (x) => toInt(Math.floor(x)),
  CeilToInt: (x) => toInt(Math.ceil(x)),
  Lerp: (a, b, t) => f(a + f(f(b - a) * Mathf.Clamp01(t))),
  MoveTowards: (cur, target, maxDelta) =>
    Math.abs(f(target - cur)) <= maxDelta
      ? target
      : f(cur + f(Mathf.Sign(f(target - cur)) * maxDelta)),
};

/** An unchecked (int) cast: toward zero; NaN and out-of-range values give int.MinValue (x86). */
function toInt(x) {
  if (!(x > -2147483649 && x < 2147483648)) return -2147483648;
  return Math.trunc(x) | 0;
}

/** What Debug.Log printed, kept for the console under the results (at most LOG_LIMIT lines). */
const LOG_LIMIT = 200;
const TEXT_LIMIT = 500;
let logs = [];
let dropped = 0;

/** C#'s string conversion of a value, as string concatenation and Debug.Log use it. */
function text(v, type) {
  if (v === null || v === undefined) return type === 'log' ? 'Null' : '';
  if (typeof v === 'boolean') return v ? 'True' : 'False';
  if (typeof v === 'number') return type === 'double' || type === 'int' ? String(v) : floatText(v);
  return String(v);
}
function log(kind, v, type, line) {
  if (logs.length >= LOG_LIMIT) {
    dropped++;
    return;
  }
  const s = text(v, type === undefined ? 'log' : type);
  logs.push({ kind, text: s.length > TEXT_LIMIT ? `${s.slice(0, TEXT_LIMIT)}…` : s, line });
}
const Debug = {
  Log: (v, type, line) => log('log', v, type, line),
  LogWarning: (v, type, line) => log('warning', v, type, line),
  LogError: (v, type, line) => log('error', v, type, line),
  /** Lines drawn in Unity's Scene view: nothing to draw here. */
  DrawLine: () => {},
  DrawRay: () => {},
};
/** The lines logged since the last call (and how many were dropped past the limit). */
function drainLogs() {
  const out = { lines: logs, dropped };
  logs = [];
  dropped = 0;
  return out;
}

const Time = { deltaTime: f(1 / 60), fixedDeltaTime: f(0.02), time: 0 };

class Transform {
  constructor(position) {
    this.position = position || new Vector3(0, 0, 0);
  }
  get localPosition() {
    return this.position;
  }
  set localPosition(p) {
    this.position = p;
  }
  Translate(d) {
    this.position = V3.add(this.position, d);
  }
}

class MonoBehaviour {
  constructor() {
    this.transform = new Transform();
  }
}

/** A null check on a member access (C#'s NullReferenceException, not a JavaScript TypeError). */
function nn(x) {
  if (x === null || x === undefined) throw new NullReferenceException();
  return x;
}
function at(a, i) {
  if (!(i >= 0 && i < nn(a).length)) throw new IndexOutOfRangeException();
  return a[i];
}
/** The index of an element assignment, checked like a read. */
function ix(a, i) {
  if (!(i >= 0 && i < nn(a).length)) throw new IndexOutOfRangeException();
  return i;
}
function idiv(a, b) {
  if (b === 0) throw new DivideByZeroException();
  return (a / b) | 0;
}
function imod(a, b) {
  if (b === 0) throw new DivideByZeroException();
  return (a % b) | 0;
}

const UNITY = {
  Vector2,
  Vector3,
  V2,
  V3,
  Mathf,
  Debug,
  Time,
  Transform,
  MonoBehaviour,
  f,
  toInt,
  text,
  nn,
  at,
  ix,
  idiv,
  imod,
  drainLogs,
  NullReferenceException,
};
