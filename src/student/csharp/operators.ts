/**
 * C#'s operators on the subset's types. Numbers: binary numeric promotion (int < float <
 * double), each result rounded as its type is (types.ts `arithmeticJs`). Vectors: Unity's
 * overloads (Vector2 + − * / Vector2, Vector2 * float, float * Vector2, Vector2 / float, the same
 * for Vector3 without Vector3 * Vector3, and == as Unity's approximate equality); a Vector2 with a
 * Vector3 under + or − is ambiguous (CS0034), as in Unity, because each converts to the other.
 * Strings: + joins with C#'s string conversion of the other operand.
 */
import { fail, MSG, unsupported } from './diagnostics';
import type { Ctx } from './model';
import { type CsNode, operatorOf } from './tree';
import {
  type Ty,
  arithmeticJs,
  convertJs,
  implicitCost,
  isNumeric,
  isReference,
  promote,
} from './types';
import { type Value, coerce, value } from './values';

const ARITH = new Set(['+', '-', '*', '/', '%']);
const COMPARE = new Set(['<', '>', '<=', '>=']);
const isVector = (t: Ty): boolean => t === 'Vector2' || t === 'Vector3';
const ns = (t: Ty): string => (t === 'Vector2' ? 'V2' : 'V3');

/** The string C# makes of a value in `"text" + value`. */
export const textJs = (v: Value): string =>
  v.type === 'string' ? v.js : `$U.text(${v.js}, ${JSON.stringify(v.type)})`;

function vectorArith(n: CsNode, op: string, a: Value, b: Value): Value | null {
  const va = isVector(a.type);
  const vb = isVector(b.type);
  if (va && vb) {
    if (a.type !== b.type && (op === '+' || op === '-'))
      return fail(n, 'CS0034', MSG.ambiguous(op, a.type, b.type));
    // Vector2 * Vector3 and / use Vector2's operators (Vector3 has none for two vectors).
    const t = a.type === b.type ? a.type : 'Vector2';
    const fn = { '+': 'add', '-': 'sub', '*': 'mul', '/': 'div' }[op];
    if (!fn || (t === 'Vector3' && (op === '*' || op === '/')))
      return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
    return value(
      `$U.${ns(t)}.${fn}(${convertJs(a.js, a.type, t)}, ${convertJs(b.js, b.type, t)})`,
      t,
    );
  }
  const scalar = (v: Value) => implicitCost(v.type, 'float') !== null;
  if (va && scalar(b) && (op === '*' || op === '/')) {
    return value(
      `$U.${ns(a.type)}.${op === '*' ? 'scale' : 'divide'}(${a.js}, ${convertJs(b.js, b.type, 'float')})`,
      a.type,
    );
  }
  if (vb && scalar(a) && op === '*') {
    return value(`$U.${ns(b.type)}.scale(${b.js}, ${convertJs(a.js, a.type, 'float')})`, b.type);
  }
  if (va || vb) return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
  return null;
}

function equality(n: CsNode, op: string, a: Value, b: Value): Value {
  const not = op === '!=' ? '!' : '';
  if (isVector(a.type) && isVector(b.type)) {
    if (a.type !== b.type) return fail(n, 'CS0034', MSG.ambiguous(op, a.type, b.type));
    return value(`${not}$U.${ns(a.type)}.eq(${a.js}, ${b.js})`, 'bool');
  }
  const t = promote(a.type, b.type);
  if (t)
    return value(`(${convertJs(a.js, a.type, t)} ${op}= ${convertJs(b.js, b.type, t)})`, 'bool');
  const same =
    a.type === b.type ||
    (a.type === 'null' && isReference(b.type)) ||
    (b.type === 'null' && isReference(a.type));
  if (
    same &&
    (a.type === 'bool' || a.type === 'string' || isReference(a.type) || a.type === 'null')
  ) {
    return value(`(${a.js} ${op}= ${b.js})`, 'bool');
  }
  return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
}

/** `a op b` for values already compiled (compound assignment uses it too). */
export function applyBinary(n: CsNode, op: string, a: Value, b: Value): Value {
  if (op === '+' && (a.type === 'string' || b.type === 'string')) {
    if (a.type === 'void' || b.type === 'void')
      return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
    return value(`(${textJs(a)} + ${textJs(b)})`, 'string');
  }
  if (ARITH.has(op)) {
    const v = vectorArith(n, op, a, b);
    if (v) return v;
    const t = promote(a.type, b.type);
    if (!t) return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
    const out = arithmeticJs(op, convertJs(a.js, a.type, t), convertJs(b.js, b.type, t), t);
    const literal = a.literal && b.literal ? (t as 'int' | 'float' | 'double') : undefined;
    return value(out, t, literal ? { literal } : {});
  }
  if (COMPARE.has(op)) {
    const t = promote(a.type, b.type);
    if (!t) return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
    return value(`(${a.js} ${op} ${b.js})`, 'bool');
  }
  if (op === '==' || op === '!=') return equality(n, op, a, b);
  if (op === '&&' || op === '||') {
    if (a.type !== 'bool' || b.type !== 'bool')
      return fail(n, 'CS0019', MSG.binary(op, a.type, b.type));
    return value(`(${a.js} ${op} ${b.js})`, 'bool');
  }
  if (op === '&' || op === '|' || op === '^') {
    if (a.type === 'bool' && b.type === 'bool')
      return value(`((${a.js} ${op} ${b.js}) !== 0)`, 'bool');
    return unsupported(n, `the bitwise operator ${op}`);
  }
  if (op === '??') return unsupported(n, 'the ?? operator');
  return unsupported(n, `the operator ${op}`);
}

export function binary(ctx: Ctx, n: CsNode): Value {
  const op = operatorOf(n);
  const a = ctx.ev.expr(ctx, n.childForFieldName('left')!);
  const b = ctx.ev.expr(ctx, n.childForFieldName('right')!);
  return applyBinary(n, op, a, b);
}

export function unary(ctx: Ctx, n: CsNode, op: string): Value {
  const inner = n.namedChild(0)!;
  const v = ctx.ev.expr(ctx, inner);
  if (op === '!') return value(`!${coerce(v, 'bool', inner)}`, 'bool');
  if (op === '-' || op === '+') {
    if (isVector(v.type)) return op === '-' ? value(`$U.${ns(v.type)}.neg(${v.js})`, v.type) : v;
    if (!isNumeric(v.type)) return fail(n, 'CS0023', MSG.unary(op, v.type));
    const lit = v.literal ? { literal: v.literal } : {};
    if (op === '+') return value(v.js, v.type, lit);
    return value(v.type === 'int' ? `((-(${v.js})) | 0)` : `(-(${v.js}))`, v.type, lit);
  }
  return unsupported(n, `the operator ${op}`);
}
