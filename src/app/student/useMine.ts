/**
 * `#use=mine`: the address hash with which a link (the lab's "your code" rows) asks a page to
 * play its scene on the student's own saved functions, as if they had pressed "Use my code".
 * Only saved code is ever played this way: code that arrives in the same link (`#code=…`) is
 * shown and waits for Run, as always (src/app/studentLoader.ts).
 */
export const USE_MINE_HASH = '#use=mine';

/** True when `hash` asks for the student's code (`#use=mine`, alone or among other keys). */
export function asksForMine(hash: string): boolean {
  return /(?:^#|&)use=mine(?:&|$)/.test(hash);
}

/** True when `hash` carries shared code (`#code=…`). */
export function carriesCode(hash: string): boolean {
  return /(?:^#|&)code=/.test(hash);
}
