/**
 * Compiler messages as a Unity student reads them in the Console: the file, the line and column
 * (1-based), `error CS0103:` and Roslyn's own wording where there is one, so a message found here
 * can be looked up and is the one Unity would give. What the exercises leave out says so:
 * "not supported in these exercises: LINQ (Where)".
 */
import type { CsNode } from './tree';

export type Diagnostic = Readonly<{
  /** 1-based, as Unity's Console shows it. */
  line: number;
  column: number;
  /** Roslyn's code (CS0103), or null for the exercises' own limits. */
  code: string | null;
  message: string;
  /** A warning does not stop the code running (a method the exercise never calls). */
  severity: 'error' | 'warning';
}>;

export class CompileError extends Error {
  constructor(readonly diagnostic: Diagnostic) {
    super(diagnostic.message);
  }
}

export function at(node: CsNode, code: string | null, message: string): Diagnostic {
  return {
    line: node.startPosition.row + 1,
    column: node.startPosition.column + 1,
    code,
    message,
    severity: 'error',
  };
}

/** Throws the diagnostic: the compiler stops the member it is in and moves on to the next. */
export function fail(node: CsNode, code: string | null, message: string): never {
  throw new CompileError(at(node, code, message));
}

export function unsupported(node: CsNode, what: string): never {
  return fail(node, null, `not supported in these exercises: ${what}`);
}

/** `Wall2D.cs(12,23): error CS0103: The name 'normalvec' does not exist in the current context` */
export function formatDiagnostic(file: string, d: Diagnostic): string {
  const code = d.code ? ` ${d.code}` : '';
  return `${file}(${d.line},${d.column}): ${d.severity}${code}: ${d.message}`;
}

export const MSG = {
  noName: (n: string) => `The name '${n}' does not exist in the current context`,
  noMember: (t: string, m: string) =>
    `'${t}' does not contain a definition for '${m}' and no accessible extension method '${m}' accepting a first argument of type '${t}' could be found (are you missing a using directive or an assembly reference?)`,
  noStaticMember: (t: string, m: string) => `'${t}' does not contain a definition for '${m}'`,
  noType: (t: string) =>
    `The type or namespace name '${t}' could not be found (are you missing a using directive or an assembly reference?)`,
  convert: (from: string, to: string) => `Cannot implicitly convert type '${from}' to '${to}'`,
  convertExplicit: (from: string, to: string) =>
    `Cannot implicitly convert type '${from}' to '${to}'. An explicit conversion exists (are you missing a cast?)`,
  doubleLiteral: (to: string) =>
    `Literal of type double cannot be implicitly converted to type '${to}'; use an 'F' suffix to create a literal of this type`,
  cast: (from: string, to: string) => `Cannot convert type '${from}' to '${to}'`,
  binary: (op: string, a: string, b: string) =>
    `Operator '${op}' cannot be applied to operands of type '${a}' and '${b}'`,
  ambiguous: (op: string, a: string, b: string) =>
    `Operator '${op}' is ambiguous on operands of type '${a}' and '${b}'`,
  unary: (op: string, a: string) => `Operator '${op}' cannot be applied to operand of type '${a}'`,
  argCount: (m: string, n: number) => `No overload for method '${m}' takes ${n} arguments`,
  argType: (i: number, from: string, to: string) =>
    `Argument ${i}: cannot convert from '${from}' to '${to}'`,
  notAllPaths: (m: string) => `'${m}': not all code paths return a value`,
  localTwice: (n: string) =>
    `A local variable or function named '${n}' is already defined in this scope`,
  localShadows: (n: string) =>
    `A local or parameter named '${n}' cannot be declared in this scope because that name is used in an enclosing local scope to define a local or parameter`,
  notVariable: (what: string) =>
    `Cannot modify the return value of '${what}' because it is not a variable`,
  readOnly: (what: string) =>
    `Property or indexer '${what}' cannot be assigned to -- it is read only`,
  badLeft: () => 'The left-hand side of an assignment must be a variable, property or indexer',
  badStatement: () =>
    'Only assignment, call, increment, decrement, await, and new object expressions can be used as a statement',
  needsInstance: (what: string) =>
    `An object reference is required for the non-static field, method, or property '${what}'`,
  staticViaInstance: (what: string) =>
    `Member '${what}' cannot be accessed with an instance reference; qualify it with a type name instead`,
  returnInVoid: (m: string) =>
    `Since '${m}' returns void, a return keyword must not be followed by an object expression`,
  returnNeedsValue: (t: string) => `An object of a type convertible to '${t}' is required`,
  noLoop: () => 'No enclosing loop out of which to break or continue',
  typeAsValue: (t: string) => `'${t}' is a type, which is not valid in the given context`,
  notInvocable: (what: string) => `Non-invocable member '${what}' cannot be used like a method.`,
  methodGroup: (m: string, to: string) =>
    `Cannot convert method group '${m}' to non-delegate type '${to}'. Did you intend to invoke the method?`,
  typeTwice: (t: string) =>
    `The namespace '<global namespace>' already contains a definition for '${t}'`,
  memberTwice: (t: string, m: string) => `The type '${t}' already contains a definition for '${m}'`,
  voidValue: () => "Cannot implicitly convert type 'void' to 'object'",
} as const;
