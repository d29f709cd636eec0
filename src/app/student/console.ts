/**
 * The Console under the results: what the student's code printed (console.log, C#'s Debug.Log),
 * with a run of the same line shown once and counted, as Unity's Console does with Collapse on
 * (a Debug.Log in Table2D.Update prints on every case: 14 × "Collision detected" reads as one).
 */
export function consoleText(lines: readonly string[]): string {
  const out: string[] = [];
  for (let i = 0; i < lines.length;) {
    let n = 1;
    while (i + n < lines.length && lines[i + n] === lines[i]) n++;
    out.push(n > 1 ? `${lines[i]}  ×${n}` : lines[i]!);
    i += n;
  }
  return out.join('\n');
}
