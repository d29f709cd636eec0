/**
 * Syntax errors, read from tree-sitter's error recovery and worded as Unity's compiler words
 * them. A MISSING token is what the parser had to invent: `;` → "; expected" (CS1002) at the
 * end of the token before it, as Roslyn places it. An ERROR node is text the grammar could not
 * place: when it runs on past the end of a line whose last token cannot end a statement, the
 * statement on that line lacks its `;` (the usual cause); otherwise its first token is named.
 */
import { type Diagnostic } from './diagnostics';
import { type CsNode, children } from './tree';

const EXPECTED: Readonly<Record<string, readonly [string, string]>> = {
  ';': ['CS1002', '; expected'],
  '}': ['CS1513', '} expected'],
  '{': ['CS1514', '{ expected'],
  ')': ['CS1026', ') expected'],
  identifier: ['CS1001', 'Identifier expected'],
};

/** Tokens after which a line may end inside a statement (an operator, an opening, a comma). */
const CONTINUES = new Set([
  ';',
  '{',
  '}',
  ',',
  '(',
  '[',
  '=',
  '+',
  '-',
  '*',
  '/',
  '%',
  '<',
  '>',
  '<=',
  '>=',
  '==',
  '!=',
  '&&',
  '||',
  '!',
  '+=',
  '-=',
  '*=',
  '/=',
  '?',
  ':',
  '.',
  'return',
  'else',
  'new',
]);

function diag(line: number, column: number, code: string | null, message: string): Diagnostic {
  return { line: line + 1, column: column + 1, code, message, severity: 'error' };
}

/** The leaf tokens under `n`, comments left out, in order. */
function leaves(n: CsNode, out: CsNode[] = []): CsNode[] {
  if (n.childCount === 0) {
    if (n.type !== 'comment') out.push(n);
    return out;
  }
  for (const c of children(n)) leaves(c, out);
  return out;
}

/** The first MISSING or ERROR node in document order. */
function firstProblem(n: CsNode): CsNode | null {
  if (n.isMissing || n.isError) return n;
  if (!n.hasError) return null;
  for (const c of children(n)) {
    const p = firstProblem(c);
    if (p) return p;
  }
  return null;
}

/** Punctuation a statement may be missing; anything else tree-sitter invents is not the cause. */
const PUNCTUATION = new Set([',', ']', '(', '=', ':']);

function missing(n: CsNode, prev: CsNode | null): Diagnostic {
  const known =
    EXPECTED[n.type] ??
    (PUNCTUATION.has(n.type) ? (['CS1003', `Syntax error, '${n.type}' expected`] as const) : null);
  if (!known) {
    const word = prev?.text ?? n.type;
    const p = prev ? prev.startPosition : n.startPosition;
    return diag(p.row, p.column, 'CS1525', `Invalid expression term '${word}'`);
  }
  const [code, text] = known;
  // Roslyn reports a missing token at the end of the token before it.
  const p = prev ? prev.endPosition : n.startPosition;
  return diag(p.row, p.column, code, text);
}

function errorNode(n: CsNode, prev: CsNode | null): Diagnostic {
  const toks = leaves(n);
  let inBody = false;
  for (let p = n.parent; p; p = p.parent) {
    if (p.type === 'block') inBody = true;
    if (p.type === 'block' || p.type === 'declaration_list') break;
  }
  // In a method body: the statement before this text ended at a line break without its ';'.
  let before = prev;
  for (const t of inBody ? toks : []) {
    if (before && t.startPosition.row > before.endPosition.row && !CONTINUES.has(before.type)) {
      return diag(before.endPosition.row, before.endPosition.column, 'CS1002', '; expected');
    }
    before = t;
  }
  const first = toks[0] ?? n;
  const word = first.text.length > 20 ? `${first.text.slice(0, 20)}…` : first.text;
  if (first.type === 'else') {
    return diag(
      first.startPosition.row,
      first.startPosition.column,
      'CS1525',
      "Invalid expression term 'else'",
    );
  }
  return inBody
    ? diag(
        first.startPosition.row,
        first.startPosition.column,
        'CS1525',
        `Invalid expression term '${word}'`,
      )
    : diag(
        first.startPosition.row,
        first.startPosition.column,
        'CS1519',
        `Invalid token '${word}' in class, record, struct, or interface member declaration`,
      );
}

/** The token that ends just before `n` starts (for placing "; expected"). */
function tokenBefore(root: CsNode, n: CsNode): CsNode | null {
  let best: CsNode | null = null;
  for (const t of leaves(root)) {
    if (t.endIndex <= n.startIndex && !t.isMissing) best = t;
    else break;
  }
  return best;
}

/** The first syntax error in the tree, or null when it parsed cleanly. */
export function syntaxError(root: CsNode): Diagnostic | null {
  const p = firstProblem(root);
  if (!p) return null;
  // More { than }: the file ends before a block does (Roslyn: "} expected" at the end).
  const toks = leaves(root).filter((t) => !t.isMissing);
  const open = toks.filter((t) => t.type === '{').length;
  const close = toks.filter((t) => t.type === '}').length;
  if (open > close && toks.length > 0) {
    const last = toks[toks.length - 1]!;
    return diag(last.endPosition.row, last.endPosition.column, 'CS1513', '} expected');
  }
  const prev = tokenBefore(root, p);
  return p.isMissing ? missing(p, prev) : errorNode(p, prev);
}
