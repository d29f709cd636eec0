/**
 * The types of the exercises' C# subset, as their C# names ('float', 'Vector2', 'Wall2D',
 * 'Wall2D[]'), and C#'s implicit conversions between them, each with the JavaScript that performs
 * it: int → float rounds to single precision (Math.fround), Vector3 ↔ Vector2 drop or add z
 * (Unity's implicit operators). '?' is the type of an expression that already had an error, so
 * one mistake gives one message.
 */
export type Ty = string;

export const ERROR_TY: Ty = '?';
export const NUMERIC: readonly Ty[] = ['int', 'float', 'double'];
/** Types a `null` may be given to. */
const VALUE_TYPES = new Set(['int', 'float', 'double', 'bool', 'Vector2', 'Vector3']);

export const isNumeric = (t: Ty): boolean => NUMERIC.includes(t);
export const isArray = (t: Ty): boolean => t.endsWith('[]');
export const elementOf = (t: Ty): Ty => t.slice(0, -2);
export const isReference = (t: Ty): boolean => !VALUE_TYPES.has(t) && t !== 'void' && t !== '?';

/** The default value of a field or array element of type `t`, in JavaScript. */
export function defaultJs(t: Ty): string {
  if (isNumeric(t)) return '0';
  if (t === 'bool') return 'false';
  if (t === 'Vector2') return '$U.Vector2.zero';
  if (t === 'Vector3') return '$U.Vector3.zero';
  return 'null';
}

/** The cost of an implicit conversion (0: the same type), or null when there is none. */
export function implicitCost(from: Ty, to: Ty): number | null {
  if (from === to || from === ERROR_TY || to === ERROR_TY) return 0;
  if (to === 'object') return from === 'void' ? null : 1;
  if (from === 'int' && to === 'float') return 1;
  if (from === 'int' && to === 'double') return 2;
  if (from === 'float' && to === 'double') return 1;
  if ((from === 'Vector3' && to === 'Vector2') || (from === 'Vector2' && to === 'Vector3'))
    return 1;
  if (from === 'null' && isReference(to)) return 1;
  return null;
}

/** `js` (of type `from`) converted to `to`; the caller has checked the conversion exists. */
export function convertJs(js: string, from: Ty, to: Ty): string {
  if (from === to || from === ERROR_TY || to === ERROR_TY) return js;
  if (from === 'int' && to === 'float') return `$U.f(${js})`;
  if (from === 'Vector3' && to === 'Vector2') return `$U.V2.fromV3(${js})`;
  if (from === 'Vector2' && to === 'Vector3') return `$U.V3.fromV2(${js})`;
  return js;
}

/** An explicit cast `(to)js`, or null when C# has none. */
export function castJs(js: string, from: Ty, to: Ty): string | null {
  if (from === to || from === ERROR_TY || to === ERROR_TY) return js;
  if (isNumeric(from) && isNumeric(to)) {
    if (to === 'int') return from === 'int' ? js : `$U.toInt(${js})`;
    if (to === 'float') return `$U.f(${js})`;
    return js;
  }
  if (implicitCost(from, to) !== null) return convertJs(js, from, to);
  return null;
}

/** The type both operands of a numeric operator are brought to (C#'s binary numeric promotion). */
export function promote(a: Ty, b: Ty): Ty | null {
  if (!isNumeric(a) || !isNumeric(b)) return null;
  if (a === 'double' || b === 'double') return 'double';
  if (a === 'float' || b === 'float') return 'float';
  return 'int';
}

/** `a op b` on numbers of type `t` in JavaScript, rounded as C# rounds that type. */
export function arithmeticJs(op: string, a: string, b: string, t: Ty): string {
  if (t === 'int') {
    if (op === '*') return `Math.imul(${a}, ${b})`;
    if (op === '/') return `$U.idiv(${a}, ${b})`;
    if (op === '%') return `$U.imod(${a}, ${b})`;
    return `((${a} ${op} ${b}) | 0)`;
  }
  if (t === 'float') return `$U.f(${a} ${op} ${b})`;
  return `(${a} ${op} ${b})`;
}
