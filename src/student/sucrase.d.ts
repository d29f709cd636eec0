/**
 * Types for the two parts of sucrase's CommonJS build that src/student/program.ts uses: the
 * transform, and the parser whose tokens tell an `import` keyword from the word in a string, a
 * comment or a property name. (The package's own types describe its main entry only.)
 */
declare module 'sucrase/dist/parser/index.js' {
  export function parse(
    input: string,
    isJSXEnabled: boolean,
    isTypeScriptEnabled: boolean,
    isFlowEnabled: boolean,
  ): { tokens: readonly { type: number; start: number; end: number }[] };
}
declare module 'sucrase/dist/parser/tokenizer/types.js' {
  export const TokenType: Readonly<Record<string, number>>;
}
