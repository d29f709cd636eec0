/**
 * `a.b`: a static member of a type (`Vector2.zero`, `Mathf.PI`, a static field), a property of a
 * Unity value (`v.normalized`, `transform.position`) or a field of a script's class
 * (`other.normalVec`), with Roslyn's messages when there is no such member (CS1061, CS0117), a
 * static member reached through an instance (CS0176) and the reverse (CS0120). A member read
 * through an object the script holds is null-checked, so a missing reference is C#'s
 * NullReferenceException, not a JavaScript TypeError.
 */
import { fail, MSG, unsupported } from './diagnostics';
import { type Ctx, js } from './model';
import { unityOnly } from './resolveType';
import type { CsNode } from './tree';
import {
  INSTANCE_METHODS,
  INSTANCE_PROPS,
  STATIC_METHODS,
  STATIC_PROPS,
  UNITY_ONLY,
} from './unityApi';
import { type Operand, type Place, type Value, value } from './values';

const LINQ = new Set([
  'Where',
  'Select',
  'OrderBy',
  'OrderByDescending',
  'Sum',
  'Average',
  'Any',
  'All',
  'First',
  'FirstOrDefault',
  'Last',
  'Count',
  'ToList',
  'ToArray',
  'Aggregate',
  'Min',
  'Max',
  'Distinct',
]);
const REFLECTION = new Set([
  'GetType',
  'GetField',
  'GetMethod',
  'GetProperty',
  'Invoke',
  'InvokeRepeating',
  'SendMessage',
  'BroadcastMessage',
]);
const COROUTINES = new Set(['StartCoroutine', 'StopCoroutine', 'StopAllCoroutines']);
const COMPONENTS = new Set([
  'GetComponent',
  'GetComponents',
  'GetComponentInChildren',
  'AddComponent',
  'FindObjectOfType',
  'Find',
  'Instantiate',
  'Destroy',
]);

/** The exercises' limits for a member name that belongs to LINQ, reflection or coroutines. */
export function refuseMember(node: CsNode, name: string): void {
  if (LINQ.has(name)) unsupported(node, `LINQ (${name})`);
  if (REFLECTION.has(name)) unsupported(node, `reflection (${name})`);
  if (COROUTINES.has(name)) unsupported(node, `coroutines (${name})`);
  if (COMPONENTS.has(name))
    unsupported(node, `${name} (the checks set your script's fields for you)`);
}

/** The null check an object reference gets before one of its members is used. */
export const checked = (v: Value): string =>
  v.js === 'this' || v.js === 'this.transform' ? v.js : `$U.nn(${v.js})`;

function staticMember(ctx: Ctx, n: CsNode, type: string, name: string): Operand {
  if (type === 'UnityEngine' || type === 'System') {
    if (ctx.classes.has(name) || STATIC_PROPS[name] || STATIC_METHODS[name])
      return { kind: 'type', name, node: n };
    if (name === 'Linq' || name === 'Collections' || name === 'Reflection')
      return unsupported(n, `System.${name}`);
    return fail(
      n,
      'CS0234',
      `The type or namespace name '${name}' does not exist in the namespace '${type}' (are you missing an assembly reference?)`,
    );
  }
  const p = STATIC_PROPS[type]?.[name];
  if (p)
    return value(p.js(''), p.type, {
      place: {
        kind: 'none',
        code: 'CS0200',
        message: MSG.readOnly(`${type}.${name}`),
        title: `${type}.${name}`,
      },
    });
  if (STATIC_METHODS[type]?.[name]) return fail(n, 'CS0428', MSG.methodGroup(name, 'object'));
  const cls = ctx.classes.get(type);
  if (cls) {
    const f = cls.fields.get(name);
    if (f) {
      if (!f.isStatic) return fail(n, 'CS0120', MSG.needsInstance(`${type}.${name}`));
      const at = `${js(type)}.${js(name)}`;
      return value(at, f.type, { place: { kind: 'var', js: at, title: `${type}.${name}` } });
    }
    if (cls.methods.has(name)) return fail(n, 'CS0428', MSG.methodGroup(name, 'object'));
  }
  refuseMember(n, name);
  return fail(n, 'CS0117', MSG.noStaticMember(type, name));
}

function instanceMember(ctx: Ctx, n: CsNode, obj: Value, name: string): Value {
  const t = obj.type;
  if (t.startsWith('!')) return unityOnly(n, t.slice(1));
  const unity = INSTANCE_PROPS[t]?.[name];
  if (unity) {
    const read = unity.js(t === 'Transform' ? checked(obj) : obj.js);
    let place: Place;
    if (
      unity.component &&
      obj.place &&
      obj.place.kind !== 'none' &&
      obj.place.kind !== 'property'
    ) {
      place = {
        kind: 'component',
        of: obj.place,
        vector: t,
        name: unity.component,
        title: `${obj.place.title}.${name}`,
      };
    } else if (unity.component) {
      const title = obj.place?.title ?? t;
      place = { kind: 'none', code: 'CS1612', message: MSG.notVariable(title), title };
    } else if (unity.settable) {
      place = { kind: 'property', js: read, title: `${t}.${name}` };
    } else {
      place = {
        kind: 'none',
        code: 'CS0200',
        message: MSG.readOnly(`${t}.${name}`),
        title: `${t}.${name}`,
      };
    }
    return value(read, unity.type, { place });
  }
  if (STATIC_METHODS[t]?.[name] || STATIC_PROPS[t]?.[name]) {
    return fail(n, 'CS0176', MSG.staticViaInstance(`${t}.${name}`));
  }
  if (INSTANCE_METHODS[t]?.[name] || name === 'Normalize' || name === 'ToString') {
    return fail(n, 'CS0428', MSG.methodGroup(name, 'object'));
  }
  if (t.endsWith('[]')) {
    if (name === 'Length') return value(`${checked(obj)}.length`, 'int');
    refuseMember(n, name);
    return fail(n, 'CS1061', MSG.noMember(t, name));
  }
  const cls = ctx.classes.get(t);
  if (cls) {
    const f = cls.fields.get(name);
    if (f) {
      if (f.isStatic) return fail(n, 'CS0176', MSG.staticViaInstance(`${t}.${name}`));
      const at = `${checked(obj)}.${js(name)}`;
      return value(at, f.type, { place: { kind: 'var', js: at, title: `${t}.${name}` } });
    }
    if (name === 'transform' && cls.behaviour)
      return value(`${checked(obj)}.transform`, 'Transform');
    if (cls.methods.has(name)) return fail(n, 'CS0428', MSG.methodGroup(name, 'object'));
    const refused = cls.refused.get(name);
    if (refused) return fail(n, null, refused.message);
  }
  if (UNITY_ONLY.has(t)) return unityOnly(n, t);
  refuseMember(n, name);
  return fail(n, 'CS1061', MSG.noMember(t, name));
}

export function memberAccess(ctx: Ctx, n: CsNode, left: Operand): Operand {
  const nameNode = n.childForFieldName('name') ?? n.namedChild(n.namedChildCount - 1)!;
  if (nameNode.type === 'generic_name') {
    return unsupported(nameNode, `generics (${nameNode.namedChild(0)?.text ?? nameNode.text}<…>)`);
  }
  const name = nameNode.text;
  if (left.kind === 'type') return staticMember(ctx, nameNode, left.name, name);
  return instanceMember(ctx, nameNode, left, name);
}
