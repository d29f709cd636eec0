/**
 * C# statements of the subset as JavaScript, one C# statement per generated line where it can
 * be (so a line in a stack trace is a line of the script): blocks, local declarations (`var`
 * too), expression statements, if/else, for, foreach over an array, while, do, return, break and
 * continue. C#'s scope rules are checked (a name declared twice, CS0128; a name reused in a nested
 * scope, CS0136), and so is a method that can end without returning its value (CS0161).
 */
import { fail, MSG, unsupported } from './diagnostics';
import { condition, expr } from './expressions';
import { type Ctx, type Local, js, lookupLocal } from './model';
import type { Output } from './output';
import { resolveType } from './resolveType';
import { type CsNode, named, unfielded } from './tree';
import { type Ty, isArray, elementOf, implicitCost } from './types';
import { coerce } from './values';

const UNSUPPORTED: Readonly<Record<string, string>> = {
  switch_statement: 'switch (use if / else if)',
  try_statement: 'try/catch',
  throw_statement: 'throw',
  yield_statement: 'coroutines (yield)',
  using_statement: 'using statements',
  lock_statement: 'lock',
  goto_statement: 'goto',
  labeled_statement: 'labels',
  local_function_statement: 'local functions',
  unsafe_statement: 'unsafe code',
  fixed_statement: 'unsafe code',
  checked_statement: 'checked/unchecked',
};

const STATEMENT_EXPRESSIONS = new Set([
  'assignment_expression',
  'invocation_expression',
  'postfix_unary_expression',
  'prefix_unary_expression',
  'object_creation_expression',
]);

const line = (n: CsNode): number => n.startPosition.row + 1;

function declare(ctx: Ctx, nameNode: CsNode, local: Local): void {
  const name = nameNode.text;
  if (ctx.scopes[ctx.scopes.length - 1]!.has(name))
    return fail(nameNode, 'CS0128', MSG.localTwice(name));
  if (lookupLocal(ctx, name) || ctx.declared.has(name)) {
    return fail(nameNode, 'CS0136', MSG.localShadows(name));
  }
  ctx.declared.add(name);
  ctx.scopes[ctx.scopes.length - 1]!.set(name, local);
}

function scoped<T>(ctx: Ctx, body: () => T): T {
  ctx.scopes.push(new Map());
  try {
    return body();
  } finally {
    const gone = ctx.scopes.pop()!;
    // A sibling scope may reuse a name (C# allows it), so only enclosing ones keep it declared.
    for (const name of gone.keys()) ctx.declared.delete(name);
  }
}

/** `float a = 1, b;` → `let $a = 1, $b = 0;`. */
function declaration(ctx: Ctx, vd: CsNode): string {
  const typeNode = vd.childForFieldName('type')!;
  const implicit = typeNode.type === 'implicit_type';
  const parts: string[] = [];
  for (const d of named(vd).filter((c) => c.type === 'variable_declarator')) {
    const nameNode = d.childForFieldName('name')!;
    const init = unfielded(d)[0] ?? null;
    let type: Ty;
    let js0: string;
    if (implicit) {
      if (!init) return fail(d, 'CS0818', 'Implicitly-typed variables must be initialized');
      const v = expr(ctx, init);
      if (v.type === 'null' || v.type === 'void') {
        return fail(
          d,
          'CS0815',
          `Cannot assign ${v.type === 'null' ? '<null>' : 'void'} to an implicitly-typed variable`,
        );
      }
      type = v.type;
      js0 = v.js;
    } else {
      type = resolveType(typeNode, ctx.classes);
      if (type === 'void')
        return fail(typeNode, 'CS1547', "Keyword 'void' cannot be used in this context");
      // C# requires assignment before use; an uninitialised local starts at its default here.
      js0 = init ? coerce(expr(ctx, init), type, init) : 'undefined';
    }
    declare(ctx, nameNode, { type, js: js(nameNode.text) });
    parts.push(`${js(nameNode.text)} = ${js0}`);
  }
  return `let ${parts.join(', ')}`;
}

function expressionStatement(ctx: Ctx, n: CsNode): string {
  const e = named(n)[0];
  if (!e) return '';
  if (!STATEMENT_EXPRESSIONS.has(e.type)) {
    expr(ctx, e);
    return fail(e, 'CS0201', MSG.badStatement());
  }
  return expr(ctx, e).js;
}

function forStatement(ctx: Ctx, n: CsNode, out: Output): void {
  scoped(ctx, () => {
    const init = n.childForFieldName('initializer');
    const cond = n.childForFieldName('condition');
    const updates: string[] = [];
    let initJs = '';
    if (init?.type === 'variable_declaration') initJs = declaration(ctx, init);
    else if (init) initJs = expr(ctx, init).js;
    const condJs = cond ? condition(ctx, cond) : '';
    for (let i = 0; i < n.childCount; i++) {
      if (n.fieldNameForChild(i) === 'update') updates.push(expr(ctx, n.child(i)!).js);
    }
    ctx.loops++;
    out.block(`for (${initJs}; ${condJs}; ${updates.join(', ')})`, line(n), () =>
      body(ctx, n.childForFieldName('body')!, out),
    );
    ctx.loops--;
  });
}

function foreachStatement(ctx: Ctx, n: CsNode, out: Output): void {
  const left = n.childForFieldName('left')!;
  if (left.type !== 'identifier') return unsupported(left, 'deconstruction in foreach');
  const over = expr(ctx, n.childForFieldName('right')!);
  if (!isArray(over.type))
    return unsupported(n, `foreach over ${over.type} (foreach works on arrays here)`);
  const typeNode = n.childForFieldName('type')!;
  const el = elementOf(over.type);
  const t = typeNode.type === 'implicit_type' ? el : resolveType(typeNode, ctx.classes);
  if (implicitCost(el, t) === null) return fail(typeNode, 'CS0030', MSG.cast(el, t));
  scoped(ctx, () => {
    declare(ctx, left, { type: t, js: js(left.text), fixed: true });
    ctx.loops++;
    out.block(`for (const ${js(left.text)} of $U.nn(${over.js}))`, line(n), () =>
      body(ctx, n.childForFieldName('body')!, out),
    );
    ctx.loops--;
  });
}

function returnStatement(ctx: Ctx, n: CsNode): string {
  const m = ctx.method!;
  const e = named(n)[0];
  if (m.returns === 'void') {
    if (e)
      return fail(
        n,
        'CS0127',
        MSG.returnInVoid(`${ctx.cls.name}.${m.name}(${m.params.map((p) => p.type).join(', ')})`),
      );
    return 'return';
  }
  if (!e) return fail(n, 'CS0126', MSG.returnNeedsValue(m.returns));
  return `return ${coerce(expr(ctx, e), m.returns, e)}`;
}

/** A loop or if body: a block, or a single statement in its own scope. */
function body(ctx: Ctx, n: CsNode, out: Output): void {
  scoped(ctx, () => {
    if (n.type === 'block') for (const s of named(n)) statement(ctx, s, out);
    else statement(ctx, n, out);
  });
}

export function statement(ctx: Ctx, n: CsNode, out: Output): void {
  switch (n.type) {
    case 'block':
      scoped(ctx, () =>
        out.block('', line(n), () => named(n).forEach((s) => statement(ctx, s, out))),
      );
      return;
    case 'local_declaration_statement': {
      const vd = named(n).find((c) => c.type === 'variable_declaration')!;
      if (named(n).some((c) => c.type === 'modifier' && c.text === 'const')) {
        return out.emit(`${declaration(ctx, vd).replace(/^let/, 'const')};`, line(n));
      }
      return out.emit(`${declaration(ctx, vd)};`, line(n));
    }
    case 'expression_statement':
      return out.emit(`${expressionStatement(ctx, n)};`, line(n));
    case 'empty_statement':
      return;
    case 'if_statement': {
      const c = condition(ctx, n.childForFieldName('condition')!);
      const alt = n.childForFieldName('alternative');
      out.open(`if (${c}) {`, line(n));
      body(ctx, n.childForFieldName('consequence')!, out);
      if (alt) {
        out.close('} else {', line(alt));
        out.indent();
        body(ctx, alt, out);
      }
      out.close('}');
      return;
    }
    case 'while_statement': {
      const c = condition(ctx, n.childForFieldName('condition')!);
      ctx.loops++;
      out.block(`while (${c})`, line(n), () => body(ctx, n.childForFieldName('body')!, out));
      ctx.loops--;
      return;
    }
    case 'do_statement': {
      ctx.loops++;
      out.open('do {', line(n));
      body(ctx, n.childForFieldName('body')!, out);
      ctx.loops--;
      const cNode = n.childForFieldName('condition')!;
      return out.close(`} while (${condition(ctx, cNode)});`, line(cNode));
    }
    case 'for_statement':
      return forStatement(ctx, n, out);
    case 'foreach_statement':
      return foreachStatement(ctx, n, out);
    case 'return_statement':
      return out.emit(`${returnStatement(ctx, n)};`, line(n));
    case 'break_statement':
    case 'continue_statement':
      if (ctx.loops === 0) return fail(n, 'CS0139', MSG.noLoop());
      return out.emit(`${n.type === 'break_statement' ? 'break' : 'continue'};`, line(n));
    default:
      return unsupported(n, UNSUPPORTED[n.type] ?? n.type.replace(/_/g, ' '));
  }
}

/** True when running `n` always ends in a return (C#'s reachability, for CS0161). */
export function alwaysReturns(n: CsNode): boolean {
  switch (n.type) {
    case 'return_statement':
    case 'throw_statement':
      return true;
    case 'block':
      return named(n).some(alwaysReturns);
    case 'if_statement': {
      const alt = n.childForFieldName('alternative');
      return !!alt && alwaysReturns(n.childForFieldName('consequence')!) && alwaysReturns(alt);
    }
    case 'while_statement':
    case 'for_statement': {
      const c = n.childForFieldName('condition');
      const infinite = !c || c.text === 'true';
      return infinite && !containsBreak(n.childForFieldName('body')!);
    }
    case 'do_statement':
      return alwaysReturns(n.childForFieldName('body')!);
    default:
      return false;
  }
}

function containsBreak(n: CsNode): boolean {
  if (n.type === 'break_statement') return true;
  if (['for_statement', 'while_statement', 'do_statement', 'foreach_statement'].includes(n.type))
    return false;
  return named(n).some(containsBreak);
}
