/**
 * What an expression compiles to: its JavaScript and C# type, and when it is a variable, the
 * Place that says how to assign to it. A vector component is a place of its own, so `v.x = 3`
 * (a struct field) becomes `v = V2.withX(v, 3)`, keeping C#'s value semantics.
 */
import { fail, MSG } from './diagnostics';
import type { CsNode } from './tree';
import { type Ty, castJs, convertJs, implicitCost } from './types';

export type Place =
  /** A local, a parameter or a field: `$x`, `this.$x`, `$Table2D.$count`. */
  | Readonly<{ kind: 'var'; js: string; title: string }>
  /** A component of a vector that is itself a place. */
  | Readonly<{ kind: 'component'; of: Place; vector: Ty; name: string; title: string }>
  /** A class's property that may be assigned (Transform.position). */
  | Readonly<{ kind: 'property'; js: string; title: string }>
  | Readonly<{ kind: 'element'; arr: string; index: string; title: string }>
  /** Not a variable: assigning to it is Roslyn's error `code` with `message`. */
  | Readonly<{ kind: 'none'; code: string; message: string; title: string }>;

export type Value = Readonly<{
  kind: 'value';
  js: string;
  type: Ty;
  /** A literal's own type: `0.5` assigned to a float is CS0664, not CS0266. */
  literal?: 'int' | 'float' | 'double';
  place?: Place;
}>;

/** An expression as a type name (`Vector2` in `Vector2.zero`) or a value. */
export type Operand = Value | Readonly<{ kind: 'type'; name: string; node: CsNode }>;

export const value = (js: string, type: Ty, extra: Partial<Value> = {}): Value => ({
  kind: 'value',
  js,
  type,
  ...extra,
});

/** `v` converted to `to`, or the compiler's message for why it cannot be. */
export function coerce(v: Value, to: Ty, node: CsNode): string {
  if (v.type === 'void') return fail(node, 'CS0029', MSG.convert('void', to));
  if (implicitCost(v.type, to) !== null) return convertJs(v.js, v.type, to);
  if (v.literal === 'double' && to === 'float') return fail(node, 'CS0664', MSG.doubleLiteral(to));
  if (castJs(v.js, v.type, to) !== null)
    return fail(node, 'CS0266', MSG.convertExplicit(v.type, to));
  return fail(node, 'CS0029', MSG.convert(v.type, to));
}

/** The JavaScript that reads a place. */
export function readPlace(p: Place): string {
  switch (p.kind) {
    case 'var':
    case 'property':
      return p.js;
    case 'component':
      return `${readPlace(p.of)}.${p.name}`;
    case 'element':
      return `$U.at(${p.arr}, ${p.index})`;
    case 'none':
      return 'undefined';
  }
}

/** The JavaScript that stores `js` (already of the place's type) in a place. */
export function writePlace(p: Place, js: string, node: CsNode): string {
  switch (p.kind) {
    case 'var':
    case 'property':
      return `${p.js} = ${js}`;
    case 'component': {
      const ns = p.vector === 'Vector2' ? 'V2' : 'V3';
      const w = `$U.${ns}.with${p.name.toUpperCase()}(${readPlace(p.of)}, ${js})`;
      return writePlace(p.of, w, node);
    }
    case 'element':
      return `${p.arr}[$U.ix(${p.arr}, ${p.index})] = ${js}`;
    case 'none':
      return fail(node, p.code, p.message);
  }
}
