/// <reference types="vite-plugin-pwa/vanillajs" />
/**
 * Works offline in class: registers the service worker that vite-plugin-pwa generates
 * (vite.config.ts), so after one visit every page runs with no network. It says so once ("available
 * offline"), and when a newer build has been deployed it offers a "Reload to update" button
 * instead of swapping the code under a running game.
 *
 * Each page entry calls `offerOffline()` once. Service workers need a secure origin (https, or
 * localhost): served over plain http to other devices, the page runs online only, and
 * `<html data-offline>` says why (no notice: nothing is wrong for the student).
 */
import { registerSW } from 'virtual:pwa-register';
import { showNotice } from './notice';

/** What `registerSW` is called with (the part of vite-plugin-pwa's options used here). */
export type OfflineHandlers = {
  immediate?: boolean;
  onOfflineReady?: () => void;
  onNeedRefresh?: () => void;
  onRegisterError?: (error: unknown) => void;
};
/** Registers the worker; returns "activate the waiting update and reload". */
export type Register = (handlers: OfflineHandlers) => (reloadPage?: boolean) => Promise<void>;

/** The state `<html data-offline>` shows: for tests, and for a curious teacher's dev tools. */
export type OfflineState = 'registering' | 'ready' | 'update' | 'unavailable' | 'failed';

export const OFFLINE_READY_MESSAGE =
  'Ricochet is available offline on this device: it keeps working without the network.';
export const UPDATE_MESSAGE = 'A new version of Ricochet is ready.';

/** Why this page cannot work offline, or undefined if it can. */
export function offlineUnavailableReason(
  scope: typeof globalThis = globalThis,
): string | undefined {
  if (!scope.isSecureContext)
    return 'offline needs https or localhost (this address is plain http)';
  if (!('serviceWorker' in scope.navigator)) return 'this browser has no service workers';
  return undefined;
}

/**
 * Registers the service worker and wires its notices. Never throws: a failure is written to
 * `data-offline` and the console, and the page goes on online.
 */
export function offerOffline(
  register: Register = registerSW,
  doc: Document = document,
  unavailable: string | undefined = offlineUnavailableReason(),
): void {
  const root = doc.documentElement;
  const set = (state: OfflineState, detail?: string): void => {
    root.dataset.offline = state;
    if (detail === undefined) delete root.dataset.offlineReason;
    else root.dataset.offlineReason = detail;
  };
  if (unavailable !== undefined) {
    set('unavailable', unavailable);
    return;
  }
  set('registering');
  let update: ((reloadPage?: boolean) => Promise<void>) | undefined;
  try {
    update = register({
      onOfflineReady: () => {
        set('ready');
        showNotice(OFFLINE_READY_MESSAGE, { kind: 'info' }, doc);
      },
      onNeedRefresh: () => {
        set('update');
        showUpdatePrompt(doc, () => void update?.(true));
      },
      onRegisterError: (error) => {
        set('failed', describe(error));
        console.warn('Ricochet: offline use is not available:', error);
      },
    });
  } catch (error) {
    set('failed', describe(error));
    console.warn('Ricochet: offline use is not available:', error);
  }
}

/** The update notice, with a button that reloads into the new version. */
function showUpdatePrompt(doc: Document, reload: () => void): void {
  showNotice(UPDATE_MESSAGE, { kind: 'info', timeoutMs: Infinity }, doc); // it has a button
  const item = Array.from(doc.querySelectorAll<HTMLElement>('.notice')).find(
    (n) => n.dataset.message === UPDATE_MESSAGE,
  );
  if (!item || item.querySelector('.notice-action')) return;
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'notice-action';
  button.textContent = 'Reload to update';
  button.addEventListener('click', () => {
    button.disabled = true;
    button.textContent = 'Updating…';
    reload();
  });
  item.querySelector('.notice-close')?.before(button);
}

function describe(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
