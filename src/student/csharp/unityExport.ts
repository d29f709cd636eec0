/**
 * "Download for Unity": the worksheet's four scripts (PongBall.cs, Wall2D.cs, Ball2D.cs,
 * Table2D.cs) with the student's code in place, ready for Assets/. A script gathers the tabs that
 * share it: PongBall.cs is the Boundary tab's class with the Update-order tab's FixedUpdate (and
 * its MoveBall, when the class has none); Wall2D.cs is the normalVec tab's class with the wallVec
 * tab's `wallVec = …` and `center = …` statements in its Start. A tab written in JavaScript is not
 * translated: the script keeps the C# starter's lines there and carries the JavaScript as a
 * comment to translate, and `needsCSharp` names those tabs (the button says so). Splices are
 * made on the parsed tree (method and statement ranges), never by searching the text.
 */
import type { Exercise } from '../exercises';
import type { ScriptFile } from './adapters';
import { CSHARP_STARTERS } from './starters';
import { type CsNode, type CsParse, named } from './tree';

export type TabCode = Readonly<{ source: string; language: 'javascript' | 'csharp' }>;
export type UnityScript = Readonly<{ name: ScriptFile; text: string }>;
export type UnityExport = Readonly<{
  scripts: readonly UnityScript[];
  needsCSharp: readonly Exercise[];
}>;

type Piece = Readonly<{ start: number; end: number; text: string }>;

function classNode(root: CsNode, name: string): CsNode | null {
  const stack = [root];
  while (stack.length > 0) {
    const n = stack.pop()!;
    if (n.type === 'class_declaration' && n.childForFieldName('name')?.text === name) return n;
    stack.push(...named(n));
  }
  return null;
}

function method(cls: CsNode, name: string): CsNode | null {
  const body = cls.childForFieldName('body');
  return body
    ? (named(body).find(
        (m) => m.type === 'method_declaration' && m.childForFieldName('name')?.text === name,
      ) ?? null)
    : null;
}

/** The statements of `m`'s body that assign one of `fields` (`wallVec = …`, `this.center = …`). */
function assignments(m: CsNode, fields: readonly string[]): CsNode[] {
  const body = m.childForFieldName('body');
  if (!body) return [];
  return named(body).filter((s) => {
    const e = s.type === 'expression_statement' ? named(s)[0] : null;
    const left =
      e?.type === 'assignment_expression'
        ? e.childForFieldName('left')?.text.replace(/^this\./, '')
        : null;
    return left !== null && left !== undefined && fields.includes(left);
  });
}

/** `text` with each piece's range replaced (pieces may come in any order; none overlap). */
function splice(text: string, pieces: readonly Piece[]): string {
  let out = text;
  for (const p of [...pieces].sort((a, b) => b.start - a.start))
    out = out.slice(0, p.start) + p.text + out.slice(p.end);
  return out;
}

const jsComment = (tab: string, source: string): string =>
  `\n// Your JavaScript from the ${tab} tab, to translate into this script (or switch that tab to C#):\n${source
    .split('\n')
    .map((l) => `// ${l}`)
    .join('\n')}\n`;

const TAB_TITLE: Readonly<Record<Exercise, string>> = {
  boundary: 'Boundary',
  updateOrder: 'Update order',
  wallVector: 'wallVec',
  normalVector: 'normalVec',
  isColliding: 'IsCollidingWith',
  response: 'Response',
};

/**
 * One script from its tabs: `base` gives the class; `donor` (a tab of the same script) gives the
 * members `take` chooses. A tab in JavaScript contributes its code as a comment.
 */
function script(
  parse: CsParse,
  cls: string,
  tabs: Partial<Record<Exercise, TabCode>>,
  base: Exercise,
  donor: Exercise | null,
  take: (baseClass: CsNode, donorClass: CsNode, donorText: string) => Piece[],
): string {
  const csharp = (e: Exercise) => (tabs[e]?.language === 'csharp' ? tabs[e]!.source : null);
  const first = csharp(base) ?? (donor ? csharp(donor) : null) ?? CSHARP_STARTERS[base];
  let text = first;
  const from = donor ? csharp(donor) : null;
  if (from !== null && first === csharp(base)) {
    const a = parse(first);
    const b = parse(from);
    try {
      const ca = classNode(a.rootNode, cls);
      const cb = classNode(b.rootNode, cls);
      if (ca && cb && !a.rootNode.hasError && !b.rootNode.hasError)
        text = splice(first, take(ca, cb, from));
    } finally {
      a.delete?.();
      b.delete?.();
    }
  }
  for (const e of donor ? [base, donor] : [base]) {
    const t = tabs[e];
    if (t && t.language !== 'csharp' && t.source.trim() !== '')
      text += jsComment(TAB_TITLE[e], t.source);
  }
  return text;
}

/** PongBall: the Update-order tab's FixedUpdate (and MoveBall when the base has none). */
function pongPieces(base: CsNode, donor: CsNode, text: string): Piece[] {
  const out: Piece[] = [];
  const fixed = method(donor, 'FixedUpdate');
  const mine = method(base, 'FixedUpdate');
  if (fixed && mine)
    out.push({
      start: mine.startIndex,
      end: mine.endIndex,
      text: text.slice(fixed.startIndex, fixed.endIndex),
    });
  const move = method(donor, 'MoveBall');
  if (fixed && move && !method(base, 'MoveBall') && mine) {
    out.push({
      start: mine.endIndex,
      end: mine.endIndex,
      text: `\n\n    ${text.slice(move.startIndex, move.endIndex)}`,
    });
  }
  return out;
}

/** Wall2D: the wallVec tab's `wallVec = …` and `center = …` in place of the normalVec tab's. */
function wallPieces(base: CsNode, donor: CsNode, text: string): Piece[] {
  const fields = ['wallVec', 'center'];
  const mine = method(base, 'Start');
  const theirs = method(donor, 'Start');
  if (!mine || !theirs) return [];
  const old = assignments(mine, fields);
  const replacement = assignments(theirs, fields).map((s) => text.slice(s.startIndex, s.endIndex));
  if (old.length === 0 || replacement.length === 0) return [];
  return [
    { start: old[0]!.startIndex, end: old[0]!.endIndex, text: replacement.join('\n        ') },
    ...old.slice(1).map((s) => ({ start: s.startIndex, end: s.endIndex, text: '' })),
  ];
}

export function unityExport(tabs: Partial<Record<Exercise, TabCode>>, parse: CsParse): UnityExport {
  const needsCSharp = (Object.keys(tabs) as Exercise[]).filter(
    (e) => tabs[e]!.language !== 'csharp' && tabs[e]!.source.trim() !== '',
  );
  return {
    scripts: [
      {
        name: 'PongBall.cs',
        text: script(parse, 'PongBall', tabs, 'boundary', 'updateOrder', pongPieces),
      },
      {
        name: 'Wall2D.cs',
        text: script(parse, 'Wall2D', tabs, 'normalVector', 'wallVector', wallPieces),
      },
      { name: 'Ball2D.cs', text: script(parse, 'Ball2D', tabs, 'isColliding', null, () => []) },
      { name: 'Table2D.cs', text: script(parse, 'Table2D', tabs, 'response', null, () => []) },
    ],
    needsCSharp,
  };
}
