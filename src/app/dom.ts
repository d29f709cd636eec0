/**
 * The one DOM helper for the pages: find an element the page's HTML must have (`byId`), and
 * build small trees with text only (`el`): never `innerHTML`, so nothing from a URL, a saved
 * setting or a student's code can ever become markup.
 */

/** A page's element by id; throws an Error naming the id when the HTML lacks it. */
export function byId<T extends HTMLElement = HTMLElement>(id: string, doc: Document = document): T {
  const found = doc.getElementById(id);
  if (!found)
    throw new Error(`This page is missing the element #${id} (its HTML and script differ).`);
  return found as T;
}

export type ElProps = Readonly<{
  className?: string;
  /** Set as textContent (never parsed as HTML). */
  text?: string;
  attrs?: Readonly<Record<string, string>>;
}>;

/**
 * A new element: `el('li', { className: 'on', text: 'Check, then move' })`,
 * `el('dl', {}, [el('dt', { text: 'v' }), el('dd', { text: '(1, 0)' })])`. Children that are
 * strings become text nodes. `doc` is for tests and other documents.
 */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: ElProps = {},
  children: readonly (Node | string)[] = [],
  doc: Document = document,
): HTMLElementTagNameMap[K] {
  const node = doc.createElement(tag);
  if (props.className !== undefined) node.className = props.className;
  if (props.attrs) for (const [k, v] of Object.entries(props.attrs)) node.setAttribute(k, v);
  if (props.text !== undefined) node.textContent = props.text;
  if (children.length > 0) node.append(...children);
  return node;
}

/**
 * Shows every part of the page marked `data-building` (theme.css keeps them unpainted while the
 * script builds them). Also called on an uncaught error (notice.ts), so a page whose script
 * failed half way shows what it has rather than an empty column.
 */
export function revealBuilt(doc: Document = document): void {
  for (const part of doc.querySelectorAll('[data-building]')) part.removeAttribute('data-building');
}
