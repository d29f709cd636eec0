/**
 * A type written in the script (`float`, `Vector2`, `Wall2D[]`, `UnityEngine.Vector2`) as the
 * compiler's type, or the reason it is not one: "The type or namespace name 'Vectr2' could not be
 * found" (CS0246), or "not supported in these exercises" for generics, nullable types, Unity's
 * other components and C#'s other number types.
 */
import { fail, MSG, unsupported } from './diagnostics';
import type { ClassInfo } from './model';
import type { CsNode } from './tree';
import type { Ty } from './types';
import { STATIC_TYPES, UNITY_ONLY, VALUE_TYPE_NAMES } from './unityApi';

const PREDEFINED = new Set(['float', 'int', 'double', 'bool', 'string', 'void']);

export function unityOnly(node: CsNode, name: string): never {
  if (name === 'IEnumerator' || name === 'Coroutine' || name === 'WaitForSeconds') {
    return unsupported(node, `coroutines (${name})`);
  }
  return unsupported(node, `Unity's ${name} (the checks give your script its values directly)`);
}

export function resolveType(node: CsNode, classes: ReadonlyMap<string, ClassInfo>): Ty {
  switch (node.type) {
    case 'predefined_type':
      if (PREDEFINED.has(node.text)) return node.text;
      return unsupported(node, `the type '${node.text}' (use float, int, double or bool)`);
    case 'identifier': {
      const name = node.text;
      if (VALUE_TYPE_NAMES.has(name) || classes.has(name)) return name;
      if (name === 'Color') return 'Color';
      if (UNITY_ONLY.has(name)) return unityOnly(node, name);
      if (STATIC_TYPES.has(name))
        return fail(node, 'CS0723', `Cannot declare a variable of static type '${name}'`);
      if (name === 'List' || name === 'Dictionary') return unsupported(node, `${name}<…>`);
      return fail(node, 'CS0246', MSG.noType(name));
    }
    case 'qualified_name': {
      const parts = node.text.split('.');
      const last = node.namedChild(node.namedChildCount - 1)!;
      if (last.type === 'generic_name') return resolveType(last, classes);
      if (parts.length === 2 && (parts[0] === 'UnityEngine' || parts[0] === 'System')) {
        return resolveType(last, classes);
      }
      return fail(node, 'CS0246', MSG.noType(node.text));
    }
    case 'array_type': {
      const rank = node.childForFieldName('rank');
      if (rank && rank.text.replace(/\s/g, '') !== '[]')
        return unsupported(rank, 'multi-dimensional arrays');
      return `${resolveType(node.childForFieldName('type')!, classes)}[]`;
    }
    case 'generic_name': {
      const id = node.namedChild(0)?.text ?? node.text;
      return unsupported(node, `generics (${id}<…>)`);
    }
    case 'nullable_type':
      return unsupported(node, `nullable types (${node.text})`);
    case 'tuple_type':
      return unsupported(node, 'tuples');
    case 'implicit_type':
      return fail(
        node,
        'CS0825',
        "The contextual keyword 'var' may only appear within a local variable declaration or in script code",
      );
    default:
      return unsupported(node, `the type ${node.text}`);
  }
}
