/**
 * The side panel beside the canvas: the status line, the live numbers, the contact log, the
 * model and the help line, all built with text nodes (src/app/dom.ts `el`), so nothing from a
 * link or a saved setting can become markup. Each part is redrawn only when it changed.
 */
import type { SceneModel } from '../../sim/scene';
import { el } from '../dom';
import type { SceneController, SceneFrame, SideRow, Status } from './controller';
import type { History } from './history';

export type SidePanelElements = Readonly<{
  status: HTMLElement;
  numbers: HTMLElement;
  note: HTMLElement;
  log: HTMLElement;
  model: HTMLElement;
  help: HTMLElement;
}>;

export type SidePanel = {
  /** Shows the frame's numbers and status, and `c`'s log (cheap when nothing changed). */
  update(c: SceneController, frame: SceneFrame): void;
  /** A new scene: its model, its help, and a full redraw on the next update. */
  show(c: SceneController): void;
};

function rowsKey(rows: readonly SideRow[]): string {
  return rows.map((r) => `${r.name}\u0000${r.value}\u0000${r.tone ?? ''}`).join('\u0001');
}

function modelNodes(model: SceneModel, method: string): Node[] {
  const list = (title: string, items: readonly string[]): Node[] => [
    el('h3', { text: title }),
    el(
      'ul',
      {},
      items.map((i) => el('li', { text: i })),
    ),
  ];
  return [
    ...list('Shapes', model.shapes),
    ...list('Method in use', [method]),
    ...list('Modelled', model.effects),
    ...list('Deliberately not modelled', model.notModelled),
    ...list('Units', [model.units]),
  ];
}

function helpNodes(parts: SceneController['text']['help']): Node[] {
  return parts.map((p) =>
    typeof p === 'string'
      ? document.createTextNode(p)
      : 'kbd' in p
        ? el('kbd', { text: p.kbd })
        : el('b', { text: p.b }),
  );
}

export function createSidePanel(els: SidePanelElements): SidePanel {
  let lastStatus = '';
  let lastRows = '';
  let lastLog: { history: History | null; version: number } = { history: null, version: -1 };
  let lastMethod = '';

  const setStatus = (s: Status): void => {
    const key = `${s.kind}|${s.text}`;
    if (key === lastStatus) return;
    lastStatus = key;
    els.status.textContent = s.text;
    els.status.dataset.kind = s.kind;
  };

  const panel: SidePanel = {
    update(c, frame) {
      setStatus(frame.status);
      const rows = frame.rows;
      const key = rowsKey(rows);
      if (key !== lastRows) {
        lastRows = key;
        els.numbers.replaceChildren(
          ...rows.flatMap((r) => {
            const cls = r.tone ? `c-${r.tone}` : '';
            return [
              el('dt', { className: cls, text: r.name }),
              el('dd', { className: cls, text: r.value }),
            ];
          }),
        );
      }
      const h = c.history;
      if (lastLog.history !== h || lastLog.version !== h.logVersion) {
        lastLog = { history: h, version: h.logVersion };
        els.log.replaceChildren(
          ...(h.log.length === 0
            ? [el('li', { className: 'empty', text: 'No contacts yet: shoot the ball.' })]
            : h.log
                .slice()
                .reverse()
                .map((l) =>
                  el('li', { ...(l.energy ? { className: 'adds-energy' } : {}), text: l.text }),
                )),
        );
      }
      const method = frame.methodName;
      if (method !== lastMethod) {
        lastMethod = method;
        els.model.replaceChildren(...modelNodes(c.model, method));
      }
    },
    show(c) {
      lastStatus = '';
      lastRows = '';
      lastMethod = '';
      lastLog = { history: null, version: -1 };
      els.help.replaceChildren(...helpNodes(c.text.help));
      els.note.textContent = c.text.sideNote ?? '';
      els.note.hidden = c.text.sideNote === null;
    },
  };
  return panel;
}
