/**
 * The printed page's heading (pool.css hides it on screen): what is printed and the address that
 * reopens it, so a printed construction handed in as a report can be opened again as it was.
 * Filled on `beforeprint` and whenever print media starts to apply (print preview, emulation),
 * and once at the start.
 */
export type PrintTitleParts = Readonly<{
  title: HTMLElement;
  link: HTMLElement;
  /** What is on screen, in words: "the worksheet wall, guide step q5-4". */
  what(): string;
}>;

export function attachPrintTitle(parts: PrintTitleParts, win: Window = window): () => void {
  const fill = (): void => {
    parts.title.textContent = `Ricochet · Pool: ${parts.what()}`;
    parts.link.textContent = win.location.href;
  };
  const onMedia = (e: MediaQueryListEvent): void => {
    if (e.matches) fill();
  };
  const media = win.matchMedia('print');
  win.addEventListener('beforeprint', fill);
  media.addEventListener('change', onMedia);
  fill();
  return () => {
    win.removeEventListener('beforeprint', fill);
    media.removeEventListener('change', onMedia);
  };
}
