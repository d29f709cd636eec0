/**
 * Projector mode for a page's button: full screen and larger type (theme.css's `html.projector`);
 * without the Fullscreen API (an iframe, a phone browser), larger type only. Leaving full screen
 * with Esc turns the mode off too.
 */
export function attachProjectorButton(button: HTMLButtonElement, doc: Document = document): void {
  const root = doc.documentElement;
  const set = (on: boolean): void => {
    root.classList.toggle('projector', on);
    button.setAttribute('aria-pressed', String(on));
  };
  button.addEventListener('click', () => {
    const on = !root.classList.contains('projector');
    set(on);
    if (on && !doc.fullscreenElement) {
      root.requestFullscreen?.().catch(() => {
        // Refused: the larger type still helps the back row.
      });
    } else if (!on && doc.fullscreenElement) {
      void doc.exitFullscreen?.();
    }
  });
  doc.addEventListener('fullscreenchange', () => {
    if (!doc.fullscreenElement && root.classList.contains('projector')) set(false);
  });
}
