/**
 * The generated JavaScript as lines, each remembering the C# line it came from (or null for the
 * runtime and the glue), so an exception's line in the sealed realm maps back to the student's
 * C# line (compile.ts `lineMap`).
 */
export type OutLine = Readonly<{ text: string; line: number | null }>;

export class Output {
  readonly lines: OutLine[] = [];
  private depth = 0;

  emit(text: string, line: number | null): void {
    this.lines.push({ text: `${'  '.repeat(this.depth)}${text}`, line });
  }

  /** Emits `text` and indents what follows (`if (c) {`). */
  open(text: string, line: number | null): void {
    this.emit(text, line);
    this.depth++;
  }

  /** Indents what follows (after `} else {`). */
  indent(): void {
    this.depth++;
  }

  /** Ends an indented part with `text` (`}`, `} else {`, `} while (c);`). */
  close(text: string, line: number | null = null): void {
    this.depth--;
    this.emit(text, line);
  }

  /** Emits `head {`, the body one level in, then `}`. */
  block(head: string, line: number | null, body: () => void, tail = '}'): void {
    this.emit(`${head} {`, line);
    this.depth++;
    body();
    this.depth--;
    this.emit(tail, null);
  }

  append(other: Output): void {
    for (const l of other.lines)
      this.lines.push({ text: `${'  '.repeat(this.depth)}${l.text}`, line: l.line });
  }
}
