/**
 * The part of Unity's API (and of System.Math) the exercises accept, with each member's C#
 * signature and the JavaScript that calls the runtime (unity/*.js, `$U`). Overloads are
 * listed as Unity declares them (Mathf.Abs(int) and Mathf.Abs(float)); the compiler picks one as
 * C# would (expressions.ts). A Unity type that exists but is not part of these exercises gives
 * "not supported in these exercises", not "could not be found".
 */
import type { Ty } from './types';

/** Builds the call from the converted arguments, their C# types and the call's C# line. */
export type CallJs = (args: readonly string[], types: readonly Ty[], line: number) => string;
export type Overload = Readonly<{ params: readonly Ty[]; returns: Ty; js: CallJs }>;
export type Property = Readonly<{
  type: Ty;
  js: (obj: string) => string;
  /** A vector component: `v.x = 3` sets the whole variable to `V2.withX(v, 3)`. */
  component?: string;
  /** A property that may be assigned as it is (Transform.position). */
  settable?: boolean;
}>;

const call =
  (fn: string): CallJs =>
  (args) =>
    `${fn}(${args.join(', ')})`;
const o = (params: readonly Ty[], returns: Ty, fn: string): Overload => ({
  params,
  returns,
  js: call(fn),
});
const V2 = 'Vector2';
const V3 = 'Vector3';
const F = 'float';

const floatFns = (names: readonly string[], owner: string): Record<string, Overload[]> =>
  Object.fromEntries(names.map((n) => [n, [o([F], F, `${owner}.${n}`)]]));

const log =
  (kind: string): CallJs =>
  (args, types, line) =>
    `$U.Debug.${kind}(${args[0]}, ${JSON.stringify(types[0])}, ${line})`;

/** Static methods: `Vector2.Dot(a, b)`, `Mathf.Sqrt(x)`. */
export const STATIC_METHODS: Readonly<
  Record<string, Readonly<Record<string, readonly Overload[]>>>
> = {
  Vector2: {
    Dot: [o([V2, V2], F, '$U.Vector2.Dot')],
    Perpendicular: [o([V2], V2, '$U.Vector2.Perpendicular')],
    Distance: [o([V2, V2], F, '$U.Vector2.Distance')],
    Reflect: [o([V2, V2], V2, '$U.Vector2.Reflect')],
    Lerp: [o([V2, V2, F], V2, '$U.Vector2.Lerp')],
    LerpUnclamped: [o([V2, V2, F], V2, '$U.Vector2.LerpUnclamped')],
    Min: [o([V2, V2], V2, '$U.Vector2.Min')],
    Max: [o([V2, V2], V2, '$U.Vector2.Max')],
    Scale: [o([V2, V2], V2, '$U.Vector2.Scale')],
    ClampMagnitude: [o([V2, F], V2, '$U.Vector2.ClampMagnitude')],
    Angle: [o([V2, V2], F, '$U.Vector2.Angle')],
    SignedAngle: [o([V2, V2], F, '$U.Vector2.SignedAngle')],
  },
  Vector3: {
    Dot: [o([V3, V3], F, '$U.Vector3.Dot')],
    Cross: [o([V3, V3], V3, '$U.Vector3.Cross')],
    Distance: [o([V3, V3], F, '$U.Vector3.Distance')],
    Normalize: [o([V3], V3, '$U.Vector3.Normalize')],
    Project: [o([V3, V3], V3, '$U.Vector3.Project')],
    ProjectOnPlane: [o([V3, V3], V3, '$U.Vector3.ProjectOnPlane')],
    Reflect: [o([V3, V3], V3, '$U.Vector3.Reflect')],
    Lerp: [o([V3, V3, F], V3, '$U.Vector3.Lerp')],
  },
  Mathf: {
    ...floatFns(
      [
        'Sqrt',
        'Exp',
        'Log',
        'Sin',
        'Cos',
        'Tan',
        'Asin',
        'Acos',
        'Atan',
        'Round',
        'Floor',
        'Ceil',
        'Clamp01',
        'Sign',
      ],
      '$U.Mathf',
    ),
    Abs: [o(['int'], 'int', 'Math.abs'), o([F], F, '$U.Mathf.Abs')],
    Min: [o(['int', 'int'], 'int', '$U.Mathf.Min'), o([F, F], F, '$U.Mathf.Min')],
    Max: [o(['int', 'int'], 'int', '$U.Mathf.Max'), o([F, F], F, '$U.Mathf.Max')],
    Clamp: [o(['int', 'int', 'int'], 'int', '$U.Mathf.Clamp'), o([F, F, F], F, '$U.Mathf.Clamp')],
    Pow: [o([F, F], F, '$U.Mathf.Pow')],
    Atan2: [o([F, F], F, '$U.Mathf.Atan2')],
    Approximately: [o([F, F], 'bool', '$U.Mathf.Approximately')],
    Lerp: [o([F, F, F], F, '$U.Mathf.Lerp')],
    MoveTowards: [o([F, F, F], F, '$U.Mathf.MoveTowards')],
    RoundToInt: [o([F], 'int', '$U.Mathf.RoundToInt')],
    FloorToInt: [o([F], 'int', '$U.Mathf.FloorToInt')],
    CeilToInt: [o([F], 'int', '$U.Mathf.CeilToInt')],
  },
  Math: {
    Sqrt: [o(['double'], 'double', 'Math.sqrt')],
    Abs: [
      o(['int'], 'int', 'Math.abs'),
      o([F], F, 'Math.abs'),
      o(['double'], 'double', 'Math.abs'),
    ],
    Min: [
      o(['int', 'int'], 'int', 'Math.min'),
      o([F, F], F, 'Math.min'),
      o(['double', 'double'], 'double', 'Math.min'),
    ],
    Max: [
      o(['int', 'int'], 'int', 'Math.max'),
      o([F, F], F, 'Math.max'),
      o(['double', 'double'], 'double', 'Math.max'),
    ],
    Pow: [o(['double', 'double'], 'double', 'Math.pow')],
    Sin: [o(['double'], 'double', 'Math.sin')],
    Cos: [o(['double'], 'double', 'Math.cos')],
    Atan2: [o(['double', 'double'], 'double', 'Math.atan2')],
    Floor: [o(['double'], 'double', 'Math.floor')],
    Ceiling: [o(['double'], 'double', 'Math.ceil')],
  },
  Debug: {
    Log: [{ params: ['object'], returns: 'void', js: log('Log') }],
    LogWarning: [{ params: ['object'], returns: 'void', js: log('LogWarning') }],
    LogError: [{ params: ['object'], returns: 'void', js: log('LogError') }],
    DrawLine: [
      o([V3, V3], 'void', '$U.Debug.DrawLine'),
      o([V3, V3, 'Color'], 'void', '$U.Debug.DrawLine'),
    ],
    DrawRay: [
      o([V3, V3], 'void', '$U.Debug.DrawRay'),
      o([V3, V3, 'Color'], 'void', '$U.Debug.DrawRay'),
    ],
  },
};

const prop = (type: Ty, js: string): Property => ({ type, js: () => js });

/** Static properties and constants: `Vector2.zero`, `Mathf.PI`, `Time.deltaTime`. */
export const STATIC_PROPS: Readonly<Record<string, Readonly<Record<string, Property>>>> = {
  Vector2: Object.fromEntries(
    ['zero', 'one', 'up', 'down', 'left', 'right'].map((n) => [n, prop(V2, `$U.Vector2.${n}`)]),
  ),
  Vector3: Object.fromEntries(
    ['zero', 'one', 'up', 'down', 'left', 'right', 'forward', 'back'].map((n) => [
      n,
      prop(V3, `$U.Vector3.${n}`),
    ]),
  ),
  Mathf: Object.fromEntries(
    ['PI', 'Infinity', 'NegativeInfinity', 'Epsilon', 'Deg2Rad', 'Rad2Deg'].map((n) => [
      n,
      prop(F, `$U.Mathf.${n}`),
    ]),
  ),
  Time: {
    deltaTime: prop(F, '$U.Time.deltaTime'),
    fixedDeltaTime: prop(F, '$U.Time.fixedDeltaTime'),
    time: prop(F, '$U.Time.time'),
  },
  Math: { PI: prop('double', 'Math.PI'), E: prop('double', 'Math.E') },
  /** Colours only tint Debug.DrawLine in Unity's Scene view, which is not drawn here. */
  Color: Object.fromEntries(
    ['red', 'green', 'blue', 'white', 'black', 'yellow', 'cyan', 'magenta', 'gray', 'grey'].map(
      (n) => [n, prop('Color', 'null')],
    ),
  ),
};

const member =
  (name: string) =>
  (obj: string): string =>
    `${obj}.${name}`;
const component = (name: string): Property => ({ type: F, js: member(name), component: name });

/** Instance properties: `v.x`, `v.normalized`, `transform.position`. */
export const INSTANCE_PROPS: Readonly<Record<string, Readonly<Record<string, Property>>>> = {
  Vector2: {
    x: component('x'),
    y: component('y'),
    magnitude: { type: F, js: member('magnitude') },
    sqrMagnitude: { type: F, js: member('sqrMagnitude') },
    normalized: { type: V2, js: member('normalized') },
  },
  Vector3: {
    x: component('x'),
    y: component('y'),
    z: component('z'),
    magnitude: { type: F, js: member('magnitude') },
    sqrMagnitude: { type: F, js: member('sqrMagnitude') },
    normalized: { type: V3, js: member('normalized') },
  },
  Transform: {
    position: { type: V3, js: member('position'), settable: true },
    localPosition: { type: V3, js: member('localPosition'), settable: true },
  },
};

/** Instance methods: `v.ToString()`, `transform.Translate(d)`; `Normalize()` is an assignment. */
export const INSTANCE_METHODS: Readonly<
  Record<string, Readonly<Record<string, readonly Overload[]>>>
> = {
  Vector2: { ToString: [{ params: [], returns: 'string', js: () => '' }] },
  Vector3: { ToString: [{ params: [], returns: 'string', js: () => '' }] },
  Transform: { Translate: [{ params: [V3], returns: 'void', js: (a) => `.Translate(${a[0]})` }] },
};

/** Names a script may use as a type or a static class (`Vector2.zero`, `Mathf.Abs`). */
export const STATIC_TYPES = new Set([
  'Vector2',
  'Vector3',
  'Mathf',
  'Time',
  'Debug',
  'Math',
  'Color',
]);

/** Types a field may be declared with. */
export const VALUE_TYPE_NAMES = new Set([
  'float',
  'int',
  'double',
  'bool',
  'string',
  'Vector2',
  'Vector3',
  'Transform',
]);

/** Unity's own types that the exercises do not model: named as such, never "could not be found". */
export const UNITY_ONLY = new Set([
  'Rigidbody2D',
  'Rigidbody',
  'Collider2D',
  'BoxCollider2D',
  'CircleCollider2D',
  'Collision2D',
  'Collider',
  'Collision',
  'GameObject',
  'AudioSource',
  'AudioClip',
  'SpriteRenderer',
  'Camera',
  'Input',
  'KeyCode',
  'Quaternion',
  'Physics2D',
  'RaycastHit2D',
  'Text',
  'Animator',
  'LineRenderer',
  'Random',
  'Coroutine',
  'IEnumerator',
  'WaitForSeconds',
  'Vector2Int',
  'Vector4',
  'Object',
  'Component',
  'Resources',
  'SceneManager',
  'PhysicsMaterial2D',
  'ForceMode2D',
]);
