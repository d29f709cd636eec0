/**
 * Method calls: Unity's static methods (`Vector2.Dot(a, b)`, `Mathf.Clamp(x, 0, 1)`,
 * `Debug.Log(x)`), a vector's `Normalize()` and `ToString()`, `transform.Translate(d)`, and the
 * script's own methods, on `this`, on another object or on the class. An overload is chosen as C#
 * chooses it here: among those whose parameters every argument converts to, the one needing the
 * fewest conversions (Mathf.Abs(int) for an int, Mathf.Abs(float) for a float).
 */
import { fail, MSG, unsupported } from './diagnostics';
import { checked, refuseMember } from './members';
import { type Ctx, js, methodTitle } from './model';
import { type CsNode, named } from './tree';
import { type Ty, convertJs, implicitCost } from './types';
import { INSTANCE_PROPS, STATIC_METHODS, type Overload } from './unityApi';
import { type Value, coerce, value, writePlace } from './values';

function argumentValues(ctx: Ctx, n: CsNode): { values: Value[]; nodes: CsNode[] } {
  const list = n.childForFieldName('arguments')!;
  const nodes: CsNode[] = [];
  for (const a of named(list)) {
    if (a.type !== 'argument') continue;
    if (a.childForFieldName('name')) return unsupported(a, 'named arguments');
    const mod = a.text.match(/^(ref|out|in)\b/);
    if (mod) return unsupported(a, `${mod[1]} arguments`);
    nodes.push(a.namedChild(a.namedChildCount - 1)!);
  }
  return { values: nodes.map((x) => ctx.ev.expr(ctx, x)), nodes };
}

/** Picks the overload, converts the arguments; Roslyn's message when none fits. */
function resolve(
  n: CsNode,
  title: string,
  overloads: readonly Overload[],
  args: Value[],
  nodes: CsNode[],
): { o: Overload; js: string[] } {
  let best: { o: Overload; cost: number } | null = null;
  for (const o of overloads) {
    if (o.params.length !== args.length) continue;
    let cost = 0;
    for (let i = 0; i < args.length && cost >= 0; i++) {
      const c = args[i]!.type === 'void' ? null : implicitCost(args[i]!.type, o.params[i]!);
      cost = c === null ? -1 : cost + c;
    }
    if (cost >= 0 && (!best || cost < best.cost)) best = { o, cost };
  }
  if (!best) {
    const same = overloads.find((o) => o.params.length === args.length);
    if (!same) return fail(n, 'CS1501', MSG.argCount(title, args.length));
    for (let i = 0; i < args.length; i++) coerce(args[i]!, same.params[i]!, nodes[i]!);
    return fail(n, 'CS1503', MSG.argType(1, args[0]!.type, same.params[0]!));
  }
  const o = best.o;
  return {
    o,
    js: args.map((a, i) =>
      o.params[i] === 'object' ? a.js : convertJs(a.js, a.type, o.params[i]!),
    ),
  };
}

function ownMethod(
  ctx: Ctx,
  n: CsNode,
  clsName: string,
  name: string,
  target: string | null,
): Value {
  const cls = ctx.classes.get(clsName)!;
  const m = cls.methods.get(name)!;
  if (m.refused) return fail(n, m.refused.code, m.refused.message);
  const { values, nodes } = argumentValues(ctx, n);
  if (values.length !== m.params.length)
    return fail(n, 'CS1501', MSG.argCount(name, values.length));
  const args = values.map((v, i) => coerce(v, m.params[i]!.type, nodes[i]!));
  let on: string;
  if (m.isStatic) on = js(clsName);
  else if (target === null) {
    if (ctx.isStatic) return fail(n, 'CS0120', MSG.needsInstance(methodTitle(clsName, m)));
    on = 'this';
  } else on = target;
  ctx.calls.add(`${clsName}.${name}`);
  return value(`${on}.${js(name)}(${args.join(', ')})`, m.returns);
}

function unityStatic(ctx: Ctx, n: CsNode, type: string, name: string): Value {
  const overloads = STATIC_METHODS[type]?.[name];
  if (!overloads) {
    refuseMember(n, name);
    if (type === 'Vector2' && name === 'Project') {
      return fail(
        n,
        'CS0117',
        `${MSG.noStaticMember(type, name)} (Unity has Vector3.Project; or use Vector2.Dot)`,
      );
    }
    if (INSTANCE_PROPS[type]?.[name])
      return fail(n, 'CS0120', MSG.needsInstance(`${type}.${name}`));
    return fail(n, 'CS0117', MSG.noStaticMember(type, name));
  }
  const { values, nodes } = argumentValues(ctx, n);
  const r = resolve(n, name, overloads, values, nodes);
  return value(
    r.o.js(
      r.js,
      values.map((v) => v.type),
      n.startPosition.row + 1,
    ),
    r.o.returns,
  );
}

function vectorMethod(ctx: Ctx, n: CsNode, obj: Value, name: string): Value {
  const { values } = argumentValues(ctx, n);
  if (name === 'ToString' && values.length === 0)
    return value(`$U.text(${obj.js}, ${JSON.stringify(obj.type)})`, 'string');
  if (name === 'Normalize' && values.length === 0) {
    // A struct's own method: it changes the variable (on a copy it changes nothing, as in C#).
    const normalized = `${obj.js}.normalized`;
    if (obj.place && obj.place.kind !== 'none')
      return value(`(${writePlace(obj.place, normalized, n)}, undefined)`, 'void');
    return value(`void ${normalized}`, 'void');
  }
  if (name === 'Set' && values.length === (obj.type === 'Vector2' ? 2 : 3) && obj.place) {
    const parts = values.map((v, i) =>
      coerce(v, 'float', n.childForFieldName('arguments')!.namedChild(i)!),
    );
    return value(
      `(${writePlace(obj.place, `new $U.${obj.type}(${parts.join(', ')})`, n)}, undefined)`,
      'void',
    );
  }
  if (STATIC_METHODS[obj.type]?.[name])
    return fail(n, 'CS0176', MSG.staticViaInstance(`${obj.type}.${name}`));
  if (INSTANCE_PROPS[obj.type]?.[name])
    return fail(n, 'CS1955', MSG.notInvocable(`${obj.type}.${name}`));
  return fail(n, 'CS1061', MSG.noMember(obj.type, name));
}

export function invocation(ctx: Ctx, n: CsNode): Value {
  const fn = n.childForFieldName('function')!;
  if (fn.type === 'identifier') {
    const name = fn.text;
    if (ctx.cls.methods.has(name)) return ownMethod(ctx, n, ctx.cls.name, name, null);
    refuseMember(fn, name);
    if (name === 'print') return unityStatic(ctx, n, 'Debug', 'Log');
    if (name === 'nameof') return unsupported(fn, 'reflection (nameof)');
    const v = ctx.ev.operand(ctx, fn);
    if (v.kind === 'value' && ctx.cls.fields.has(name))
      return fail(fn, 'CS1955', MSG.notInvocable(`${ctx.cls.name}.${name}`));
    return fail(fn, 'CS0103', MSG.noName(name));
  }
  if (fn.type === 'generic_name') {
    const id = fn.namedChild(0)?.text ?? fn.text;
    refuseMember(fn, id);
    return unsupported(fn, `generics (${id}<…>)`);
  }
  if (fn.type !== 'member_access_expression')
    return unsupported(fn, 'calling this kind of expression');
  const nameNode = fn.childForFieldName('name')!;
  if (nameNode.type === 'generic_name') {
    const id = nameNode.namedChild(0)?.text ?? nameNode.text;
    refuseMember(nameNode, id);
    return unsupported(nameNode, `generics (${id}<…>)`);
  }
  const name = nameNode.text;
  const left = ctx.ev.operand(ctx, fn.childForFieldName('expression')!);
  if (left.kind === 'type') {
    const cls = ctx.classes.get(left.name);
    if (cls?.methods.has(name)) {
      if (!cls.methods.get(name)!.isStatic)
        return fail(
          nameNode,
          'CS0120',
          MSG.needsInstance(methodTitle(cls.name, cls.methods.get(name)!)),
        );
      return ownMethod(ctx, n, cls.name, name, null);
    }
    return unityStatic(ctx, n, left.name, name);
  }
  const t: Ty = left.type;
  if (t === 'Vector2' || t === 'Vector3') return vectorMethod(ctx, n, left, name);
  if (name === 'ToString' && named(n.childForFieldName('arguments')!).length === 0) {
    return value(`$U.text(${left.js}, ${JSON.stringify(t)})`, 'string');
  }
  if (t === 'Transform' && name === 'Translate') {
    const { values, nodes } = argumentValues(ctx, n);
    if (values.length !== 1) return fail(n, 'CS1501', MSG.argCount(name, values.length));
    return value(`${checked(left)}.Translate(${coerce(values[0]!, 'Vector3', nodes[0]!)})`, 'void');
  }
  const cls = ctx.classes.get(t);
  if (cls?.methods.has(name)) {
    const m = cls.methods.get(name)!;
    if (m.isStatic)
      return fail(nameNode, 'CS0176', MSG.staticViaInstance(methodTitle(cls.name, m)));
    return ownMethod(ctx, n, cls.name, name, checked(left));
  }
  refuseMember(nameNode, name);
  if (t.startsWith('!')) return unsupported(nameNode, `Unity's ${t.slice(1)}`);
  if (cls?.fields.has(name) || INSTANCE_PROPS[t]?.[name])
    return fail(nameNode, 'CS1955', MSG.notInvocable(`${t}.${name}`));
  return fail(nameNode, 'CS1061', MSG.noMember(t, name));
}
