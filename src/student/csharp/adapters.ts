/**
 * How each exercise meets a Unity script. The checks and the scenes call the same plain
 * functions for C# as for JavaScript (`wallVector(wall)`, `isCollidingWith(ball, wall)`, …, with
 * structured-cloned {x, y} values); the glue here builds the script's objects from those values,
 * as the Inspector and the scene would (a Wall2D's `top` and `bottom` Transforms, a Ball2D's
 * `transform.position` and Radius), runs the method the worksheet asks for, and reads the answer
 * back as plain values:
 *
 * - boundary: PongBall.HandleBoundaryCollision() on transform.position, Velocity, Radius,
 *   TopBoundary and BottomBoundary; the ball's new position and Velocity.
 * - updateOrder: PongBall.FixedUpdate(), with MoveBall() and HandleBoundaryCollision() supplied
 *   by the checks (they record the order); the ball after it.
 * - wallVector / normalVector: Wall2D's Awake() and Start() with top and bottom set; wallVec or
 *   normalVec.
 * - isColliding: Ball2D.IsCollidingWith(a Wall2D whose Start() has run).
 * - response: Table2D.Update() with white_ball on the wall (so its collision test is true) moving
 *   at vi; white_ball.Velocity after it.
 *
 * Field names are matched without regard to case (Velocity or velocity), as students' scripts
 * differ; a field or method the exercise needs and the script lacks is a clear error.
 */
import type { Exercise } from '../exercises';
import type { Diagnostic } from './diagnostics';
import { type ClassInfo, js } from './model';
import type { Ty } from './types';

export type ScriptFile = 'PongBall.cs' | 'Wall2D.cs' | 'Ball2D.cs' | 'Table2D.cs';

export type AdapterSpec = Readonly<{
  file: ScriptFile;
  cls: string;
  /** The methods the exercise calls (the entry points of reachability). */
  entries: readonly string[];
  /** The worksheet classes supplied when the script does not declare them. */
  builtins: readonly ('Wall2D' | 'Ball2D')[];
}>;

export const ADAPTERS: Readonly<Record<Exercise, AdapterSpec>> = {
  boundary: {
    file: 'PongBall.cs',
    cls: 'PongBall',
    entries: ['HandleBoundaryCollision'],
    builtins: [],
  },
  updateOrder: { file: 'PongBall.cs', cls: 'PongBall', entries: ['FixedUpdate'], builtins: [] },
  wallVector: { file: 'Wall2D.cs', cls: 'Wall2D', entries: ['Awake', 'Start'], builtins: [] },
  normalVector: { file: 'Wall2D.cs', cls: 'Wall2D', entries: ['Awake', 'Start'], builtins: [] },
  isColliding: {
    file: 'Ball2D.cs',
    cls: 'Ball2D',
    entries: ['IsCollidingWith'],
    builtins: ['Wall2D'],
  },
  response: {
    file: 'Table2D.cs',
    cls: 'Table2D',
    entries: ['Update'],
    builtins: ['Wall2D', 'Ball2D'],
  },
};

type Need = Readonly<{ names: readonly string[]; types: readonly Ty[]; optional?: boolean }>;

/** The fields each class must have for the glue to set or read, with the types it accepts. */
const FIELDS: Readonly<Record<string, Readonly<Record<string, Need>>>> = {
  PongBall: {
    velocity: { names: ['Velocity', 'velocity'], types: ['Vector2', 'Vector3'] },
    radius: { names: ['Radius', 'radius'], types: ['float'] },
    top: { names: ['TopBoundary', 'topBoundary'], types: ['float'] },
    bottom: { names: ['BottomBoundary', 'bottomBoundary'], types: ['float'] },
    left: { names: ['LeftBoundary', 'leftBoundary'], types: ['float'], optional: true },
    right: { names: ['RightBoundary', 'rightBoundary'], types: ['float'], optional: true },
  },
  Wall2D: {
    top: { names: ['top'], types: ['Transform'] },
    bottom: { names: ['bottom'], types: ['Transform'] },
    wallVec: { names: ['wallVec'], types: ['Vector2', 'Vector3'] },
    normalVec: { names: ['normalVec'], types: ['Vector2', 'Vector3'] },
  },
  Ball2D: {
    radius: { names: ['Radius', 'radius'], types: ['float'] },
    velocity: { names: ['Velocity', 'velocity'], types: ['Vector2', 'Vector3'] },
  },
  Table2D: {
    ball: { names: ['white_ball', 'whiteBall', 'ball'], types: ['Ball2D'] },
    wall: { names: ['wall', 'walls', 'Walls'], types: ['Wall2D', 'Wall2D[]'] },
  },
};

export type Bound = Readonly<Record<string, { js: string; type: Ty } | null>>;

/** The class's fields for the glue, or the message for the first one missing. */
export function bindFields(cls: ClassInfo, file: string): { bound: Bound } | { error: Diagnostic } {
  const need = FIELDS[cls.name] ?? {};
  const bound: Record<string, { js: string; type: Ty } | null> = {};
  for (const [key, n] of Object.entries(need)) {
    const f = [...cls.fields.values()].find((x) =>
      n.names.some((name) => name.toLowerCase() === x.name.toLowerCase()),
    );
    if (f && !f.isStatic && n.types.includes(f.type)) {
      bound[key] = { js: js(f.name), type: f.type };
      continue;
    }
    if (n.optional && !f) {
      bound[key] = null;
      continue;
    }
    const want = `public ${n.types[0]} ${n.names[0]};`;
    const message = f
      ? `not supported in these exercises: ${cls.name}.${f.name} as ${f.isStatic ? 'a static field' : `a ${f.type}`}; the checks set it as \`${want}\``
      : `${cls.name} needs the field \`${want}\` (in ${file}): the checks set it, as the Inspector would`;
    const node = f?.node ?? cls.node.childForFieldName('name')!;
    return {
      error: {
        line: node.startPosition.row + 1,
        column: node.startPosition.column + 1,
        code: null,
        message,
        severity: 'error',
      },
    };
  }
  return { bound };
}

const v2 = (v: string) => `new $U.Vector2(${v}.x, ${v}.y)`;
const v3 = (v: string) => `new $U.Vector3(${v}.x, ${v}.y, 0)`;
/** A vector field set from an {x, y}: a Vector3 field gets z = 0. */
const setVec = (obj: string, f: { js: string; type: Ty }, v: string) =>
  `${obj}.${f.js} = ${f.type === 'Vector3' ? v3(v) : v2(v)};`;
const plain = (v: string) => `({ x: $U.nn(${v}).x, y: $U.nn(${v}).y })`;
/** Calls a Unity message (Awake, Start) when the script has it. */
const message = (obj: string, cls: ClassInfo, name: string) =>
  cls.methods.has(name) ? [`${obj}.${js(name)}();`] : [];

function pongBall(cls: ClassInfo, b: Bound): string[] {
  const lines = [
    `const o = new ${js(cls.name)}();`,
    'o.transform.position = ' + v3('ball.position') + ';',
    setVec('o', b.velocity!, 'ball.velocity'),
    `o.${b.radius!.js} = $U.f(ball.radius);`,
    `o.${b.top!.js} = $U.f(bounds.max.y);`,
    `o.${b.bottom!.js} = $U.f(bounds.min.y);`,
  ];
  if (b.left) lines.push(`o.${b.left.js} = $U.f(bounds.min.x);`);
  if (b.right) lines.push(`o.${b.right.js} = $U.f(bounds.max.x);`);
  lines.push(
    `const state = () => ({ position: ${plain('o.transform.position')}, velocity: ${plain(`o.${b.velocity!.js}`)}, radius: ball.radius });`,
  );
  return lines;
}

function wall2D(cls: ClassInfo, b: Bound): string[] {
  return [
    `const makeWall = (wall) => {`,
    `  const w = new ${js(cls.name)}();`,
    `  w.${b.top!.js} = new $U.Transform(${v3('wall.b')});`,
    `  w.${b.bottom!.js} = new $U.Transform(${v3('wall.a')});`,
    ...message('w', cls, 'Awake').map((l) => `  ${l}`),
    ...message('w', cls, 'Start').map((l) => `  ${l}`),
    '  return w;',
    '};',
  ];
}

/**
 * The exercise's function in JavaScript, over the compiled classes (`classes` holds the script's
 * and the supplied ones, each with its bound fields).
 */
export function adapterJs(
  exercise: Exercise,
  classes: ReadonlyMap<string, { cls: ClassInfo; bound: Bound }>,
): string[] {
  const get = (name: string) => classes.get(name)!;
  switch (exercise) {
    case 'boundary': {
      const { cls, bound } = get('PongBall');
      return [
        'function handleBoundaryCollision(ball, bounds) {',
        ...pongBall(cls, bound),
        `o.${js('HandleBoundaryCollision')}();`,
        'const s = state();',
        'return { position: s.position, velocity: s.velocity };',
        '}',
      ];
    }
    case 'updateOrder': {
      const { cls, bound } = get('PongBall');
      const put = (what: string) =>
        `const b = ${what}; o.transform.position = ${v3('b.position')}; ${setVec('o', bound.velocity!, 'b.velocity')}`;
      return [
        'function fixedUpdate(ball, bounds, dt) {',
        ...pongBall(cls, bound),
        '$U.Time.fixedDeltaTime = $U.f(dt);',
        '$U.Time.deltaTime = $U.f(dt);',
        `o.${js('MoveBall')} = () => { ${put('moveBall(state(), dt)')} };`,
        `o.${js('HandleBoundaryCollision')} = () => { ${put('handleBoundaryCollision(state(), bounds)')} };`,
        `o.${js('FixedUpdate')}();`,
        'return state();',
        '}',
      ];
    }
    case 'wallVector':
    case 'normalVector': {
      const { cls, bound } = get('Wall2D');
      const field = exercise === 'wallVector' ? bound.wallVec! : bound.normalVec!;
      return [
        `function ${exercise}(wall) {`,
        ...wall2D(cls, bound),
        'const w = makeWall(wall);',
        `return ${plain(`w.${field.js}`)};`,
        '}',
      ];
    }
    case 'isColliding': {
      const wall = get('Wall2D');
      const { cls, bound } = get('Ball2D');
      return [
        'function isCollidingWith(ball, wall) {',
        ...wall2D(wall.cls, wall.bound),
        `const o = new ${js(cls.name)}();`,
        `o.transform.position = ${v3('ball.position')};`,
        `o.${bound.radius!.js} = $U.f(ball.radius);`,
        setVec('o', bound.velocity!, 'ball.velocity'),
        `return o.${js('IsCollidingWith')}(makeWall(wall));`,
        '}',
      ];
    }
    case 'response': {
      const wall = get('Wall2D');
      const ball = get('Ball2D');
      const { cls, bound } = get('Table2D');
      const w = bound.wall!;
      return [
        'function collisionResponse(vi, wall) {',
        ...wall2D(wall.cls, wall.bound),
        'const w = makeWall(wall);',
        `const b = new ${js(ball.cls.name)}();`,
        // On the wall's midpoint, so the script's `if (white_ball.IsCollidingWith(wall))` is true.
        'b.transform.position = new $U.Vector3((wall.a.x + wall.b.x) / 2, (wall.a.y + wall.b.y) / 2, 0);',
        `b.${ball.bound.radius!.js} = $U.f(0.5);`,
        setVec('b', ball.bound.velocity!, 'vi'),
        `const t = new ${js(cls.name)}();`,
        `t.${bound.ball!.js} = b;`,
        `t.${w.js} = ${w.type.endsWith('[]') ? '[w]' : 'w'};`,
        `t.${js('Update')}();`,
        `return ${plain(`b.${ball.bound.velocity!.js}`)};`,
        '}',
      ];
    }
  }
}

/** Methods the update-order glue replaces: they must exist so FixedUpdate can call them. */
export const SUPPLIED_METHODS: Readonly<Partial<Record<Exercise, readonly string[]>>> = {
  updateOrder: ['MoveBall', 'HandleBoundaryCollision'],
};
