/**
 * The C# parser: tree-sitter's maintained C# grammar (tree-sitter-c-sharp, compiled to wasm)
 * through web-tree-sitter. Loading it compiles two wasm modules (the runtime, ~200 KB, and the
 * grammar, 5.3 MB; ~390 KB gzipped), so it is done once, where WebAssembly may be compiled: the
 * compile worker (src/app/student/csharpCompiler.worker.ts) in the browser, Node in the tests.
 * A parse stops after PARSE_MS (tree-sitter's progress callback), so no text can hang it.
 */
import { Language, Parser } from 'web-tree-sitter';
import type { CsParse, CsTree } from './tree';

/** Longest a parse may take; the exercises' scripts parse in about a millisecond. */
export const PARSE_MS = 2000;

export type ParserFiles = Readonly<{
  /** web-tree-sitter.wasm: a URL, or its bytes. */
  runtime: string | Uint8Array;
  /** tree-sitter-c_sharp.wasm: a URL, or its bytes. */
  grammar: string | Uint8Array;
}>;

/** Loads the runtime and grammar once and returns a parse function with a time limit. */
export async function loadCSharpParser(files: ParserFiles): Promise<CsParse> {
  const runtime = files.runtime;
  await Parser.init(
    typeof runtime === 'string'
      ? { locateFile: () => runtime }
      : { wasmBinary: runtime.slice().buffer as ArrayBuffer },
  );
  const language = await Language.load(files.grammar);
  const parser = new Parser();
  parser.setLanguage(language);
  return (source: string): CsTree => {
    const start = Date.now();
    const tree = parser.parse(source, null, {
      progressCallback: () => Date.now() - start > PARSE_MS,
    });
    if (!tree) throw new Error(`The C# parser gave up after ${PARSE_MS / 1000} s.`);
    return tree as unknown as CsTree;
  };
}
