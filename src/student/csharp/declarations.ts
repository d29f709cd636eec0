/**
 * The first pass over a script: its classes, each with its fields (type, static, initializer)
 * and methods (parameters, return type), so a method body can use a member declared below it, as
 * C# allows. Attributes ([SerializeField], [Header]) are read past; `using` directives and
 * namespaces are accepted. What the exercises leave out (structs, interfaces, properties,
 * constructors, ref/out parameters) is recorded against its name, and becomes an error only
 * when the exercise needs it (compile.ts): a pasted Unity script keeps its other members.
 */
import { type Diagnostic, CompileError, at, fail, MSG, unsupported } from './diagnostics';
import type { ClassInfo, FieldInfo, MethodInfo, ParamInfo } from './model';
import { resolveType } from './resolveType';
import { type CsNode, named, unfielded } from './tree';
import type { Ty } from './types';

const OTHER_TYPES: Readonly<Record<string, string>> = {
  struct_declaration: 'declaring a struct',
  interface_declaration: 'interfaces',
  enum_declaration: 'enums',
  delegate_declaration: 'delegates',
  record_declaration: 'records',
};

const MEMBER_KINDS: Readonly<Record<string, string>> = {
  property_declaration: 'properties (get/set)',
  constructor_declaration: 'constructors (Unity creates MonoBehaviours; use Start)',
  destructor_declaration: 'destructors',
  event_declaration: 'events',
  event_field_declaration: 'events',
  indexer_declaration: 'indexers',
  operator_declaration: 'operator declarations',
  conversion_operator_declaration: 'conversion operators',
  class_declaration: 'nested classes',
  struct_declaration: 'nested structs',
  enum_declaration: 'enums',
  interface_declaration: 'interfaces',
  delegate_declaration: 'delegates',
};

const isStatic = (n: CsNode): boolean =>
  named(n).some((c) => c.type === 'modifier' && c.text === 'static');

/** The class declarations of a compilation unit (through namespaces), and the top-level problems. */
export function classNodes(root: CsNode, problems: Diagnostic[]): CsNode[] {
  const out: CsNode[] = [];
  const visit = (n: CsNode): void => {
    for (const c of named(n)) {
      if (c.type === 'class_declaration') out.push(c);
      else if (
        c.type === 'namespace_declaration' ||
        c.type === 'file_scoped_namespace_declaration'
      ) {
        visit(c.childForFieldName('body') ?? c);
      } else if (c.type === 'declaration_list') visit(c);
      else if (OTHER_TYPES[c.type])
        problems.push(at(c, null, `not supported in these exercises: ${OTHER_TYPES[c.type]}`));
      else if (c.type === 'global_statement') {
        problems.push(
          at(
            c,
            'CS0116',
            'A namespace cannot directly contain members such as fields, methods or statements',
          ),
        );
      }
    }
  };
  visit(root);
  return out;
}

/** A class's name, base and member list, before any type is resolved (types may name each other). */
export function shellOf(node: CsNode, builtin: boolean): ClassInfo {
  const name = node.childForFieldName('name')!.text;
  const base = named(node).find((c) => c.type === 'base_list');
  const baseName = base?.namedChild(0)?.text ?? null;
  if (node.childForFieldName('type_parameters')) unsupported(node, `generic classes (${name}<…>)`);
  if (baseName && baseName !== 'MonoBehaviour' && baseName !== 'UnityEngine.MonoBehaviour') {
    return fail(
      base!,
      null,
      `not supported in these exercises: a class deriving from ${baseName} (derive from MonoBehaviour)`,
    );
  }
  return {
    name,
    node,
    behaviour: baseName !== null,
    builtin,
    fields: new Map(),
    methods: new Map(),
    refused: new Map(),
  };
}

function params(list: CsNode, classes: ReadonlyMap<string, ClassInfo>): ParamInfo[] {
  const out: ParamInfo[] = [];
  for (const p of named(list)) {
    if (p.type !== 'parameter') return unsupported(p, 'params arrays');
    const mod = named(p).find((c) => c.type === 'modifier');
    if (mod) return unsupported(mod, `${mod.text} parameters`);
    const value = unfielded(p).find((c) => c.type !== 'attribute_list' && c.type !== 'modifier');
    if (value) return unsupported(value, 'default parameter values');
    const type = p.childForFieldName('type');
    if (!type) return unsupported(p, 'parameters without a type');
    out.push({ name: p.childForFieldName('name')!.text, type: resolveType(type, classes) });
  }
  return out;
}

function addField(
  cls: ClassInfo,
  decl: CsNode,
  classes: ReadonlyMap<string, ClassInfo>,
  problems: Diagnostic[],
): void {
  const vd = named(decl).find((c) => c.type === 'variable_declaration')!;
  let type: Ty;
  const typeNode = vd.childForFieldName('type')!;
  const st = isStatic(decl);
  const constant = named(decl).some((c) => c.type === 'modifier' && c.text === 'const');
  try {
    type = resolveType(typeNode, classes);
  } catch (e) {
    if (!(e instanceof CompileError)) throw e;
    // A field of a type the exercises do not model: fine until the exercise's code uses it.
    for (const d of named(vd).filter((c) => c.type === 'variable_declarator')) {
      cls.refused.set(d.childForFieldName('name')!.text, e.diagnostic);
    }
    return;
  }
  for (const d of named(vd).filter((c) => c.type === 'variable_declarator')) {
    const name = d.childForFieldName('name')!.text;
    if (cls.fields.has(name) || cls.methods.has(name)) {
      problems.push(at(d, 'CS0102', MSG.memberTwice(cls.name, name)));
      continue;
    }
    const init = unfielded(d)[0] ?? null;
    const field: FieldInfo = { name, type, isStatic: st || constant, node: d, init };
    cls.fields.set(name, field);
  }
}

function addMethod(
  cls: ClassInfo,
  m: CsNode,
  classes: ReadonlyMap<string, ClassInfo>,
  problems: Diagnostic[],
): void {
  const name = m.childForFieldName('name')!.text;
  if (cls.methods.has(name) || cls.fields.has(name)) {
    problems.push(
      at(
        m.childForFieldName('name')!,
        'CS0111',
        `not supported in these exercises: two methods named '${name}' (overloads)`,
      ),
    );
    return;
  }
  let refused: Diagnostic | null = null;
  let ps: ParamInfo[] = [];
  let returns: Ty = 'void';
  try {
    if (m.childForFieldName('type_parameters')) unsupported(m, `generic methods (${name}<…>)`);
    if (named(m).some((c) => c.type === 'modifier' && c.text === 'async'))
      unsupported(m, 'async methods');
    returns = resolveType(m.childForFieldName('returns') ?? m.childForFieldName('type')!, classes);
    ps = params(m.childForFieldName('parameters')!, classes);
    if (!m.childForFieldName('body')) unsupported(m, 'methods without a body (=> or abstract)');
  } catch (e) {
    if (!(e instanceof CompileError)) throw e;
    refused = e.diagnostic;
  }
  const info: MethodInfo = { name, params: ps, returns, isStatic: isStatic(m), node: m, refused };
  cls.methods.set(name, info);
}

/** Fills in a class's fields and methods, once every class of the program has its shell. */
export function fillMembers(
  cls: ClassInfo,
  classes: ReadonlyMap<string, ClassInfo>,
  problems: Diagnostic[],
): void {
  const body = cls.node.childForFieldName('body');
  if (!body) return;
  for (const member of named(body)) {
    if (member.type === 'field_declaration') addField(cls, member, classes, problems);
    else if (member.type === 'method_declaration') addMethod(cls, member, classes, problems);
    else if (MEMBER_KINDS[member.type]) {
      const name = member.childForFieldName('name')?.text ?? member.type;
      cls.refused.set(
        name,
        at(member, null, `not supported in these exercises: ${MEMBER_KINDS[member.type]}`),
      );
    }
  }
}
