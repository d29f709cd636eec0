/**
 * The few parts of a tree-sitter syntax node the C# compiler reads (web-tree-sitter's `Node` has
 * them all), so the compiler is a pure function of the tree and can be tested on the real parser
 * in Node. Rows and columns are 0-based here; diagnostics show them 1-based, as Unity does.
 */
export type Point = Readonly<{ row: number; column: number }>;

export interface CsNode {
  readonly type: string;
  readonly text: string;
  readonly startPosition: Point;
  readonly endPosition: Point;
  readonly startIndex: number;
  readonly endIndex: number;
  readonly isNamed: boolean;
  readonly isMissing: boolean;
  readonly isError: boolean;
  readonly hasError: boolean;
  readonly childCount: number;
  readonly namedChildCount: number;
  readonly parent: CsNode | null;
  child(i: number): CsNode | null;
  namedChild(i: number): CsNode | null;
  childForFieldName(name: string): CsNode | null;
  fieldNameForChild(i: number): string | null;
}

export interface CsTree {
  readonly rootNode: CsNode;
  /** Frees the tree's memory in the parser's wasm heap. */
  delete?(): void;
}

/** Parses C# source into a tree (parser.ts makes one from tree-sitter-c-sharp). */
export type CsParse = (source: string) => CsTree;

/** The node's named children, in order, comments left out. */
export function named(n: CsNode): CsNode[] {
  const out: CsNode[] = [];
  for (let i = 0; i < n.namedChildCount; i++) {
    const c = n.namedChild(i)!;
    if (c.type !== 'comment') out.push(c);
  }
  return out;
}

/** All the node's children (tokens too), in order. */
export function children(n: CsNode): CsNode[] {
  const out: CsNode[] = [];
  for (let i = 0; i < n.childCount; i++) out.push(n.child(i)!);
  return out;
}

/**
 * The named children that carry no field name (a declarator's initializer, a parameter's default).
 * Nodes are compared by position, never by identity: web-tree-sitter makes a new object per call.
 */
export function unfielded(n: CsNode): CsNode[] {
  const out: CsNode[] = [];
  for (let i = 0; i < n.childCount; i++) {
    const c = n.child(i)!;
    if (c.isNamed && c.type !== 'comment' && n.fieldNameForChild(i) === null) out.push(c);
  }
  return out;
}

/** The text of the node's anonymous `operator` token (`+`, `+=`, `!`). */
export function operatorOf(n: CsNode): string {
  const op = n.childForFieldName('operator');
  if (op) return op.type;
  for (const c of children(n)) if (!c.isNamed) return c.type;
  return '';
}
