/**
 * Assignments (`=`, `+=` and the other compound forms) and `++`/`--`, on a Place: a local, a
 * field, a vector component (rebuilt: C#'s structs are values), `transform.position`, an array
 * element. What is not a variable gets Roslyn's message: `transform.position.x = 0` is CS1612,
 * `v.magnitude = 1` is CS0200. A compound assignment converts its result back to the variable's
 * type as C# does (`i += 1` on an int stays an int).
 */
import { fail, MSG, unsupported } from './diagnostics';
import type { Ctx } from './model';
import { applyBinary } from './operators';
import { type CsNode, operatorOf } from './tree';
import { castJs, implicitCost, isNumeric } from './types';
import { type Place, type Value, coerce, readPlace, value, writePlace } from './values';

function placeOf(v: Value, node: CsNode): Place {
  if (!v.place) return fail(node, 'CS0131', MSG.badLeft());
  return v.place;
}

export function assignment(ctx: Ctx, n: CsNode): Value {
  const leftNode = n.childForFieldName('left')!;
  const rightNode = n.childForFieldName('right')!;
  const op = operatorOf(n);
  const left = ctx.ev.expr(ctx, leftNode);
  const place = placeOf(left, leftNode);
  if (place.kind === 'none') return fail(leftNode, place.code, place.message);
  const right = ctx.ev.expr(ctx, rightNode);
  let stored: string;
  if (op === '=') stored = coerce(right, left.type, rightNode);
  else {
    const bin = op.slice(0, -1);
    if (!['+', '-', '*', '/', '%'].includes(bin)) return unsupported(n, `the operator ${op}`);
    const result = applyBinary(n, bin, { ...left, js: readPlace(place) }, right);
    if (implicitCost(result.type, left.type) !== null) stored = coerce(result, left.type, n);
    else if (isNumeric(left.type) && implicitCost(right.type, left.type) !== null) {
      stored = castJs(result.js, result.type, left.type)!;
    } else
      stored = coerce(
        result.literal ? result : { ...result, literal: undefined },
        left.type,
        rightNode,
      );
  }
  return value(`(${writePlace(place, stored, n)})`, left.type);
}

export function increment(ctx: Ctx, n: CsNode, op: string, prefix: boolean): Value {
  const target = n.namedChild(0)!;
  const v = ctx.ev.expr(ctx, target);
  const place = placeOf(v, target);
  if (place.kind === 'none') return fail(target, place.code, place.message);
  if (!isNumeric(v.type)) return fail(n, 'CS0023', MSG.unary(op, v.type));
  const one = value('1', 'int', { literal: 'int' });
  const next = applyBinary(n, op[0]!, { ...v, js: readPlace(place) }, one);
  const stored = castJs(next.js, next.type, v.type)!;
  const write = writePlace(place, stored, n);
  // x++ as a value is the old value: the new one minus one is exact for the ints loops count with.
  return value(prefix ? `(${write})` : `((${write}) ${op === '++' ? '-' : '+'} 1)`, v.type);
}
