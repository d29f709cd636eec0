/**
 * The scripts of the workers that run a student's code, as text for a Blob URL (no eval: the
 * pages' CSP allows `worker-src blob:`, never `unsafe-eval`).
 *
 * A **sandbox** (`sandboxScript`, a classic worker) holds only: seal.js, Vector2 (vector2.js),
 * harness.js and the student's code, one factory per exercise. It checks answers and measures the
 * lab's cells: nothing of ours that judges is in it. A **player** (`playerScript`, a module worker)
 * plays a scene on the student's code, so it imports the scene's step (src/student/play.worker.ts)
 * as a module: its bindings are the module's own, never globals the student's code could find.
 *
 * Both scripts run seal.js as a statement of its own before the statement that holds the
 * student's code, and hand its result over through a global that the second statement deletes
 * before its student code is even evaluated. So whatever the student's text does, even if it
 * managed to close our factory function early, it runs in a realm already sealed, with nothing of
 * ours left to take. Each factory is `function (…) { "use strict"; <their code> ; return <fn> }`:
 * only the update order's gets parameters (the worksheet's moveBall and handleBoundaryCollision).
 */
import HARNESS from './harness.js?raw';
import SEAL from './seal.js?raw';
import VECTOR2 from './vector2.js?raw';
import { EXERCISE_INFO, type Exercise } from '../../../student/exercises';
import type { LineRange } from '../../../student/lines';

export type RealmProgram = Readonly<{ exercise: Exercise; code: string }>;
export type RealmScript = Readonly<{ source: string; ranges: readonly LineRange[] }>;

const REALM_GLOBAL = '__ricochetRealm';
export const PLAYER_GLOBAL = '__ricochetPlay';

/** A raw file's one function or class, as an expression. */
const expr = (text: string): string => `(${text.trim().replace(/;\s*$/, '')})`;

/** `self.<name>`, read once and deleted. */
const take = (name: string): string =>
  `(function () { var r = self.${name}; delete self.${name}; return r; })()`;

/** The factories object literal, and where each exercise's code starts in the script. */
function factories(programs: readonly RealmProgram[], firstLine: number) {
  const out: string[] = ['{'];
  const ranges: LineRange[] = [];
  for (const p of programs) {
    const fn = EXERCISE_INFO[p.exercise].fn;
    const params = p.exercise === 'updateOrder' ? 'moveBall, handleBoundaryCollision' : '';
    out.push(`${JSON.stringify(p.exercise)}: function (${params}) { "use strict";`);
    const lines = p.code.split('\n');
    ranges.push({ exercise: p.exercise, start: firstLine + out.length + 1, lines: lines.length });
    out.push(...lines, `;return typeof ${fn} === "function" ? ${fn} : undefined;`, '},');
  }
  out.push('}');
  return { text: out.join('\n'), ranges };
}

function assemble(head: readonly string[], call: string, programs: readonly RealmProgram[]) {
  const before = [...head, `self.${REALM_GLOBAL} = ${expr(SEAL)}(self, ${expr(VECTOR2)});`, call];
  const lineCount = before.join('\n').split('\n').length;
  const f = factories(programs, lineCount);
  const setup = {
    exercises: programs.map((p) => p.exercise),
    ranges: f.ranges,
  };
  return {
    source: `${before.join('\n')}\n${f.text},\n${JSON.stringify(setup)});\n`,
    ranges: f.ranges,
  };
}

/** The sandbox's script: seal, then the harness with the student's factories. */
export function sandboxScript(programs: readonly RealmProgram[]): RealmScript {
  return assemble(["'use strict';"], `${expr(HARNESS)}(${take(REALM_GLOBAL)},`, programs);
}

/**
 * The player's script (a module): import the player runtime (absolute URL, same origin), seal,
 * then hand the runtime the sealed realm and the student's factories.
 */
export function playerScript(runtimeUrl: string, programs: readonly RealmProgram[]): RealmScript {
  return assemble(
    [`import ${JSON.stringify(runtimeUrl)};`],
    `(function (realm, play, factories, setup) { play(realm, factories, setup); })(${take(REALM_GLOBAL)}, ${take(PLAYER_GLOBAL)},`,
    programs,
  );
}
