/**
 * The Targets section in plain words: each goal as a sentence, what this run found, and for a
 * goal not met, what that means (most misses are the price of being exact, or cases no computer
 * arithmetic can follow, not bugs). "Met" and "Not met here" labels, never "✗ fails".
 */
import type { Row } from '../../lab/run';
import { summarise } from '../../lab/summary';
import { el } from '../dom';

export function drawTargets(list: HTMLElement, rows: readonly Row[]): void {
  const s = summarise(rows);
  list.replaceChildren();
  if (s.targets.length === 0) {
    list.append(
      el('li', {
        className: 'muted',
        text: 'Run an experiment: the goals are checked against the cases measured here.',
      }),
    );
    return;
  }
  for (const t of s.targets) {
    const li = el('li', { className: 'target', attrs: { 'data-holds': String(t.holds) } });
    li.append(
      el('span', { className: 'target-tag', text: t.holds ? 'Met' : 'Not met here' }),
      el('p', { className: 'target-goal', text: t.goal }),
      el('p', { className: 'target-finding', text: t.finding }),
    );
    if (t.why)
      li.append(
        el('p', { className: 'target-why' }, [el('strong', { text: 'What this means: ' }), t.why]),
      );
    li.title = `${t.name}: ${t.detail}`;
    list.append(li);
  }
}
