/**
 * "Download for Unity": the worksheet's four scripts with the student's code in place
 * (src/student/csharp/unityExport.ts, made in the C# compile worker), as one zip to unpack into
 * the Unity project's Assets/ folder and as each script on its own. The tabs of this page are
 * taken as they are in the editor; the other page's tabs as saved. A tab still in JavaScript is
 * carried as a comment to translate, and the notice names it and says how to have it as code.
 * A tab never written is left out: its script keeps the worksheet's starter lines there.
 */
import { EXERCISE_INFO, EXERCISES, type Exercise } from '../../student/exercises';
import type { TabCode, UnityScript } from '../../student/csharp/unityExport';
import { el } from '../dom';
import type { KeyValueStore } from '../storage';
import { LANGUAGE_NAMES, type Language, loadLanguage, starterFor } from './language';
import { loadCode } from './store';
import type { CodeEditor } from './editor';
import type { TabLanguages } from './tabLanguage';

export const UNITY_ZIP = 'Ricochet-Unity-scripts.zip';

/**
 * The tabs to export: `live` (this page's editors) over what is saved; a tab with no code of the
 * student's (nothing saved, or the starter untouched) is left out.
 */
export function tabsForUnity(
  storage: KeyValueStore,
  live: Partial<Record<Exercise, TabCode>> = {},
): Partial<Record<Exercise, TabCode>> {
  const out: Partial<Record<Exercise, TabCode>> = {};
  for (const ex of EXERCISES) {
    const language: Language = live[ex]?.language ?? loadLanguage(storage, ex);
    const source = live[ex]?.source ?? loadCode(storage, ex, language).source;
    if (source === null || source === starterFor(ex, language)) continue;
    out[ex] = { source, language };
  }
  return out;
}

/** The four scripts, made in the compile worker. */
export async function unityScripts(
  tabs: Partial<Record<Exercise, TabCode>>,
): Promise<{ scripts: readonly UnityScript[]; needsCSharp: readonly Exercise[] }> {
  const { unityExportInWorker } = await import('./csharpCompiler');
  return unityExportInWorker(tabs);
}

/** One zip holding the scripts, each under its own name. */
async function zipOf(scripts: readonly UnityScript[]): Promise<Blob> {
  const { zipSync, strToU8 } = await import('fflate');
  const files = Object.fromEntries(scripts.map((s) => [s.name, strToU8(s.text)]));
  return new Blob([zipSync(files, { level: 6 })], { type: 'application/zip' });
}

const link = (blob: Blob, name: string, text: string) =>
  el('a', {
    className: 'button',
    text,
    attrs: { href: URL.createObjectURL(blob), download: name },
  });

export type UnityDownloadHost = Readonly<{
  button(text: string, onClick: () => void): HTMLElement;
  notice: HTMLElement;
  say(text: string): void;
  storage: KeyValueStore;
  /** This page's tabs, as they are now. */
  editors: ReadonlyMap<Exercise, CodeEditor>;
  langs: TabLanguages;
}>;

/** The button; pressing it puts the zip, each script and what needs C# in the notice. */
export function unityDownload(host: UnityDownloadHost): HTMLElement {
  let made: HTMLAnchorElement[] = [];
  let busy = false;
  return host.button('Download for Unity', () => {
    if (busy) return;
    busy = true;
    host.say('Making the Unity scripts…');
    void (async () => {
      try {
        const live: Partial<Record<Exercise, TabCode>> = {};
        for (const [ex, ed] of host.editors)
          live[ex] = { source: ed.text(), language: host.langs.of(ex) };
        const r = await unityScripts(tabsForUnity(host.storage, live));
        for (const a of made) URL.revokeObjectURL(a.href);
        const zip = link(await zipOf(r.scripts), UNITY_ZIP, `${UNITY_ZIP} (all four)`);
        const each = r.scripts.map((s) =>
          link(new Blob([s.text], { type: 'text/plain' }), s.name, s.name),
        );
        made = [zip, ...each] as HTMLAnchorElement[];
        const js = r.needsCSharp.map((e) => EXERCISE_INFO[e].title);
        host.notice.replaceChildren(
          el('p', {
            text: "Your code as the worksheet's Unity scripts: unzip them into your project's Assets/ folder (or download each one).",
          }),
          el('div', { className: 'toolbar code-unity-files' }, made),
          ...(js.length > 0
            ? [
                el('p', {
                  className: 'code-warning',
                  text: `Written in ${LANGUAGE_NAMES.javascript}, so carried as a comment to translate: ${js.join(', ')}. Switch ${js.length === 1 ? 'that tab' : 'those tabs'} to C# to have ${js.length === 1 ? 'it' : 'them'} as code in Unity.`,
                }),
              ]
            : []),
        );
        zip.focus();
        host.say(
          js.length > 0
            ? `The Unity scripts are ready; ${js.length} tab${js.length === 1 ? ' needs' : 's need'} C# to be code in them.`
            : 'The Unity scripts are ready.',
        );
      } catch (err) {
        host.say(
          `The Unity scripts could not be made (${err instanceof Error ? err.message : String(err)}). Check the connection and try again.`,
        );
      } finally {
        busy = false;
      }
    })();
  });
}
