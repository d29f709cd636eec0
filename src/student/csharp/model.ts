/**
 * What the compiler knows about the scripts' classes (their fields and methods, from
 * declarations.ts), and the state it carries through one method body: the scopes of locals, the
 * method's return type, whether it is static, the loops it is in, and the student methods it
 * calls (so a method no exercise reaches can be left out with a warning). Names the student
 * declared are written `$name` in the JavaScript, so no C# name can clash with a JavaScript one
 * (`Math`, `constructor`, `arguments`) or with the runtime's.
 */
import type { CsNode } from './tree';
import type { Ty } from './types';
import type { Operand, Value } from './values';

/** The expression compiler, handed to the modules it calls back into (no import cycle). */
export type Evaluator = Readonly<{
  expr(ctx: Ctx, n: CsNode): Value;
  operand(ctx: Ctx, n: CsNode): Operand;
}>;

export type FieldInfo = Readonly<{
  name: string;
  type: Ty;
  isStatic: boolean;
  node: CsNode;
  init: CsNode | null;
}>;

export type ParamInfo = Readonly<{ name: string; type: Ty }>;

export type MethodInfo = Readonly<{
  name: string;
  params: readonly ParamInfo[];
  returns: Ty;
  isStatic: boolean;
  node: CsNode;
  /** Why it cannot be compiled (its signature uses something the exercises leave out), or null. */
  refused: import('./diagnostics').Diagnostic | null;
}>;

export type ClassInfo = {
  readonly name: string;
  readonly node: CsNode;
  /** A MonoBehaviour: it has `transform`, and Unity (here: the checks) creates it. */
  readonly behaviour: boolean;
  /** One of the worksheet's scripts supplied by Ricochet (the script's own file is elsewhere). */
  readonly builtin: boolean;
  readonly fields: Map<string, FieldInfo>;
  readonly methods: Map<string, MethodInfo>;
  /** Members the exercises cannot compile (a property, a constructor): using one says why. */
  readonly refused: Map<string, import('./diagnostics').Diagnostic>;
};

/** A local or parameter; `fixed`: a foreach variable, which C# does not let the loop assign. */
export type Local = Readonly<{ type: Ty; js: string; fixed?: boolean }>;

export type Ctx = {
  readonly ev: Evaluator;
  readonly classes: ReadonlyMap<string, ClassInfo>;
  readonly cls: ClassInfo;
  readonly method: MethodInfo | null;
  readonly isStatic: boolean;
  readonly scopes: Map<string, Local>[];
  /** Names declared anywhere in the method so far (C# forbids reusing one in a nested scope). */
  readonly declared: Set<string>;
  loops: number;
  /** Student methods this body calls, as `Class.Method`. */
  readonly calls: Set<string>;
  /** A counter for temporaries the JavaScript needs. */
  temps: number;
};

export const js = (name: string): string => `$${name}`;

export function lookupLocal(ctx: Ctx, name: string): Local | null {
  for (let i = ctx.scopes.length - 1; i >= 0; i--) {
    const l = ctx.scopes[i]!.get(name);
    if (l) return l;
  }
  return null;
}

/** `Wall2D.Start()`, `Ball2D.IsCollidingWith(Wall2D)`, as Roslyn names a method in messages. */
export function methodTitle(cls: string, m: MethodInfo): string {
  return `${cls}.${m.name}(${m.params.map((p) => p.type).join(', ')})`;
}
