/**
 * Which code plays the scene: "Use my code" | "Use built-in", the one in force pressed; and the
 * words for a fault the student's code raised during play (the student's line, the input).
 */
import type { CompiledProgram } from '../../student/language';
import type { Fault } from '../../student/protocol';
import { el } from '../dom';
import { sourceAt } from './realm/checker';

export type PlaySwitch = Readonly<{ element: HTMLElement; sync(mine: boolean): void }>;

export function playSwitch(
  button: (text: string, onClick: () => void) => HTMLElement,
  use: (on: boolean) => void,
): PlaySwitch {
  const mine = button('Use my code', () => use(true));
  const builtIn = button('Use built-in', () => use(false));
  const element = el(
    'div',
    {
      className: 'code-switch',
      attrs: { role: 'group', 'aria-label': 'Which code plays the scene' },
    },
    [mine, builtIn],
  );
  const sync = (on: boolean) => {
    mine.setAttribute('aria-pressed', String(on));
    builtIn.setAttribute('aria-pressed', String(!on));
  };
  sync(false);
  return { element, sync };
}

/** "HandleBoundaryCollision (line 7): … — called with …", in the student's own lines. */
export function faultText(f: Fault, program: CompiledProgram | null | undefined): string {
  const at = f.line !== null && program ? sourceAt(program, { line: f.line, column: 1 }) : null;
  const where = at ? ` (line ${at.line})` : '';
  const input = f.input
    ? ` — called with ${f.input.length > 200 ? `${f.input.slice(0, 200)}…` : f.input}`
    : '';
  return `${f.call}${where}: ${f.message}${input}`;
}
