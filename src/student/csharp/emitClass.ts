/**
 * A script's class as a JavaScript class: fields set in the constructor (their defaults, then
 * their initialisers, in order, as C# runs them), each method compiled on its own so that one
 * method's error does not hide another's, and what each method calls (compile.ts keeps only the
 * methods the exercise can reach; the others, if they do not compile, are left out with a
 * warning). MonoBehaviours extend the runtime's MonoBehaviour, which gives them `transform`.
 */
import { type Diagnostic, CompileError, MSG, at } from './diagnostics';
import { expr, operand } from './expressions';
import { type ClassInfo, type Ctx, type Local, type MethodInfo, js, methodTitle } from './model';
import { Output } from './output';
import { alwaysReturns, statement } from './statements';
import { named } from './tree';
import { defaultJs } from './types';
import { coerce } from './values';

const EV = { expr, operand } as const;

export type CompiledMethod = Readonly<{
  method: MethodInfo;
  out: Output | null;
  error: Diagnostic | null;
  calls: ReadonlySet<string>;
}>;

export type CompiledClass = Readonly<{
  cls: ClassInfo;
  constructorOut: Output;
  statics: Output;
  errors: Diagnostic[];
  methods: CompiledMethod[];
}>;

function context(
  classes: ReadonlyMap<string, ClassInfo>,
  cls: ClassInfo,
  method: MethodInfo | null,
  isStatic: boolean,
): Ctx {
  const params = new Map<string, Local>();
  for (const p of method?.params ?? []) params.set(p.name, { type: p.type, js: js(p.name) });
  return {
    ev: EV,
    classes,
    cls,
    method,
    isStatic,
    scopes: [params],
    declared: new Set(params.keys()),
    loops: 0,
    calls: new Set(),
    temps: 0,
  };
}

function compileMethod(
  classes: ReadonlyMap<string, ClassInfo>,
  cls: ClassInfo,
  m: MethodInfo,
): CompiledMethod {
  const ctx = context(classes, cls, m, m.isStatic);
  if (m.refused) return { method: m, out: null, error: m.refused, calls: ctx.calls };
  const body = m.node.childForFieldName('body')!;
  const out = new Output();
  try {
    const head = `${m.isStatic ? 'static ' : ''}${js(m.name)}(${m.params.map((p) => js(p.name)).join(', ')})`;
    out.block(head, body.startPosition.row + 1, () => {
      for (const s of named(body)) statement(ctx, s, out);
    });
    if (m.returns !== 'void' && !alwaysReturns(body)) {
      return {
        method: m,
        out: null,
        error: at(
          m.node.childForFieldName('name')!,
          'CS0161',
          MSG.notAllPaths(methodTitle(cls.name, m)),
        ),
        calls: ctx.calls,
      };
    }
  } catch (e) {
    if (!(e instanceof CompileError)) throw e;
    return { method: m, out: null, error: e.diagnostic, calls: ctx.calls };
  }
  return { method: m, out, error: null, calls: ctx.calls };
}

export function compileClass(
  classes: ReadonlyMap<string, ClassInfo>,
  cls: ClassInfo,
): CompiledClass {
  const errors: Diagnostic[] = [];
  const constructorOut = new Output();
  const statics = new Output();
  for (const f of cls.fields.values()) {
    const line = f.node.startPosition.row + 1;
    let init = defaultJs(f.type);
    if (f.init) {
      try {
        init = coerce(expr(context(classes, cls, null, f.isStatic), f.init), f.type, f.init);
      } catch (e) {
        if (!(e instanceof CompileError)) throw e;
        errors.push(e.diagnostic);
      }
    }
    if (f.isStatic) statics.emit(`${js(cls.name)}.${js(f.name)} = ${init};`, line);
    else constructorOut.emit(`this.${js(f.name)} = ${init};`, line);
  }
  const methods = [...cls.methods.values()].map((m) => compileMethod(classes, cls, m));
  return { cls, constructorOut, statics, errors, methods };
}

/** The class's JavaScript, with every method that compiled. */
export function emitClass(c: CompiledClass): Output {
  const out = new Output();
  const base = c.cls.behaviour ? ' extends $U.MonoBehaviour' : '';
  out.block(`class ${js(c.cls.name)}${base}`, c.cls.node.startPosition.row + 1, () => {
    out.block('constructor()', null, () => {
      if (c.cls.behaviour) out.emit('super();', null);
      out.append(c.constructorOut);
    });
    for (const m of c.methods) if (m.out) out.append(m.out);
  });
  out.append(c.statics);
  return out;
}
