/**
 * Where the construction inset (the last bounce drawn like the lecture slide) sits. On a wide
 * screen (1280×720, 1920×1080) the scene fills the left column's height, so the inset stays in
 * the side column, under the guide. On a squarer screen (a 1024×768 classroom projector, 5:4
 * monitors) the scene is limited by the column's width and leaves room under it, so the inset
 * moves there, as wide as the scene, and the side column is left to the guide and the numbers.
 * Below 1001 px everything is one column and the inset follows the guide. CSS cannot move one
 * element between the two columns (each scrolls on its own), so this does, on the query's change.
 */

/**
 * The screens where the inset goes under the scene (pool.css lays that out). Not in print: the
 * printed page puts the inset beside the numbers, so the page stays one sheet.
 */
export const INSET_UNDER_SCENE = 'screen and (min-width: 1001px) and (max-aspect-ratio: 7/5)';

export type InsetPlaces = Readonly<{
  inset: HTMLElement;
  /** The left column (the scene and its status): the inset is appended to it. */
  under: HTMLElement;
  /** The element in the side column the inset follows there (the guide's host). */
  after: HTMLElement;
}>;

/**
 * Places the inset now, on every change of the query, and for printing (`beforeprint`: the side
 * column; `afterprint`: back), since a browser may lay the printout out before it tells media
 * listeners. Returns a function that stops it.
 */
export function placeInset(places: InsetPlaces, win: Window = window): () => void {
  const query = win.matchMedia(INSET_UNDER_SCENE);
  let printing = false;
  const place = (): void => {
    if (query.matches && !printing) {
      if (places.inset.parentElement !== places.under) places.under.append(places.inset);
    } else if (places.after.nextElementSibling !== places.inset) {
      places.after.after(places.inset);
    }
  };
  const before = (): void => {
    printing = true;
    place();
  };
  const after = (): void => {
    printing = false;
    place();
  };
  place();
  query.addEventListener('change', place);
  win.addEventListener('beforeprint', before);
  win.addEventListener('afterprint', after);
  return () => {
    query.removeEventListener('change', place);
    win.removeEventListener('beforeprint', before);
    win.removeEventListener('afterprint', after);
  };
}
