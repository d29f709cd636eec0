/**
 * What sits under the scene. On a wide screen (1280×720, 1920×1080) the scene fills the left
 * column's height, so the construction inset stays in the side column, under the guide, and the
 * Contacts log further down. On a squarer screen (a 1024×768 classroom projector, 5:4 monitors)
 * the scene is limited by the column's width and leaves room under it: the worksheet's inset
 * moves there, as wide as the scene, or on the full table (no inset) the Contacts log does, and
 * the side column is left to the guide and the numbers. Below 1001 px everything is one column.
 * CSS cannot move an element between the two columns (each scrolls on its own), so this does,
 * on the query's change, on a change of scene (`data-scene` on the stage) and around printing.
 */

/**
 * The screens where the room under the scene is used (pool.css lays that out). Not in print:
 * the printed page puts the inset beside the numbers, so the page stays one sheet.
 */
export const INSET_UNDER_SCENE = 'screen and (min-width: 1001px) and (max-aspect-ratio: 7/5)';

export type UnderScene = Readonly<{
  /** The scene's stage; its `data-scene` is 'worksheet' or 'pool' (page.ts sets it). */
  stage: HTMLElement;
  /** The left column (the scene and its status): what goes under the scene is appended to it. */
  under: HTMLElement;
  /** The construction inset and the element in the side column it follows there (the guide's host). */
  inset: HTMLElement;
  insetAfter: HTMLElement;
  /** The Contacts log and the element it follows in the side column (the debugger's panel). */
  log: HTMLElement;
  logAfter: HTMLElement;
}>;

const home = (el: HTMLElement, after: HTMLElement): void => {
  if (after.nextElementSibling !== el) after.after(el);
};
const below = (el: HTMLElement, column: HTMLElement): void => {
  if (el.parentElement !== column || column.lastElementChild !== el) column.append(el);
};

/**
 * Places the inset and the log now, on every change of the query or the scene, and for printing
 * (`beforeprint`: the side column; `afterprint`: back), since a browser may lay the printout out
 * before it tells media listeners. Returns a function that stops it.
 */
export function placeUnderScene(p: UnderScene, win: Window = window): () => void {
  const query = win.matchMedia(INSET_UNDER_SCENE);
  let printing = false;
  const place = (): void => {
    const room = query.matches && !printing;
    const table = p.stage.dataset.scene === 'pool';
    if (room && !table) below(p.inset, p.under);
    else home(p.inset, p.insetAfter);
    if (room && table) below(p.log, p.under);
    else home(p.log, p.logAfter);
  };
  const before = (): void => {
    printing = true;
    place();
  };
  const after = (): void => {
    printing = false;
    place();
  };
  const scene = new MutationObserver(place);
  place();
  query.addEventListener('change', place);
  scene.observe(p.stage, { attributes: true, attributeFilter: ['data-scene'] });
  win.addEventListener('beforeprint', before);
  win.addEventListener('afterprint', after);
  return () => {
    query.removeEventListener('change', place);
    scene.disconnect();
    win.removeEventListener('beforeprint', before);
    win.removeEventListener('afterprint', after);
  };
}
