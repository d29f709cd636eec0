/**
 * C# expressions of the subset, checked and turned into JavaScript in one pass: each node gives
 * its JavaScript and its C# type, and a variable also says how to assign to it (a Place). Names
 * resolve as C# resolves them (locals, then the class's members, then MonoBehaviour's
 * `transform`, then types); numbers are promoted and rounded as C# does (types.ts); operators on
 * vectors are Unity's overloads (operators.ts). Anything outside the subset stops with
 * "not supported in these exercises: …".
 */
import { assignment, increment } from './assign';
import { invocation } from './calls';
import { fail, MSG, unsupported } from './diagnostics';
import { memberAccess } from './members';
import { type Ctx, js, lookupLocal } from './model';
import { binary, unary } from './operators';
import { resolveType } from './resolveType';
import { type CsNode, children, named } from './tree';
import { type Ty, castJs, convertJs, implicitCost } from './types';
import { STATIC_TYPES } from './unityApi';
import { type Operand, type Value, coerce, value } from './values';

const UNSUPPORTED: Readonly<Record<string, string>> = {
  lambda_expression: 'lambdas (=>)',
  anonymous_method_expression: 'anonymous methods',
  query_expression: 'LINQ query expressions',
  typeof_expression: 'reflection (typeof)',
  await_expression: 'async/await',
  is_expression: 'is type tests',
  is_pattern_expression: 'is patterns',
  as_expression: 'as casts',
  switch_expression: 'switch expressions',
  conditional_access_expression: 'the ?. operator',
  tuple_expression: 'tuples',
  default_expression: 'default values (default)',
  throw_expression: 'throw',
  array_creation_expression: 'creating arrays (the checks set array fields for you)',
  implicit_array_creation_expression: 'creating arrays',
  stackalloc_expression: 'stackalloc',
  checked_expression: 'checked/unchecked',
  sizeof_expression: 'sizeof',
  range_expression: 'ranges',
  with_expression: 'with expressions',
  anonymous_object_creation_expression: 'anonymous types',
  implicit_object_creation_expression: 'target-typed new()',
  collection_expression: 'collection expressions',
  ref_expression: 'ref',
  character_literal: "characters ('a')",
  generic_name: 'generics',
};

/** The expression as a value (a type name where a value is needed is CS0119). */
export function expr(ctx: Ctx, n: CsNode): Value {
  const o = operand(ctx, n);
  if (o.kind === 'type') return fail(n, 'CS0119', MSG.typeAsValue(o.name));
  return o;
}

/** A condition: an expression of type bool. */
export function condition(ctx: Ctx, n: CsNode): string {
  return coerce(expr(ctx, n), 'bool', n);
}

function literal(n: CsNode): Value {
  const t = n.text;
  switch (n.type) {
    case 'integer_literal': {
      if (/[uUlL]$/.test(t)) return unsupported(n, `the literal ${t} (use int or float)`);
      const x = Number(t.replace(/_/g, ''));
      if (!Number.isSafeInteger(x) || x > 2147483647) {
        return fail(n, 'CS0266', MSG.convertExplicit('long', 'int'));
      }
      return value(String(x), 'int', { literal: 'int' });
    }
    case 'real_literal': {
      const suffix = t.slice(-1).toLowerCase();
      const digits = t.replace(/[fFdDmM]$/, '').replace(/_/g, '');
      if (suffix === 'm') return unsupported(n, 'decimal numbers (m)');
      if (suffix === 'f')
        return value(String(Math.fround(Number(digits))), 'float', { literal: 'float' });
      return value(String(Number(digits)), 'double', { literal: 'double' });
    }
    case 'boolean_literal':
      return value(t === 'true' ? 'true' : 'false', 'bool');
    case 'null_literal':
      return value('null', 'null');
    default:
      return unsupported(n, n.type);
  }
}

const ESCAPES: Readonly<Record<string, string>> = {
  n: '\n',
  t: '\t',
  r: '\r',
  '0': '\0',
  '\\': '\\',
  '"': '"',
  "'": "'",
};

function stringLiteral(n: CsNode): Value {
  let s = '';
  for (const c of named(n)) {
    if (c.type === 'string_literal_content') s += c.text;
    else if (c.type === 'escape_sequence') s += ESCAPES[c.text.slice(1)] ?? c.text.slice(1);
  }
  if (n.type === 'verbatim_string_literal') s = n.text.slice(2, -1).replace(/""/g, '"');
  return value(JSON.stringify(s), 'string');
}

/** `$"x = {x}"`: the parts joined with C#'s string conversion. */
function interpolated(ctx: Ctx, n: CsNode): Value {
  const parts: string[] = [];
  for (const c of named(n)) {
    if (c.type === 'string_content') parts.push(JSON.stringify(c.text));
    else if (c.type === 'escape_sequence')
      parts.push(JSON.stringify(ESCAPES[c.text.slice(1)] ?? c.text.slice(1)));
    else if (c.type === 'interpolation') {
      const inner = named(c).filter((x) => x.type !== 'interpolation_brace');
      if (inner.length !== 1)
        return unsupported(c, 'format clauses in interpolated strings ({x:F2})');
      const v = expr(ctx, inner[0]!);
      parts.push(`$U.text(${v.js}, ${JSON.stringify(v.type)})`);
    }
  }
  return value(parts.length === 0 ? '""' : `(${['""', ...parts].join(' + ')})`, 'string');
}

/** A bare name: a local, a member of this class, `transform`, or a type. */
function identifier(ctx: Ctx, n: CsNode): Operand {
  const name = n.text;
  const local = lookupLocal(ctx, name);
  if (local?.fixed) {
    const message = `Cannot assign to '${name}' because it is a 'foreach iteration variable'`;
    return value(local.js, local.type, {
      place: { kind: 'none', code: 'CS1656', message, title: name },
    });
  }
  if (local)
    return value(local.js, local.type, { place: { kind: 'var', js: local.js, title: name } });
  const field = ctx.cls.fields.get(name);
  if (field) {
    if (field.isStatic) {
      const p = `${js(ctx.cls.name)}.${js(name)}`;
      return value(p, field.type, { place: { kind: 'var', js: p, title: name } });
    }
    if (ctx.isStatic) return fail(n, 'CS0120', MSG.needsInstance(`${ctx.cls.name}.${name}`));
    const p = `this.${js(name)}`;
    return value(p, field.type, { place: { kind: 'var', js: p, title: name } });
  }
  if (ctx.cls.methods.has(name)) {
    return fail(n, 'CS0428', MSG.methodGroup(name, 'object'));
  }
  const refused = ctx.cls.refused.get(name);
  if (refused) return fail(n, null, refused.message);
  if (name === 'transform' && ctx.cls.behaviour) {
    if (ctx.isStatic) return fail(n, 'CS0120', MSG.needsInstance('Component.transform'));
    return value('this.transform', 'Transform');
  }
  if (name === 'gameObject' || name === 'rigidbody2D' || name === 'name') {
    return unsupported(n, `${name} (the checks give your script its values directly)`);
  }
  if (ctx.classes.has(name) || STATIC_TYPES.has(name)) return { kind: 'type', name, node: n };
  if (name === 'UnityEngine' || name === 'System') return { kind: 'type', name, node: n };
  return fail(n, 'CS0103', MSG.noName(name));
}

function cast(ctx: Ctx, n: CsNode): Value {
  const to = resolveType(n.childForFieldName('type')!, ctx.classes);
  const v = expr(ctx, n.childForFieldName('value')!);
  const out = castJs(v.js, v.type, to);
  if (out === null) return fail(n, 'CS0030', MSG.cast(v.type, to));
  return value(out, to, v.literal && to === 'float' ? { literal: 'float' } : {});
}

function conditional(ctx: Ctx, n: CsNode): Value {
  const c = condition(ctx, n.childForFieldName('condition')!);
  const a = expr(ctx, n.childForFieldName('consequence')!);
  const b = expr(ctx, n.childForFieldName('alternative')!);
  let t: Ty;
  if (a.type === b.type) t = a.type;
  else if (implicitCost(b.type, a.type) !== null && implicitCost(a.type, b.type) === null)
    t = a.type;
  else if (implicitCost(a.type, b.type) !== null && implicitCost(b.type, a.type) === null)
    t = b.type;
  else {
    return fail(
      n,
      'CS0173',
      `Type of conditional expression cannot be determined because there is no implicit conversion between '${a.type}' and '${b.type}'`,
    );
  }
  return value(`(${c} ? ${convertJs(a.js, a.type, t)} : ${convertJs(b.js, b.type, t)})`, t);
}

function objectCreation(ctx: Ctx, n: CsNode): Value {
  const typeNode = n.childForFieldName('type')!;
  if (n.childForFieldName('initializer')) return unsupported(n, 'object initializers ({ … })');
  const t = resolveType(typeNode, ctx.classes);
  const args = named(n.childForFieldName('arguments') ?? n).filter((c) => c.type === 'argument');
  if (t === 'Vector2' || t === 'Vector3') {
    const dims = t === 'Vector2' ? 2 : 3;
    if (args.length === 0) return value(`$U.${t}.zero`, t);
    if (args.length < 2 || args.length > dims) {
      return fail(
        n,
        'CS1729',
        `'${t}' does not contain a constructor that takes ${args.length} arguments`,
      );
    }
    const parts = args.map((a, i) => {
      const v = expr(ctx, a.namedChild(0)!);
      if (implicitCost(v.type, 'float') === null) {
        return fail(a, 'CS1503', MSG.argType(i + 1, v.type, 'float'));
      }
      return convertJs(v.js, v.type, 'float');
    });
    return value(`new $U.${t}(${parts.join(', ')})`, t);
  }
  const cls = ctx.classes.get(t);
  if (cls && !cls.behaviour) {
    if (args.length > 0) return unsupported(n, 'constructors with arguments');
    return value(`new ${js(t)}()`, t);
  }
  if (cls)
    return unsupported(
      n,
      `new ${t}() — Unity creates MonoBehaviours (the checks set ${t} fields for you)`,
    );
  return unsupported(n, `new ${t}(…)`);
}

function elementAccess(ctx: Ctx, n: CsNode): Value {
  const arr = expr(ctx, n.childForFieldName('expression')!);
  const args = named(n.childForFieldName('subscript')!);
  if (!arr.type.endsWith('[]')) {
    return fail(
      n,
      'CS0021',
      `Cannot apply indexing with [] to an expression of type '${arr.type}'`,
    );
  }
  if (args.length !== 1) return fail(n, 'CS0022', `Wrong number of indices inside []; expected 1`);
  const i = coerce(expr(ctx, args[0]!.namedChild(0)!), 'int', args[0]!);
  const t = arr.type.slice(0, -2);
  return value(`$U.at(${arr.js}, ${i})`, t, {
    place: { kind: 'element', arr: arr.js, index: i, title: 'element' },
  });
}

export function operand(ctx: Ctx, n: CsNode): Operand {
  switch (n.type) {
    case 'integer_literal':
    case 'real_literal':
    case 'boolean_literal':
    case 'null_literal':
      return literal(n);
    case 'string_literal':
    case 'verbatim_string_literal':
      return stringLiteral(n);
    case 'interpolated_string_expression':
      return interpolated(ctx, n);
    case 'identifier':
      return identifier(ctx, n);
    case 'this_expression':
    case 'this':
      if (ctx.isStatic)
        return fail(
          n,
          'CS0026',
          "Keyword 'this' is not valid in a static property, static method, or static field initializer",
        );
      return value('this', ctx.cls.name);
    case 'base_expression':
      return unsupported(n, 'base');
    case 'parenthesized_expression': {
      const inner = expr(ctx, named(n)[0]!);
      return value(`(${inner.js})`, inner.type, inner.literal ? { literal: inner.literal } : {});
    }
    case 'member_access_expression':
      return memberAccess(ctx, n, operand(ctx, n.childForFieldName('expression')!));
    case 'invocation_expression':
      return invocation(ctx, n);
    case 'object_creation_expression':
      return objectCreation(ctx, n);
    case 'binary_expression':
      return binary(ctx, n);
    case 'prefix_unary_expression':
    case 'postfix_unary_expression': {
      const op = children(n).find((c) => !c.isNamed)?.type ?? '';
      if (op === '++' || op === '--')
        return increment(ctx, n, op, n.type === 'prefix_unary_expression');
      return unary(ctx, n, op);
    }
    case 'assignment_expression':
      return assignment(ctx, n);
    case 'cast_expression':
      return cast(ctx, n);
    case 'conditional_expression':
      return conditional(ctx, n);
    case 'element_access_expression':
      return elementAccess(ctx, n);
    case 'predefined_type':
      return unsupported(n, `${n.text} as a value`);
    case 'qualified_name':
      return memberAccess(ctx, n, operand(ctx, n.namedChild(0)!));
    default:
      if (UNSUPPORTED[n.type]) return unsupported(n, UNSUPPORTED[n.type]!);
      return unsupported(n, n.type.replace(/_/g, ' '));
  }
}
