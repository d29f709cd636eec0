/**
 * The stability maps: one table per method, rows = ball speeds, columns = time steps, each cell
 * the worst failure of that case (a colour and a letter), linking to the pool debugger opened
 * on that exact case, paused at the step before it failed, with the failure marked.
 */
import { debuggerCase } from '../../lab/caseLink';
import { ALL_METHODS } from '../../lab/plans';
import type { Row } from '../../lab/run';
import { encodeTableUrl, encodeWorksheetUrl } from '../poolUrl';
import { failureOf } from './chartData';
import { dtLabel, FAILURE_STYLE, fmt } from './format';
import { el } from '../dom';

/** The pool.html link that opens `row`'s case (relative, so it works from any sub-path). */
export function caseHref(row: Parameters<typeof debuggerCase>[0]): string {
  const c = debuggerCase(row);
  const extras = c.mark ? { mark: c.mark } : {};
  if (c.scene === 'pool')
    return `./pool.html${encodeTableUrl(c.table, { paused: true, ...extras })}`;
  return `./pool.html${encodeWorksheetUrl(c.spec, extras)}`;
}

/** The legend of failure colours and letters. */
export function failureLegend(list: HTMLElement): void {
  list.replaceChildren();
  for (const f of Object.values(FAILURE_STYLE)) {
    const sw = el('span', { className: 'cell', text: f.mark, attrs: { 'aria-hidden': 'true' } });
    sw.style.background = f.color;
    list.append(el('li', {}, [sw, ` ${f.mark} = ${f.label}`]));
  }
}

/** Draws one map per method for the rows of one scene into `box`. */
export function drawMaps(box: HTMLElement, rows: readonly Row[]): void {
  const speeds = [...new Set(rows.map((r) => r.speed))].sort((a, b) => a - b);
  const dts = [...new Set(rows.map((r) => r.dt))].sort((a, b) => b - a);
  box.replaceChildren();
  if (rows.length === 0) {
    box.append(el('p', { className: 'muted', text: 'No cases of this scene yet: press Run.' }));
    return;
  }
  const byCell = new Map(rows.map((r) => [`${r.method}|${r.speed}|${r.dt}`, r]));
  // Every method with a case of this scene (an engine not chosen has none, and no map).
  for (const m of ALL_METHODS.filter((x) => rows.some((r) => r.method === x))) {
    const table = el('table', { className: 'map', attrs: { 'data-method': m } });
    table.createCaption().textContent = m;
    const head = table.createTHead().insertRow();
    head.append(el('th', { text: 'r/s ╲ dt' }));
    for (const dt of dts) head.append(el('th', { text: dtLabel(dt), attrs: { scope: 'col' } }));
    const body = table.createTBody();
    for (const speed of speeds.slice().reverse()) {
      const tr = body.insertRow();
      tr.append(el('th', { text: speed.toLocaleString('en-GB'), attrs: { scope: 'row' } }));
      for (const dt of dts) {
        const td = tr.insertCell();
        const row = byCell.get(`${m}|${speed}|${dt}`);
        if (!row) {
          td.textContent = '·';
          continue;
        }
        const f = FAILURE_STYLE[failureOf(row)];
        const a = el('a', { className: 'cell', text: f.mark });
        a.style.background = f.color;
        a.href = caseHref(row);
        a.target = '_blank';
        a.rel = 'noopener';
        a.dataset.failure = failureOf(row);
        const where =
          row.scene === 'pool-break'
            ? "the pool page's table, with the lab's rules"
            : 'the pool debugger';
        const opens =
          row.failure === 'fine' || row.failure === 'error' || !row.failureBalls
            ? `Opens this case on ${where}, paused at the start.`
            : `Opens this case on ${where}, paused at the step before it failed, with the failure marked.`;
        a.title =
          `${m}, ${fmt(speed)} r/s, dt ${dtLabel(dt)} (${fmt(row.speed * row.dt)} radii per step): ${f.label}. ` +
          `${row.tunnels} tunnels, ${row.escapes} escapes, ${row.sticks} sticks, energy ${fmt(row.energyDrift)}, ` +
          `error ${fmt(row.positionError)} r. ${opens}`;
        a.setAttribute('aria-label', a.title);
        td.append(a);
      }
    }
    box.append(el('div', { className: 'map-box' }, [table]));
  }
}
