/**
 * The Worksheet guide on the Pong page (Part 1 and Q3 a–c; the guide itself is src/app/guide/),
 * fetched on demand (src/app/guide/onDemand.ts): on Open, or at once for `?guide=STEP`.
 *
 * A step's set-up is for this visit only, like an address's parameters: it
 * opens the debugger without saving that, so nothing the user saved changes and the next plain
 * visit opens as they left it. (It used to press the D key's toggle, which saves `debug: true`.)
 */
import type { BugName } from '../../sim/pong';
import { mountGuideOnDemand } from '../guide/onDemand';

export type PongGuidePage = Readonly<{
  /** Where the guide's panel goes (the top of the debugger column). */
  into: HTMLElement;
  /** The address as the page opened (before the physics switch rewrote it). */
  search: string;
  /** Computer vs computer (the menu's "Watch"). */
  watch(): void;
  /** Opens or closes the debugger for this visit, WITHOUT saving it to the settings. */
  showDebug(open: boolean): void;
  /** Loads a "Show me" demo and pauses on it. */
  showDemo(name: BugName): void;
}>;

/** Settles once the guide has its first place (src/app/guide/onDemand.ts). */
export function attachPongGuide(p: PongGuidePage): Promise<void> {
  return mountGuideOnDemand(
    p.into,
    async () => {
      const [mount, { pongGuideHost }] = await Promise.all([
        import('../guide/mount'),
        import('../guide/pongHost'),
      ]);
      const host = pongGuideHost({
        watch: () => p.watch(),
        debug: (open) => p.showDebug(open),
        showDemo: (name) => p.showDemo(name),
      });
      return [mount, host] as const;
    },
    p.search,
  );
}
