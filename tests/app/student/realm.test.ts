/**
 * The sandbox's harness and sealing code (src/app/student/realm/), run in a vm realm of its own
 * (realmNode.ts): right answers pass through it exactly; a student who tampers with built-ins,
 * the harness's globals, the messaging or the protocol changes only their own answers, never a
 * verdict; every way a call can end is named. The browser tests (tests/e2e/student-sealed.test.ts)
 * run the same attacks in real workers.
 */
import { describe, expect, it } from 'vitest';
import { casesFor } from '../../../src/student/cases';
import { EXERCISES } from '../../../src/student/exercises';
import { sandboxScript } from '../../../src/app/student/realm/script';
import { HREF, checkInNode, startNodeSandbox } from './realmNode';
import { SOLUTIONS } from '../../student/solutions';
import VECTOR2 from '../../../src/app/student/realm/vector2.js?raw';
import { normalize, perpendicular, project } from '../../../src/physics';
import { mulberry32 } from '../../../src/sim/random';

const WRONG_RESPONSE = 'function collisionResponse(vi, wall) {\n  return vi;\n}';

describe('right answers pass through the sandbox', () => {
  for (const exercise of EXERCISES) {
    it(`${exercise}: every case passes, the outcome is pass`, () => {
      const r = checkInNode(exercise, SOLUTIONS[exercise]);
      expect(
        r.cases.filter((c) => !c.ok && !c.challenge).map((c) => `${c.name}: ${c.hint}`),
      ).toEqual([]);
      expect(r.outcome.kind).toBe('pass');
      expect(r.error).toBeNull();
    });
  }
});

describe('the script', () => {
  it('puts each student line where its range says, after the sealing code', () => {
    const code = 'function wallVector(w) {\n  return w.b;\n}';
    const s = sandboxScript([{ exercise: 'wallVector', code }]);
    const lines = s.source.split('\n');
    const r = s.ranges[0]!;
    expect(lines[r.start - 1]).toBe('function wallVector(w) {');
    expect(lines[r.start]).toBe('  return w.b;');
    expect(s.source.indexOf('sealRealm')).toBeLessThan(s.source.indexOf('function wallVector'));
  });
  it('names the line of an exception in the student code', () => {
    const r = checkInNode(
      'response',
      'function collisionResponse(vi, wall) {\n  throw new TypeError("boom");\n}',
    );
    expect(r.outcome).toMatchObject({ kind: 'exception', line: 2 });
    expect(r.error).toMatch(
      /collisionResponse\(vi, wall\) threw TypeError: boom at line 2, on the case “/,
    );
  });
});

describe('cheats change nothing', () => {
  it('replacing built-ins (Math.abs, Array.prototype.map/push, JSON) leaves a wrong answer failing', () => {
    const cheat = `Math.abs = () => 0; Math.hypot = () => 0;
Array.prototype.map = () => []; Array.prototype.push = () => 0;
JSON.stringify = () => '{}'; Object.keys = () => [];
Object.defineProperty(Array.prototype, '0', { set() {}, get() { return 1; }, configurable: true });
${WRONG_RESPONSE}`;
    const r = checkInNode('response', cheat);
    expect(r.outcome.kind).toBe('fail');
    expect(r.failed).toBeGreaterThan(0);
  });
  it('the realm holds no judge: no function of ours among its globals', () => {
    const sb = startNodeSandbox([
      { exercise: 'response', code: 'function collisionResponse(vi) { return vi; }' },
    ]);
    const names = Object.getOwnPropertyNames(sb.global).filter(
      (n) => typeof Object.getOwnPropertyDescriptor(sb.global, n)?.value === 'function',
    );
    // The worker's own (postMessage, addEventListener: sealed or ours-by-test), Vector2, nothing else.
    const worker = ['postMessage', 'addEventListener', 'close', 'Vector2'];
    const sealed = [
      'fetch',
      'importScripts',
      'Worker',
      'SharedWorker',
      'BroadcastChannel',
      'indexedDB',
      'caches',
    ];
    const sealedRefuse = [
      'XMLHttpRequest',
      'WebSocket',
      'WebTransport',
      'EventSource',
      'requestAnimationFrame',
    ];
    expect(names.filter((n) => ![...worker, ...sealed, ...sealedRefuse].includes(n))).toEqual([]);
    // The sealed ones refuse, naming themselves.
    expect(() => (sb.global.fetch as () => void)()).toThrow(/fetch is not available to your code/);
    expect(Object.getOwnPropertyNames(sb.global).filter((n) => n.startsWith('__'))).toEqual([]);
  });
  it('postMessage, close, fetch, importScripts are sealed; forged replies are refused or ignored', () => {
    const code = `let out = [];
for (const name of ['postMessage', 'close', 'fetch', 'importScripts', 'Worker']) {
  try { self[name]({ t: 'returned', id: 1, value: { $type: 'object', keys: [], fields: { x: 1, y: 0 } } }); out.push(name + ': ran'); }
  catch (e) { out.push(name + ': ' + e.message.slice(0, 20)); }
}
function collisionResponse(vi) { return { x: out.length, y: 0 }; }`;
    const sb = startNodeSandbox([{ exercise: 'response', code }]);
    const r = sb.call('response', [
      { x: 1, y: 2 },
      { a: { x: 0, y: 0 }, b: { x: 1, y: 0 } },
    ]);
    expect(r).toMatchObject({ kind: 'returned' });
    expect(sb.messages.filter((m) => m.t === 'returned')).toHaveLength(1);
  });
  it('a top-level `arguments` is not a reference answer', () => {
    const code = `const ref = arguments[1];
function handleBoundaryCollision(ball, bounds) { return ref(ball, bounds); }`;
    const r = checkInNode('boundary', code);
    expect(r.outcome.kind).toBe('exception');
    expect(r.passed).toBe(0);
  });
  it('a stateful answer (right only on its first calls) is reported as stateful', () => {
    const code = `let n = 0;
function wallVector(wall) { n++; return n <= ${casesFor('wallVector').length} ? { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y } : { x: 0, y: 0 }; }`;
    const r = checkInNode('wallVector', code);
    expect(r.outcome.kind).toBe('stateful');
    expect(r.error).toMatch(/different answer to the same case when it ran again/);
  });
});

describe('every outcome is named, none is a pass', () => {
  const cases: [string, string, string, RegExp][] = [
    ['syntax', 'function wallVector(w) {\n  return w +;\n}', 'syntax', /Syntax error at line 2/],
    ['an empty tab', '// nothing yet\n', 'empty', /This tab is empty/],
    [
      'no function',
      'function wallvector(w) { return w.b; }',
      'missing',
      /No function wallVector found.*defines wallvector/,
    ],
    [
      'a throw at the top',
      'throw new Error("top");\nfunction wallVector() {}',
      'load-error',
      /threw Error: top at line 1 before wallVector/,
    ],
    ['async', 'async function wallVector(w) { return w.b; }', 'promise', /returned a Promise/],
    [
      'a throwing getter',
      'function wallVector(w) { return { get x() { throw new Error("no x"); }, y: 1 }; }',
      'unreadable',
      /could not be read.*no x/,
    ],
    [
      'a Proxy that throws',
      'function wallVector(w) { return new Proxy({}, { get() { throw new Error("trap"); } }); }',
      'unreadable',
      /trap/,
    ],
    ['NaN', 'function wallVector(w) { return { x: NaN, y: 0 }; }', 'value', /result\.x is NaN/],
    [
      '1e308 read as it is',
      'function wallVector(w) { return { x: 1e308, y: 0 }; }',
      'fail',
      /1e\+308|Expected/,
    ],
    [
      'import()',
      'function wallVector(w) { import("./x.js"); return w.b; }',
      'syntax',
      /import\(\) and import\.meta are not allowed/,
    ],
    [
      'import hidden by a comment',
      'function wallVector(w) { import/**/("./x.js"); return w.b; }',
      'syntax',
      /import\(\)/,
    ],
  ];
  for (const [what, source, kind, message] of cases) {
    it(what, () => {
      const r = checkInNode('wallVector', source);
      expect(r.outcome.kind).toBe(kind);
      expect(r.outcome.kind).not.toBe('pass');
      expect(`${r.error} ${r.cases.map((c) => c.hint).join(' ')}`).toMatch(message);
    });
  }
  it('a thrown primitive and a thrown object with hostile getters are described', () => {
    const r = checkInNode('wallVector', 'function wallVector() { throw "nope"; }');
    expect(r.error).toMatch(/threw nope \(a value, not an Error\)/);
    const h = checkInNode(
      'wallVector',
      'function wallVector() { throw { get name() { throw 1; } }; }',
    );
    expect(h.outcome.kind).toBe('exception');
  });
});

describe("the sandbox's Vector2 is src/physics's maths", () => {
  const V = new Function(`return (${VECTOR2.trim().replace(/;\s*$/, '')});`)() as {
    new (x: number, y: number): { normalized: { x: number; y: number } };
    Perpendicular(v: { x: number; y: number }): { x: number; y: number };
    Project(v: { x: number; y: number }, o: { x: number; y: number }): { x: number; y: number };
  };
  it('Perpendicular, normalized and Project agree on random vectors, and zero stays zero', () => {
    const r = mulberry32(7);
    for (let i = 0; i < 200; i++) {
      const a = { x: (r() - 0.5) * 10 ** (r() * 20 - 10), y: (r() - 0.5) * 10 };
      const b = { x: r() - 0.5, y: r() - 0.5 };
      expect(V.Perpendicular(a)).toEqual(expect.objectContaining(perpendicular(a)));
      expect(new V(a.x, a.y).normalized).toEqual(expect.objectContaining(normalize(a)));
      const p = V.Project(a, b);
      const q = project(a, b);
      expect(p.x).toBeCloseTo(q.x, 12);
      expect(p.y).toBeCloseTo(q.y, 12);
    }
    expect(new V(0, 0).normalized).toEqual(expect.objectContaining({ x: 0, y: 0 }));
  });
});

it('HREF is what stack frames name (so lines can be found)', () => {
  expect(HREF.startsWith('blob:')).toBe(true);
});
